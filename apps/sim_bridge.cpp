#include "sim_bridge.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "sim/piped_program.hpp"
#include "sim/renderer.hpp"
#include "sim/report_writers.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

namespace knotspan::cli {

void SimArgs::add(CLI::App& app) {
  app.add_flag("--no-video", no_video, "skip rendering the MP4");
  app.add_option("--timestep", timestep_s, "physics step (s), in [1e-05, 0.002]")->capture_default_str();
  app.add_option("--width", width, "video width (pixels, even, at most 1280)")->capture_default_str();
  app.add_option("--height", height, "video height (pixels, even, at most 720)")->capture_default_str();
  app.add_option("--fps", fps, "video frame rate, in [1, 240]")->capture_default_str();
  app.add_flag("!--no-tcp-path", tcp_path, "do not draw the planned TCP path in the video");
  app.add_flag("--no-plot", no_plot, "skip verify.png (gnuplot is most of the verification's wall time)");
  app.add_option("--limit-tolerance", limit_tolerance,
                 "relative tolerance on torque, position, velocity, acceleration and TCP speed limits "
                 "(default 1e-3 for knotspan's plans, 1e-6 for --csv)");
  app.add_option("--max-tcp-tracking-error", verify.max_tcp_tracking_error, "TCP tracking bound (m)")
      ->capture_default_str();
  app.add_option("--max-joint-tracking-error", verify.max_joint_tracking_error, "joint tracking bound (rad)")
      ->capture_default_str();
  app.add_option(
         "--max-torque-model-error", verify.max_torque_model_error,
         "bound on |tau_sim - tau_plan| per joint (N m): the PD feedback for the allowed tracking error")
      ->capture_default_str();
  app.add_option("--penetration-tolerance", verify.penetration_tolerance,
                 "contacts deeper than this count as collisions (m)")
      ->capture_default_str();
}

VerifyOptions SimArgs::resolve(bool foreign) const {
  VerifyOptions o = verify;
  o.limit_tolerance =
      std::isnan(limit_tolerance) ? (foreign ? kForeignLimitTolerance : o.limit_tolerance) : limit_tolerance;
  auto non_negative = [](double v, const char* flag) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw_input_error("", flag, "must be a finite number >= 0");
  };
  auto positive = [](double v, const char* flag) {
    if (!(v > 0.0) || !std::isfinite(v)) throw_input_error("", flag, "must be a finite number > 0");
  };
  non_negative(o.limit_tolerance, "--limit-tolerance");
  non_negative(o.penetration_tolerance, "--penetration-tolerance");
  positive(o.max_tcp_tracking_error, "--max-tcp-tracking-error");
  positive(o.max_joint_tracking_error, "--max-joint-tracking-error");
  positive(o.max_torque_model_error, "--max-torque-model-error");
  return o;
}

void SimArgs::check(bool foreign, bool renders, bool plots) const {
  resolve(foreign);
  SimOptions so;
  so.timestep_s = timestep_s;
  check_sim_options(so, true);
  check_render_options(render_options(), so.offscreen_width, so.offscreen_height, true);
  if (renders && !no_video && !program_on_path("ffmpeg"))
    throw_input_error("", "--no-video",
                      "not given, but ffmpeg is not on PATH: install ffmpeg or pass --no-video");
  if (plots && !no_plot && !program_on_path("gnuplot"))
    throw_input_error("", "--no-plot",
                      "not given, but gnuplot is not on PATH: install gnuplot-nox or pass --no-plot");
}

RenderOptions SimArgs::render_options() const {
  RenderOptions ro;
  ro.width = width;
  ro.height = height;
  ro.fps = fps;
  ro.show_tcp_path = tcp_path;
  return ro;
}

