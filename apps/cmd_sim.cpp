// `knotspan verify` and `knotspan render`: a saved trajectory.json (or another planner's CSV) in MuJoCo.
#include <cstdio>
#include <limits>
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
#include "sim/plant_study.hpp"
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

// verify --plant: the plant study's flags (sim/plant_study.hpp).
struct PlantArgs {
  static constexpr int kNotGiven = std::numeric_limits<int>::min();
  std::string plant, controller;
  int samples = kNotGiven;
  std::string seed;  // empty: not given (parse_seed)
  double integral_hz = -1.0;
  double bandwidth_hz = -1.0;
  bool no_margins = false;
  std::string tracking;                // empty: not given (the clearance rule)
  std::vector<std::string> model_bounds;  // verifier bounds given that the tracking rule does not use
  void add(CLI::App& cmd) {
    cmd.add_option("--plant", plant,
                   "run on plants that differ from the model: SPEC key=VALUE[,...] (payload=LO..HI kg, com=M, "
                   "inertia=FRACTION, viscous=N m s/rad, coulomb=N m, armature=kg m^2, delay=ms, noise=rad; a "
                   "number or LO..HI) or a plant-set YAML file; writes plant.json and plant.csv");
    cmd.add_option("--controller", controller,
                   "with --plant: torque (default; feed-forward + PD at 1 kHz), position (UR-style 500 Hz "
                   "servo) or franka (1 kHz stream, aborts on a rate-limit reflex)");
    cmd.add_option("--samples", samples, "with --plant: random plants besides the nominal one and the corners (default 100)");
    cmd.add_option("--seed", seed, "with --plant: the samples' seed (default 1)");
    cmd.add_option("--integral-hz", integral_hz,
                   "with --plant: integral action's corner frequency (default 0: none), below the bandwidth");
    cmd.add_option("--bandwidth-hz", bandwidth_hz,
                   "with --plant: the feedback loop's bandwidth (default 10 Hz, critically damped), in (0, 100]");
    cmd.add_flag("--no-margins", no_margins, "with --plant: skip the margin bisections");
    cmd.add_option("--tracking", tracking,
                   "with --plant: clearance (default; every shape's deviation from the plan below the clearance "
                   "the plan keeps there) or tcp (the TCP's deviation below --max-tcp-tracking-error)");
  }
  // The verifier's bounds given on the command line (CLI11's count), for the rule check in options().
  void note_bounds(const CLI::App& cmd) {
    for (const char* flag : {"--max-tcp-tracking-error", "--max-joint-tracking-error", "--max-torque-model-error"})
      if (cmd.count(flag) > 0) model_bounds.emplace_back(flag);
  }
  bool given() const { return !plant.empty(); }
  // Plant flags without --plant are refused rather than ignored.
  void check() const {
    if (given()) return;
    for (const auto& [flag, used] : std::vector<std::pair<const char*, bool>>{
             {"--controller", !controller.empty()}, {"--samples", samples != kNotGiven}, {"--seed", !seed.empty()},
             {"--integral-hz", integral_hz != -1.0}, {"--bandwidth-hz", bandwidth_hz != -1.0},
             {"--no-margins", no_margins}, {"--tracking", !tracking.empty()}})
      if (used) throw_input_error("", flag, "only applies with --plant");
  }
  PlantStudyOptions options() const {
    PlantStudyOptions o;
    o.set = plant_set_argument(plant, "--plant");
    o.execution.controller = controller.empty() ? ControllerKind::kTorque : parse_controller(controller, "--controller");
    if (samples != kNotGiven) o.samples = samples;
    if (!seed.empty()) o.seed = parse_seed(seed, "--seed");
    if (integral_hz != -1.0) o.execution.integral_hz = integral_hz;
    if (bandwidth_hz != -1.0) o.execution.bandwidth = 2.0 * M_PI * bandwidth_hz;
    o.margins = !no_margins;
    if (!tracking.empty()) o.tracking = parse_tracking_rule(tracking, "--tracking");
    // A bound the study would not judge is refused, not ignored: on a plant that is not the model the joint
    // and torque-model errors measure the difference, and the TCP bound is judged only by --tracking tcp.
    for (const std::string& flag : model_bounds)
      if (flag != "--max-tcp-tracking-error" || o.tracking != TrackingRule::kTcpBound)
        throw_input_error("", flag,
                          flag == "--max-tcp-tracking-error"
                              ? "is judged with --plant only under --tracking tcp (the default rule is clearance)"
                              : "is not judged with --plant: on a plant that differs from the model it measures "
                                "the difference");
    check_plant_study_options(o);
    return o;
  }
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

std::string violation_text(const Violation& v) {
  return v.check + " " + v.subject + " at " + number_text(v.first_time, 4) + " s";
}

std::string run_text(const PlantRun& r, TrackingRule rule) {
  const std::string clearance =
      rule == TrackingRule::kClearance ? ", deviation " + number_text(100.0 * r.max_tracking_clearance_ratio, 4) +
                                             " % of the plan's clearance (" + r.tracking_clearance_subject + ")"
                                       : "";
  return r.plant.label + " (" + plant_sample_text(r.plant) + "): " +
         (r.passed ? "passed" : "FAILED on " + violation_text(r.first)) + clearance + ", max TCP tracking error " +
         number_text(1e3 * r.max_tcp_tracking_error_m, 4) + " mm, torque " +
         number_text(100.0 * r.max_torque_ratio, 4) + " % of its limit";
}

int run_plant_study_command(const Args& a, const PlantArgs& pa) {
  PlantStudyOptions o = pa.options();  // the set and flags fail before any file is read
  o.verify = a.sim.resolve(!a.csv.empty());
  Loaded l = load(a);
  const SimModel model = build_sim_model(l.world.world, a.sim);
  OutputFolder folder(l.out_dir, out_field(a));
  std::fprintf(stderr, "knotspan: plant study, %s controller, %s\n", controller_name(o.execution.controller),
               plant_set_text(o.set).c_str());
  const PlantStudy s = run_plant_study(model, *l.trajectory, o, [](int done, int planned) {
    if (done == planned || done % 10 == 0) std::fprintf(stderr, "knotspan: plant runs %d/%d\n", done, planned);
  });
  // plant.json names what it judged: the trajectory file (with its hash), the model files, payload and notes.
  nlohmann::json record = nlohmann::json::parse(plant_study_json_text(s, o));
  record["trajectory"] = {{"path", l.judged.path}, {"hash", l.judged.hash}};
  record["models"] = world_json(l.world);
  record["payload"] = payload_text(l.world.robot().payload);
  record["notes"] = l.notes;
  folder.stage(kPlantJsonFile, true).write(record.dump(2) + "\n");
  folder.stage(kPlantCsvFile).write(plant_study_csv_text(s));
  const std::vector<std::string> outputs = folder.commit();
  std::printf("knotspan verify --plant: %s\n", l.source.c_str());
  std::printf("  robot            %s (%s)\n", robot_files_text(l.world.robot()).c_str(), origin_text(l.world).c_str());
  std::printf("  scene            %s (%s)\n", l.world.scene().file.c_str(), l.world.scene_origin.c_str());
  std::printf("  payload          %s\n", payload_text(l.world.robot().payload).c_str());
  for (const auto& n : l.notes) std::printf("  note             %s\n", n.c_str());
  std::printf("  plant set        %s (%s)\n", s.set_text.c_str(), o.set.source.c_str());
  std::printf("  controller       %s%s\n", s.controller.c_str(),
              o.execution.integral_hz > 0.0 ? (", integral action at " + number_text(o.execution.integral_hz) + " Hz").c_str() : "");
  std::printf("  tracking         %s\n",
              o.tracking == TrackingRule::kClearance
                  ? "every shape's deviation below the clearance the plan keeps there (tracking_clearance; it "
                    "decides collisions: MuJoCo's contacts are off)"
                  : ("the TCP's deviation below " + number_text(1e3 * o.verify.max_tcp_tracking_error, 4) +
                     " mm (tcp_tracking)").c_str());
  std::printf("  bandwidth        %s Hz\n", number_text(o.execution.bandwidth / (2.0 * M_PI), 4).c_str());
  std::printf("  runs             %d passed of %d (nominal, %zu corners, %zu samples, seed %llu) in %.2f s (%.2f s CPU)\n",
              s.passed, s.runs, s.corners.size(), s.samples.size(), static_cast<unsigned long long>(o.seed), s.wall_s,
              s.cpu_s);
  std::printf("  nominal          %s\n", run_text(s.nominal, o.tracking).c_str());
  if (s.worst >= 0) std::printf("  worst            %s\n", run_text(s.worst_run(), o.tracking).c_str());
  if (s.margins)
    std::printf("  margins          set scale %s%s, payload %s%s kg (%d runs)\n", s.margin_scale_capped ? ">= " : "",
                number_text(s.margin_scale, 3).c_str(), s.margin_payload_capped ? ">= " : "",
                number_text(s.margin_payload_kg, 3).c_str(), s.margin_runs);
  for (const auto& f : outputs) std::printf("  output           %s\n", f.c_str());
  return s.passed == s.runs ? kOk : kFailedVerification;
}

}  // namespace

void add_sim_commands(CLI::App& root, int& exit_code) {
  auto* verify =
      root.add_subcommand("verify", "execute a saved trajectory.json (or --csv) in MuJoCo and verify it");
  auto va = std::make_shared<Args>();
  add_common(*verify, *va, "verify");
  verify->add_flag("--json", va->json, "print the summary as JSON");
  auto pa = std::make_shared<PlantArgs>();
  pa->add(*verify);
  verify->callback([verify, va, pa, &exit_code] {
    va->sim.check(!va->csv.empty(), false, true);  // bad flags fail before any file is read
    pa->check();
    pa->note_bounds(*verify);
    if (pa->given()) {
      exit_code = run_plant_study_command(*va, *pa);
      return;
    }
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
