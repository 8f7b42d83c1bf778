#pragma once
// What every subcommand shares: loading the robot, scene and task from the command line, and output helpers.
#include <CLI/CLI.hpp>
#include <string>

#include "planner/problem/problem_options.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/scene/tasks.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan::cli {

// Default data files ship with the source tree; the build records where it is.
std::string default_path(const std::string& relative);

struct ModelArgs {
  std::string robot = default_path("models/ur5e.urdf");
  std::string side, srdf;
  std::string scene = default_path("scenes/kitchen.yaml");
  void add(CLI::App& app);
};

struct World {
  RobotModel robot;
  Scene scene;
};
// Loads both and stands the robot on the scene's base pose.
World load_world(const ModelArgs& args);

struct TaskArgs {
  std::string tasks = default_path("scenes/kitchen_tasks.yaml");
  int task = 0;
  std::string start, goal, start_velocity, goal_velocity, start_acceleration, goal_acceleration;
  void add(CLI::App& app);
};
// The task by index from the task file, or from --start/--goal; checks lengths, finiteness and limits.
Task resolve_task(const TaskArgs& args, const RobotModel& robot);
// A start or goal in collision is bad input: names the robot shape and the obstacle.
void check_collision_free(const RobotModel& robot, const Scene& scene, const Task& task);

struct ProblemArgs {
  ProblemOptions options;
  std::string distance = "fast";
  void add(CLI::App& app);
  ProblemOptions resolve() const;  // parses the distance backend name
};

struct SolverArgs {
  PlanOptions options;
  std::string method = "spdup3";
  std::string guess = "default";
  std::string solver = "slsqp";
  void add(CLI::App& app, bool with_guess);
  PlanOptions resolve() const;  // parses method and guess names
};

JointVector parse_joint_list(const std::string& text, int dof, const std::string& flag);

// "0,5,9-12" -> {0, 5, 9, 10, 11, 12}, each in [0, count).
std::vector<int> parse_index_list(const std::string& text, int count, const std::string& flag);

}  // namespace knotspan::cli