namespace {

std::string headline(const VerifyReport& r) {
  std::ostringstream os;
  os.precision(4);
  if (r.passed) {
    os << "PASSED in MuJoCo (max TCP tracking error " << r.max_tcp_tracking_error * 1e3
       << " mm, max |tau_sim - tau_plan| " << r.max_torque_model_error << " N m (bound "
       << r.torque_model_error_bound << "), min contact distance " << r.min_contact_distance * 1e3 << " mm)";
    return os.str();
  }
  os << "FAILED in MuJoCo: " << r.violations.size() << " violated check(s)";
  if (!r.violations.empty()) {
    const Violation& v = r.violations.front();
    os << "; first: " << v.check << " " << v.subject << " at t = " << v.first_time << " s (worst "
       << v.worst_value;
    if (std::isfinite(v.ratio)) os << ", " << ratio_text(v.ratio) << "x its limit";
    os << ")";
  }
  return os.str();
}

// MuJoCo's contacts that the exact distance refuted, apart from the verdict (they are not violations).
std::string approximation_line(const VerifyReport& r) {
  if (r.approximate_contacts.empty()) return "";
  const ApproximateContact* worst = &r.approximate_contacts.front();
  for (const ApproximateContact& a : r.approximate_contacts)
    if (a.worst_mujoco_depth > worst->worst_mujoco_depth) worst = &a;
  std::ostringstream os;
  os.precision(3);
  os << "; simulator approximations (not collisions): " << r.approximate_contacts.size()
     << " pair(s) MuJoCo reported penetrating on " << r.approximate_contact_steps
     << " step(s), deepest " << worst->subject << " " << worst->worst_mujoco_depth * 1e3
     << " mm where the exact distance is " << worst->exact_distance * 1e3 << " mm";
  return os.str();
}

}  // namespace

SimModel build_sim_model(const World& world, const SimArgs& args) {
  SimOptions so;
  so.timestep_s = args.timestep_s;
  check_sim_options(so, true);
  try {
    return SimModel::build(world, so);
  } catch (const SimError& e) {
    throw_input_error(world.robot().files.urdf, "",
                      std::string("cannot build the MuJoCo model: ") + e.what());
  }
}

SimOutcome verify_and_render(const SimModel& model, const JointTrajectory& traj, const RecordedFile& judged,
                             OutputFolder& folder, const SimArgs& args, const RunFacts& facts,
                             bool foreign, const std::vector<std::string>& notes) {
  const VerifyOptions vo = args.resolve(foreign);
  std::fprintf(stderr, "knotspan: executing in MuJoCo at %.1f kHz ...\n", 1e-3 / model.timestep());
  VerifyReport report = verify(model, traj, ExecutionOptions{}, vo);
  report.notes = notes;
  report.trajectory = judged;
  SimOutcome out;
  // The verdict is staged with the files it describes and appears after them (OutputFolder::commit).
  folder.stage(kModelXmlFile).write(model.xml());
  folder.stage(kVerifyCsvFile).write(verify_csv_text(report));
  if (!args.no_plot) write_verify_plot(report, vo, folder.stage(kVerifyPlotFile));
  folder.stage(kReportPageFile).write(run_page_text(model, report, vo, facts));
  folder.stage(kVerifyJsonFile, true).write(verify_json_text(report));
  out.outputs = {folder.path(kModelXmlFile), folder.path(kVerifyJsonFile), folder.path(kVerifyCsvFile)};
  if (!args.no_plot) out.outputs.push_back(folder.path(kVerifyPlotFile));
  out.outputs.push_back(folder.path(kReportPageFile));
  out.passed = report.passed;
  out.headline = headline(report) + approximation_line(report);
  out.summary = {{"passed", report.passed},
                 {"violations", report.violations.size()},
                 {"max_tcp_speed", report.max_tcp_speed},
                 {"max_tcp_tracking_error_m", report.max_tcp_tracking_error},
                 {"max_torque_model_error", report.max_torque_model_error},
                 {"torque_model_error_bound", report.torque_model_error_bound},
                 {"limit_tolerance", report.limit_tolerance},
                 {"notes", report.notes},
                 {"min_contact_distance_m", report.min_contact_distance},
                 {"goal_reached", report.execution.goal_reached},
                 {"physics_wall_s", report.execution.wall_time}};
  if (!args.no_video) {
    std::fprintf(stderr, "knotspan: rendering %dx%d at %.0f fps (OSMesa) ...\n", args.width, args.height,
                 args.fps);
    RenderStats rs = render(model, traj, args.render_options(), &report, &folder);
    out.outputs.push_back(rs.video_path);
    out.summary["video"] = {{"path", rs.video_path},
                            {"frames", rs.frames},
                            {"render_wall_s", rs.wall_time},
                            {"render_fps", rs.frames_per_second}};
  }
  if (!report.violations.empty()) {
    const Violation& v = report.violations.front();
    out.summary["first_violation"] = {
        {"check", v.check}, {"subject", v.subject}, {"time_s", v.first_time}, {"worst", v.worst_value}};
  }
  return out;
}

}  // namespace knotspan::cli
