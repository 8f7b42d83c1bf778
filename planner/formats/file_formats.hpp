#pragma once
// The declared schema of every file format knotspan reads (planner/util/schema.hpp): the one place that says
// which keys each file may hold. Each format's reader holds its file against this schema before it reads a
// value, and may ask for nothing else; `knotspan formats` and the docs print them; tests/bad_input walks
// them.
#include <string>
#include <vector>

#include "planner/util/schema.hpp"

namespace knotspan::formats {

const schema::NodePtr& scene();       // scene YAML (planner/scene/scene.cpp)
const schema::NodePtr& side_file();   // a robot's side file, <urdf stem>.collision.yaml (robot_loader.cpp)
const schema::NodePtr& tool();        // a tool file (planner/robot/tool_loader.cpp)
const schema::NodePtr& task_file();   // a task set (planner/request/task_set.cpp)
const schema::NodePtr& trajectory();  // trajectory.json (planner/io/trajectory_io.cpp)
const schema::NodePtr& bench_configuration();  // a bench folder's configuration.json (apps/bench_shard.cpp)
// trajectory_msgs/JointTrajectory as YAML (planner/io/ros_joint_trajectory.cpp)
const schema::NodePtr& ros_joint_trajectory();
// a plant set for verify --plant (sim/plant_set.cpp)
const schema::NodePtr& plant_set();
// moveit_msgs/PlanningScene as YAML, read as a scene (planner/scene/moveit_scene.cpp)
const schema::NodePtr& moveit_planning_scene();
// moveit_msgs/MotionPlanRequest as YAML, read as a task set of one (planner/request/moveit_request.cpp)
const schema::NodePtr& moveit_motion_plan_request();

// The one value trajectory.json's `format` may have (older files without it are read as this).
inline constexpr const char* kTrajectoryFormat = "knotspan-trajectory-1";

// The elements an SRDF may hold (MoveIt's SRDF; knotspan reads disable_collisions and checks the others'
// names), with the attributes knotspan reads of each ({}: not read, any attributes).
struct XmlElement {
  std::string name;
  std::vector<std::string> attributes;
  std::string doc;
};
const std::vector<XmlElement>& srdf_elements();

struct FileFormat {
  std::string name;         // "scene", "side file", ...
  std::string description;  // one line
  schema::NodePtr schema;
  std::string example;  // a shipped file of the format, relative to the data directory
};
// Every YAML and JSON format above, in the order the docs list them.
const std::vector<FileFormat>& all();

}  // namespace knotspan::formats
