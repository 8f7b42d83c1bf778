// Plans kitchen task N (default 0) with an installed knotspan and executes the plan in MuJoCo.
// Exit 0 when the plan is feasible and passes the verifier.
#include <cstdio>
#include <cstdlib>

#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/request/task_set.hpp"
#include "planner/solve/planner.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

int main(int argc, char** argv) {
  using namespace knotspan;
  const std::string data = KNOTSPAN_DATA_DIR;
  const int index = argc > 1 ? std::atoi(argv[1]) : 0;
  try {
    Scene scene = Scene::load(data + "/scenes/kitchen.yaml");
    RobotModel robot = RobotModel::load(data + "/models/ur5e.urdf");
    robot.base_pose = scene.base_pose;
    const TaskSet tasks = TaskSet::load(data + "/scenes/kitchen_tasks.yaml", robot);
    const Task& task = tasks.tasks.at(index);
    const TrajectoryProblem problem(robot, scene, task.start, task.goal, ProblemOptions{});
    const Plan p = plan(problem, PlanOptions{});
    std::printf("task %d (%s): %s, T = %.3f s, %.3f s compute, %ld evaluations\n", index, task.name.c_str(),
                p.success ? "feasible" : p.failure_reason.c_str(), p.trajectory.duration, p.stats.compute_s,
                p.stats.n_eval);
    if (!p.success) return 3;
    const VerifyReport report = verify(SimModel::build(robot, scene), p.trajectory);
    std::printf("MuJoCo: %s (%zu violations)\n", report.passed ? "PASSED" : "FAILED", report.violations.size());
    return report.passed ? 0 : 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
