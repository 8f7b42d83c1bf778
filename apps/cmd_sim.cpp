// `knotspan verify` and `knotspan render`: a saved trajectory.json (or another planner's CSV) in MuJoCo.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "output_sets.hpp"
#include "planner/io/foreign_trajectory.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/util/content_hash.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "recorded_model.hpp"
#include "sim/renderer.hpp"
#include "sim/sim_model.hpp"
#include "sim_bridge.hpp"

namespace knotspan::cli {

namespace {

struct Args {
  ModelArgs models;
  SimArgs sim;
  std::string trajectory, csv, out;
  bool json = false, force_model = false;
};

// A trajectory with the world to run it in, all checked before anything is written.
struct Loaded {
  LoadedWorld world;
  std::unique_ptr<JointTrajectory> trajectory;
  std::vector<std::string> notes;
  bool foreign = false;  // not planned by knotspan (--csv)
  std::string source, out_dir;
  RecordedFile judged;  // the file read, by path and content hash
  RunFacts facts;       // report.html's header: what the file records of its plan
};

// The folder of the outputs, as the messages name it.
std::string out_field(const Args& a) {
  return a.out.empty() ? "the trajectory's folder (no --out)" : "--out";
}

Loaded load(const Args& a) {
  if (a.trajectory.empty() == a.csv.empty())
    throw_input_error("", "trajectory", "give either a trajectory.json or --csv FILE");
  if (!a.out.empty()) check_output_folder(a.out, out_field(a));  // before any file is read
  Loaded l;
  l.source = a.csv.empty() ? a.trajectory : a.csv;
  // Hashed before it is read, so that the verdict's record names no newer content than the one judged.
  l.judged = {std::filesystem::absolute(l.source).lexically_normal().string(), file_content_hash(l.source)};
  if (!a.csv.empty()) {
    if (a.force_model) throw_input_error("", "--force-model", "only applies to a trajectory.json");
    l.world = load_world(a.models);
    auto t =
        std::make_unique<SampledTrajectory>(read_foreign_trajectory(a.csv, l.world.robot().joint_names()));
    l.foreign = true;
    l.notes.push_back("trajectory from " + a.csv + " (" + foreign_format_name(foreign_format_of(a.csv)) +
                      ", not planned by knotspan): " + std::to_string(t->samples()) +
                      " samples, velocities " + (t->velocities_given() ? "given" : "by finite differences") +
                      ", accelerations " + (t->accelerations_given() ? "given" : "by finite differences") +
                      ", quintic Hermite interpolation");
    if (t->time_offset() != 0.0)
      l.notes.push_back("times shifted by " + number_text(-t->time_offset()) + " s to start at 0");
    l.facts.title = "trajectory from " + a.csv;
    l.facts.duration_s = t->duration_s();
    l.trajectory = std::move(t);
  } else {
    TrajectoryRecord rec = read_trajectory_json(a.trajectory);
    RecordedWorld rw = world_for_trajectory(a.trajectory, rec, a.models, a.force_model);
    l.world = std::move(rw.world);
    l.notes = std::move(rw.notes);
    if (rec.joint_names != l.world.robot().joint_names())
      throw_input_error(
          a.trajectory, "joint_names",
          "do not match the robot's joints (" + std::to_string(l.world.robot().dof()) + " joints)");
    l.trajectory = std::make_unique<SplineTrajectory>(rec.trajectory);
    l.facts.title = rec.task_name.empty() ? a.trajectory : rec.task_name + " (" + a.trajectory + ")";
    l.facts.method = rec.method;
    l.facts.solver = rec.solver;
    l.facts.status = rec.solver_status;
    l.facts.compute_s = rec.compute_s;
    l.facts.duration_s = rec.trajectory.duration;
  }
  l.facts.robot = robot_files_text(l.world.robot()) + " (" + origin_text(l.world) + ")";
  l.facts.scene = l.world.scene().file + " (" + l.world.scene_origin + ")";
  l.facts.payload = payload_text(l.world.robot().payload);
  l.out_dir = a.out.empty() ? std::filesystem::path(l.source).parent_path().string() : a.out;
  if (l.out_dir.empty()) l.out_dir = ".";
  return l;
}

void add_common(CLI::App& cmd, Args& a, const char* what) {
  a.models.add(cmd);
  a.sim.add(cmd);
  cmd.add_option("trajectory", a.trajectory, "trajectory.json written by plan");
  cmd.add_option("--csv", a.csv,
                 std::string("another planner's trajectory to ") + what +
                     ": CSV with t,<joint>_q...[,<joint>_qd...][,<joint>_qdd...] (or bare <joint> columns); "
                     ".yaml/.yml a ROS 2 JointTrajectory; .script/.urscript a URScript servoj program");
  cmd.add_option("--out", a.out, "output folder (default: the trajectory's folder)");
  cmd.add_flag("--force-model", a.force_model,
               "run on a --robot/--scene that differs from the one recorded in trajectory.json (and say so)");
}

}  // namespace

void add_sim_commands(CLI::App& root, int& exit_code) {
  auto* verify =
      root.add_subcommand("verify", "execute a saved trajectory.json (or --csv) in MuJoCo and verify it");
  auto va = std::make_shared<Args>();
  add_common(*verify, *va, "verify");
  verify->add_flag("--json", va->json, "print the summary as JSON");
  verify->callback([va, &exit_code] {
    va->sim.check(!va->csv.empty(), false, true);  // bad flags fail before any file is read
    Loaded l = load(*va);
    SimArgs sim = va->sim;
    sim.no_video = true;
    const SimModel model = build_sim_model(l.world.world, sim);
    OutputFolder folder(l.out_dir, out_field(*va));
    // verify.json names the model it ran on; the printed report has its own robot and scene lines.
    std::vector<std::string> notes = l.notes;
    notes.push_back("robot " + robot_files_text(l.world.robot()) + " (" + origin_text(l.world) + "), scene " +
                    l.world.scene().file + " (" + l.world.scene_origin + ")");
    SimOutcome o = verify_and_render(model, *l.trajectory, l.judged, folder, sim, l.facts, l.foreign, notes);
    folder.commit(verification_files());
    if (va->json) {
      std::printf("%s\n",
                  nlohmann::json(
                      {{"verification", o.summary}, {"models", world_json(l.world)}, {"outputs", o.outputs}})
                      .dump(2)
                      .c_str());
    } else {
      std::printf("knotspan verify: %s\n", l.source.c_str());
      std::printf("  robot            %s (%s)\n", robot_files_text(l.world.robot()).c_str(),
                  origin_text(l.world).c_str());
      std::printf("  scene            %s (%s)\n", l.world.scene().file.c_str(), l.world.scene_origin.c_str());
      for (const auto& n : l.notes) std::printf("  note             %s\n", n.c_str());
      std::printf("  %s\n", o.headline.c_str());
      for (const auto& f : o.outputs) std::printf("  output           %s\n", f.c_str());
    }
    exit_code = o.passed ? kOk : kFailedVerification;
  });

  auto* render_cmd = root.add_subcommand(
      "render", "render a saved trajectory.json (or --csv) to an MP4 (off-screen, OSMesa)");
  auto ra = std::make_shared<Args>();
  add_common(*render_cmd, *ra, "render");
  auto pngs = std::make_shared<bool>(false);
  render_cmd->add_flag("--pngs", *pngs, "also write every frame as PNG");
  render_cmd->callback([ra, pngs, &exit_code] {
    ra->sim.check(!ra->csv.empty(), true, false);  // bad flags fail before any file is read
    if (ra->sim.no_video && !*pngs)
      throw_input_error("", "--no-video", "leaves render nothing to write (add --pngs for the frames)");
    Loaded l = load(*ra);
    const SimModel model = build_sim_model(l.world.world, ra->sim);
    OutputFolder folder(l.out_dir, out_field(*ra));
    RenderOptions ro = ra->sim.render_options();
    ro.write_video = !ra->sim.no_video;
    ro.write_pngs = *pngs;
    RenderStats rs = render(model, *l.trajectory, ro, nullptr, &folder);
    folder.commit(video_files(folder.dir()));
    std::printf("knotspan render: %s\n", l.source.c_str());
    std::printf("  robot            %s (%s)\n", robot_files_text(l.world.robot()).c_str(),
                origin_text(l.world).c_str());
    std::printf("  scene            %s (%s)\n", l.world.scene().file.c_str(), l.world.scene_origin.c_str());
    for (const auto& n : l.notes) std::printf("  note             %s\n", n.c_str());
    std::printf("  %d frames %dx%d in %.2f s (%.1f frames/s)\n", rs.frames, rs.width, rs.height, rs.wall_time,
                rs.frames_per_second);
    if (!rs.video_path.empty()) std::printf("  output           %s\n", rs.video_path.c_str());
    if (!rs.png_paths.empty())
      std::printf("  output           %zu frames %s ... %s\n", rs.png_paths.size(),
                  rs.png_paths.front().c_str(), rs.png_paths.back().c_str());
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
