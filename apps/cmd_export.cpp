// knotspan export: a planned trajectory.json in the forms controllers take, each read back by verify --csv.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "apps/exit_codes.hpp"
#include "planner/io/atomic_file.hpp"
#include "planner/io/output_folder.hpp"
#include "planner/io/ros_joint_trajectory.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/io/urscript_servoj.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/schema.hpp"
#include "planner/util/version.hpp"

namespace knotspan::cli {

namespace {

struct ExportArgs {
  std::string trajectory, format, out;
  double rate_hz = 0.0;  // 0: the format's own default
  ServojOptions servoj;
};

// Each format's default rate: the 1 kHz command stream of a torque- or position-controlled arm (Franka's
// rate), a JointTrajectory for a controller that interpolates between points with their velocities and
// accelerations, and a UR e-Series controller's 500 Hz.
double default_rate_hz(const std::string& format) {
  return format == "ros2" ? 100.0 : format == "urscript" ? 500.0 : 1000.0;
}

std::string export_text(const ExportArgs& a, const TrajectoryRecord& rec) {
  const std::string title = (rec.task_name.empty() ? a.trajectory : rec.task_name + " (" + a.trajectory + ")") +
                            ", T = " + number_text(rec.trajectory.duration) + " s";
  if (a.format == "ros2")
    return ros_joint_trajectory_text(rec.trajectory, rec.joint_names, a.rate_hz,
                                     "trajectory_msgs/JointTrajectory from knotspan " + std::string(version()) +
                                         ": " + title + ", " + number_text(a.rate_hz) + " Hz");
  if (a.format == "urscript") {
    ServojOptions o = a.servoj;
    o.rate_hz = a.rate_hz;
    return urscript_servoj_text(rec.trajectory, rec.joint_names, o, title);
  }
  return trajectory_csv_text(rec.trajectory, rec.joint_names, a.rate_hz);
}

}  // namespace

void add_export_command(CLI::App& root, int& exit_code) {
  auto* cmd = root.add_subcommand(
      "export", "write a trajectory.json as a controller takes it: a command-stream CSV, a ROS 2 JointTrajectory "
                "or a URScript servoj program (each read back by verify --csv)");
  auto a = std::make_shared<ExportArgs>();
  cmd->add_option("trajectory", a->trajectory, "trajectory.json written by plan")->required();
  cmd->add_option("--format", a->format, "csv (t,<joint>_q,_qd,_qdd), ros2 (YAML) or urscript")->required();
  cmd->add_option("--rate", a->rate_hz, "samples per second (default: csv 1000, ros2 100, urscript 500)");
  cmd->add_option("--lookahead-time", a->servoj.lookahead_time_s, "urscript: servoj's lookahead_time (s)")
      ->capture_default_str();
  cmd->add_option("--gain", a->servoj.gain, "urscript: servoj's gain")->capture_default_str();
  cmd->add_option("--out", a->out, "the file to write")->required();
  cmd->callback([a, &exit_code] {
    const std::vector<std::string> formats = {"csv", "ros2", "urscript"};
    if (std::find(formats.begin(), formats.end(), a->format) == formats.end())
      throw_input_error("", "--format", schema::unknown_key_message(a->format, formats, "format"));
    if (a->rate_hz == 0.0) a->rate_hz = default_rate_hz(a->format);
    check_csv_rate(a->rate_hz, "--rate");
    if (a->format == "urscript") {
      ServojOptions o = a->servoj;
      o.rate_hz = a->rate_hz;
      check_servoj_options(o, "--");
    }
    check_output_file(a->out, "--out");  // before the trajectory is read
    const TrajectoryRecord rec = read_trajectory_json(a->trajectory);
    const std::string text = export_text(*a, rec);
    const std::filesystem::path folder = std::filesystem::path(a->out).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder);  // check_output_file accepted it
    write_file_atomically(a->out, text);
    std::fprintf(stderr, "knotspan: wrote %s (%s, %s Hz, T = %s s)\n", a->out.c_str(), a->format.c_str(),
                 number_text(a->rate_hz).c_str(), number_text(rec.trajectory.duration).c_str());
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
