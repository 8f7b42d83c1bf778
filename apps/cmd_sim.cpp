// `knotspan verify` and `knotspan render`: a saved trajectory.json (or another planner's CSV) in MuJoCo.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "planner/io/trajectory_csv.hpp"
#include "planner/io/trajectory_io.hpp"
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
};

Loaded load(const Args& a) {
  if (a.trajectory.empty() == a.csv.empty())
    throw_input_error("", "trajectory", "give either a trajectory.json or --csv FILE");
  Loaded l;
  l.source = a.csv.empty() ? a.trajectory : a.csv;
  if (!a.csv.empty()) {
    if (a.force_model) throw_input_error("", "--force-model", "only applies to a trajectory.json");
    l.world = load_world(a.models);
    auto t = std::make_unique<SampledTrajectory>(read_trajectory_csv(a.csv, l.world.robot().joint_names()));
    l.foreign = true;
    l.notes.push_back("trajectory from " + a.csv +
                      " (not planned by knotspan): " + std::to_string(t->samples()) +
                      " samples, velocities " + (t->velocities_given() ? "given" : "by finite differences") +
                      ", accelerations " + (t->accelerations_given() ? "given" : "by finite differences") +
                      ", quintic Hermite interpolation");
    if (t->time_offset() != 0.0)
      l.notes.push_back("times shifted by " + number_text(-t->time_offset()) + " s to start at 0");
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
  }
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
                     ": CSV with t,<joint>_q...[,<joint>_qd...][,<joint>_qdd...] (or bare <joint> columns)");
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
    Loaded l = load(*va);
    va->sim.resolve(l.foreign);  // bad verifier options fail before the model is built
    SimArgs sim = va->sim;
    sim.no_video = true;
    const SimModel model = build_sim_model(l.world.world, sim);
    // verify.json names the model it ran on; the printed report has its own robot and scene lines.
    std::vector<std::string> notes = l.notes;
    notes.push_back("robot " + robot_files_text(l.world.robot()) + " (" + origin_text(l.world) + "), scene " +
                    l.world.scene().file + " (" + l.world.scene_origin + ")");
    SimOutcome o = verify_and_render(model, *l.trajectory, l.out_dir, sim, l.foreign, notes);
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
    Loaded l = load(*ra);
    const SimModel model = build_sim_model(l.world.world, ra->sim);
    RenderOptions ro;
    ro.out_dir = l.out_dir;
    ro.width = ra->sim.width;
    ro.height = ra->sim.height;
    ro.fps = ra->sim.fps;
    ro.show_tcp_path = ra->sim.tcp_path;
    ro.write_pngs = *pngs;
    RenderStats rs = render(model, *l.trajectory, ro);
    std::printf("knotspan render: %s\n", l.source.c_str());
    std::printf("  robot            %s (%s)\n", robot_files_text(l.world.robot()).c_str(),
                origin_text(l.world).c_str());
    std::printf("  scene            %s (%s)\n", l.world.scene().file.c_str(), l.world.scene_origin.c_str());
    for (const auto& n : l.notes) std::printf("  note             %s\n", n.c_str());
    std::printf("  %d frames %dx%d in %.2f s (%.1f frames/s)\n  output           %s\n", rs.frames, rs.width,
                rs.height, rs.wall_time, rs.frames_per_second, rs.video_path.c_str());
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
