#include "planner/io/ros_joint_trajectory.hpp"

#include <cmath>
#include <map>
#include <sstream>

#include "planner/formats/file_formats.hpp"
#include "planner/io/command_times.hpp"
#include "planner/spline/trajectory.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

namespace {

void write_list(std::ostream& os, const char* key, const std::vector<double>& v) {
  os << "  " << key << ":\n";
  for (double x : v) os << "  - " << exact_number_text(x) << "\n";
}

// time_from_start as builtin_interfaces/Duration: whole seconds and the nanoseconds left, rounded.
void write_duration(std::ostream& os, double t_s) {
  long long ns = std::llround(t_s * 1e9);
  os << "  time_from_start:\n    sec: " << ns / 1000000000LL << "\n    nanosec: " << ns % 1000000000LL << "\n";
}

// One of velocities or accelerations: given in no point (empty or absent) or in every point, one per joint.
enum class Presence { kUnknown, kNone, kAll };

}  // namespace

std::string ros_joint_trajectory_text(const JointTrajectory& trajectory, const std::vector<std::string>& joints,
                                      double rate_hz, const std::string& comment) {
  std::ostringstream os;
  if (!comment.empty()) os << "# " << comment << "\n";
  os << "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\njoint_names:\n";
  for (const std::string& j : joints) os << "- " << j << "\n";
  os << "points:\n";
  const int n = trajectory.dof();
  std::vector<double> q(n), qd(n), qdd(n);
  for (const double t : command_times(trajectory.duration_s(), rate_hz)) {
    trajectory.evaluate(t, q.data(), qd.data(), qdd.data());
    os << "- positions:\n";
    for (double x : q) os << "  - " << exact_number_text(x) << "\n";
    write_list(os, "velocities", qd);
    write_list(os, "accelerations", qdd);
    os << "  effort: []\n";
    write_duration(os, t);
  }
  return os.str();
}

SampledTrajectory read_ros_joint_trajectory(const std::string& path, const std::vector<std::string>& joints) {
  const YamlField root = YamlField::load_file(path, formats::ros_joint_trajectory());
  const int n = static_cast<int>(joints.size());
  std::map<std::string, int> robot_index;
  for (int j = 0; j < n; ++j) robot_index[joints[j]] = j;

  // column[i]: the robot joint of the message's i-th joint name.
  const YamlField names = root["joint_names"];
  std::vector<int> column;
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const YamlField f = names.at(i);
    const std::string name = f.as_string();
    const auto it = robot_index.find(name);
    if (it == robot_index.end()) f.fail("'" + name + "' is not a joint of the robot");
    if (seen[it->second]) f.fail("'" + name + "' is named twice");
    seen[it->second] = true;
    column.push_back(it->second);
  }
  for (int j = 0; j < n; ++j)
    if (!seen[j]) names.fail("does not name the robot's joint '" + joints[j] + "'");

  const YamlField points = root["points"];
  if (points.size() < 2)
    points.fail("needs at least 2 points, got " + std::to_string(points.size()));
  if (points.size() > static_cast<std::size_t>(kMaxTrajectorySamples))
    points.fail("has " + std::to_string(points.size()) + " points, more than the largest supported " +
                std::to_string(kMaxTrajectorySamples) + " (kMaxTrajectorySamples)");
  const int samples = static_cast<int>(points.size());
  std::vector<double> times(samples);
  Eigen::MatrixXd m[3] = {Eigen::MatrixXd(samples, n), Eigen::MatrixXd(samples, n), Eigen::MatrixXd(samples, n)};
  Presence presence[3] = {Presence::kAll, Presence::kUnknown, Presence::kUnknown};
  const char* keys[3] = {"positions", "velocities", "accelerations"};
  for (int s = 0; s < samples; ++s) {
    const YamlField point = points.at(static_cast<std::size_t>(s));
    for (int k = 0; k < 3; ++k) {
      const bool present = point.has(keys[k]) && point[keys[k]].size() > 0;
      if (k > 0) {
        const Presence here = present ? Presence::kAll : Presence::kNone;
        if (presence[k] != Presence::kUnknown && presence[k] != here)
          point.fail(std::string(keys[k]) + " are given in some points but not in this one (all or none)");
        presence[k] = here;
        if (!present) continue;
      }
      const YamlField values = point[keys[k]];
      const std::vector<double> v = values.as_numbers();
      if (static_cast<int>(v.size()) != n)
        values.fail("has " + std::to_string(v.size()) + " values for " + std::to_string(n) + " joints");
      for (int i = 0; i < n; ++i) m[k](s, column[i]) = v[i];
    }
    const YamlField when = point["time_from_start"];
    const int sec = when["sec"].as_int(), nanosec = when["nanosec"].as_int();
    if (nanosec < 0 || nanosec >= 1000000000) when["nanosec"].fail("must be in [0, 1e9)");
    times[s] = sec + 1e-9 * nanosec;
    if (s > 0 && !(times[s] > times[s - 1]))
      when.fail("time " + number_text(times[s], 12) + " s does not increase (previous point " +
                number_text(times[s - 1], 12) + " s)");
    if (times[s] - times[0] > kMaxTrajectoryDuration_s)
      when.fail("is more than the largest supported " + number_text(kMaxTrajectoryDuration_s) +
                " s after the first point (kMaxTrajectoryDuration_s)");
  }
  for (int k = 1; k < 3; ++k)
    if (presence[k] != Presence::kAll) m[k].resize(0, 0);
  return SampledTrajectory(std::move(times), std::move(m[0]), std::move(m[1]), std::move(m[2]));
}

}  // namespace knotspan
