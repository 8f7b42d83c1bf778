#include "sim_bridge.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "planner/util/errors.hpp"
#include "sim/renderer.hpp"
#include "sim/report_writers.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

namespace knotspan::cli {

void SimArgs::add(CLI::App& app) {
  app.add_flag("--no-video", no_video, "skip rendering the MP4");
  app.add_option("--timestep", timestep_s, "physics step (s), at most 0.002")->capture_default_str();
  app.add_option("--width", width, "video width (pixels)")->capture_default_str();
  app.add_option("--height", height, "video height (pixels)")->capture_default_str();
  app.add_option("--fps", fps, "video frame rate")->capture_default_str();
  app.add_flag("!--no-tcp-path", tcp_path, "do not draw the planned TCP path in the video");
}

namespace {

std::string headline(const VerifyReport& r) {
  std::ostringstream os;
  os.precision(4);
  if (r.passed) {
    os << "PASSED in MuJoCo (max TCP tracking error " << r.max_tcp_tracking_error * 1e3
       << " mm, max |tau_sim - tau_plan| " << r.max_torque_model_error << " N m, min contact distance "
       << r.min_contact_distance * 1e3 << " mm)";
    return os.str();
  }
  os << "FAILED in MuJoCo: " << r.violations.size() << " violated check(s)";
  if (!r.violations.empty()) {
    const Violation& v = r.violations.front();
    os << "; first: " << v.check << " " << v.subject << " at t = " << v.first_time << " s (worst "
       << v.worst_value;
    if (std::isfinite(v.ratio)) os << ", " << v.ratio << "x its limit";
    os << ")";
  }
  return os.str();
}

}  // namespace

SimOutcome verify_and_render(const RobotModel& robot, const Scene& scene, const SplineTrajectory& traj,
                             const std::string& out_dir, const SimArgs& args) {
  if (!(args.timestep_s > 0.0 && args.timestep_s <= 0.002))
    throw_input_error("", "--timestep", "must be in (0, 0.002] s");
  SimOptions so;
  so.timestep = args.timestep_s;
  std::fprintf(stderr, "knotspan: executing in MuJoCo at %.1f kHz ...\n", 1e-3 / args.timestep_s);
  SimModel model = SimModel::build(robot, scene, so);
  VerifyReport report = execute_and_verify(model, traj, out_dir);
  SimOutcome out;
  out.passed = report.passed;
  out.headline = headline(report);
  out.outputs = {out_dir + "/model.xml", out_dir + "/verify.json", out_dir + "/verify.csv",
                 out_dir + "/verify.png"};
  out.summary = {{"passed", report.passed},
                 {"violations", report.violations.size()},
                 {"max_tcp_speed", report.max_tcp_speed},
                 {"max_tcp_tracking_error_m", report.max_tcp_tracking_error},
                 {"max_torque_model_error", report.max_torque_model_error},
                 {"min_contact_distance_m", report.min_contact_distance},
                 {"goal_reached", report.execution.goal_reached},
                 {"sim_wall_s", report.execution.wall_time}};
  if (!args.no_video) {
    std::fprintf(stderr, "knotspan: rendering %dx%d at %.0f fps (OSMesa) ...\n", args.width, args.height,
                 args.fps);
    RenderOptions ro;
    ro.out_dir = out_dir;
    ro.width = args.width;
    ro.height = args.height;
    ro.fps = args.fps;
    ro.show_tcp_path = args.tcp_path;
    RenderStats rs = render(model, traj, ro, &report);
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
