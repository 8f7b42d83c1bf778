#pragma once
// The default robot, scene and tasks, loaded once per test binary.
#include "planner/problem/trajectory_problem.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/request/task_set.hpp"
#include "support/test_paths.hpp"

namespace knotspan::test {

struct Kitchen {
  RobotModel robot;
  Scene scene;
  TaskSet tasks;
};

inline const Kitchen& kitchen() {
  static const Kitchen k = [] {
    Kitchen out;
    out.scene = Scene::load(source_path("scenes/kitchen.yaml"));
    out.robot = RobotModel::load(source_path("models/ur5e.urdf"));
    out.robot.base_pose = out.scene.base_pose;
    out.tasks = TaskSet::load(source_path("scenes/kitchen_tasks.yaml"), out.robot);
    return out;
  }();
  return k;
}

// Kitchen task `task` as a problem with the default options.
inline TrajectoryProblem kitchen_problem(int task, const ProblemOptions& options = {}) {
  const Kitchen& k = kitchen();
  const Task& t = k.tasks.tasks[task];
  return TrajectoryProblem(k.robot, k.scene, t.start, t.goal, options);
}

}  // namespace knotspan::test
