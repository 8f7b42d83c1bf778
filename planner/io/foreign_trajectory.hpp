#pragma once
// A trajectory another program wrote (or knotspan exported), for `verify --csv` and `render --csv`: the
// form is told by the file's extension, and every report names the form it was read as.
#include <string>
#include <vector>

#include "planner/spline/sampled_trajectory.hpp"

namespace knotspan {

enum class ForeignFormat {
  kCsv,                 // t,<joint>_q,... (trajectory_csv.hpp): any extension not below
  kRosJointTrajectory,  // .yaml, .yml: trajectory_msgs/JointTrajectory (ros_joint_trajectory.hpp)
  kUrScript,            // .script, .urscript: servoj targets (urscript_servoj.hpp)
};

ForeignFormat foreign_format_of(const std::string& path);
const char* foreign_format_name(ForeignFormat f);  // "CSV", "ROS 2 JointTrajectory YAML", "URScript servoj"

// Reads `path` in the form its extension tells, for a robot with `joints`; InputError as each reader says.
SampledTrajectory read_foreign_trajectory(const std::string& path, const std::vector<std::string>& joints);

}  // namespace knotspan
