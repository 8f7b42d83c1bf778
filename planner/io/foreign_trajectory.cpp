#include "planner/io/foreign_trajectory.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "planner/io/ros_joint_trajectory.hpp"
#include "planner/io/trajectory_csv.hpp"
#include "planner/io/urscript_servoj.hpp"

namespace knotspan {

ForeignFormat foreign_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") return ForeignFormat::kRosJointTrajectory;
  if (ext == ".script" || ext == ".urscript") return ForeignFormat::kUrScript;
  return ForeignFormat::kCsv;
}

const char* foreign_format_name(ForeignFormat f) {
  switch (f) {
    case ForeignFormat::kRosJointTrajectory:
      return "ROS 2 JointTrajectory YAML";
    case ForeignFormat::kUrScript:
      return "URScript servoj";
    case ForeignFormat::kCsv:
      break;
  }
  return "CSV";
}

SampledTrajectory read_foreign_trajectory(const std::string& path, const std::vector<std::string>& joints) {
  switch (foreign_format_of(path)) {
    case ForeignFormat::kRosJointTrajectory:
      return read_ros_joint_trajectory(path, joints);
    case ForeignFormat::kUrScript:
      return read_urscript_servoj(path, joints);
    case ForeignFormat::kCsv:
      break;
  }
  return read_trajectory_csv(path, joints);
}

}  // namespace knotspan
