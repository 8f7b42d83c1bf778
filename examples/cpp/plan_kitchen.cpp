// Plans kitchen task N (default 0) with an installed knotspan and executes the plan in MuJoCo.
// Exit 0 when the plan is feasible and passes the verifier.
#include <cstdio>
#include <cstdlib>

#include "planner/request/task_set.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/solve/planner.hpp"
#include "planner/world/world.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"

int main(int argc, char** argv) {
  using namespace knotspan;
  const std::string data = KNOTSPAN_DATA_DIR;
  const int index = argc > 1 ? std::atoi(argv[1]) : 0;
  try {
    // The UR5e standing on the kitchen's base pose.
    const World world =
        World::load(RobotFiles{data + "/models/ur5e.urdf", "", ""}, data + "/scenes/kitchen.yaml");
    const TaskSet tasks = TaskSet::load(data + "/scenes/kitchen_tasks.yaml", world.robot());
    const Task& task = tasks.tasks.at(index);
    const Plan p = plan(PlanRequest(world, task.start, task.goal));
    std::printf("task %d (%s): %s, T = %.3f s, %.3f s compute, %ld evaluations\n", index, task.name.c_str(),
                p.success ? "feasible" : p.failure_reason.c_str(), p.trajectory.duration, p.stats.compute_s,
                p.stats.n_eval);
    if (!p.success) return 3;
    const VerifyReport report = verify(SimModel::build(world), p.trajectory);
    std::printf("MuJoCo: %s (%zu violations)\n", report.passed ? "PASSED" : "FAILED",
                report.violations.size());
    return report.passed ? 0 : 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
