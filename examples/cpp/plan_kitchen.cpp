// Plans kitchen task N (default 0) with an installed knotspan and executes the plan in MuJoCo.
// Exit codes as the CLI's: 0 feasible and passed the verifier, 3 no feasible plan, 4 failed in MuJoCo,
// 2 bad input, 1 internal error.
#include <cstdio>
#include <cstdlib>
#include <string>

// Only knotspan's public headers (include/knotspan/); the internal ones they include are installed with them.
#include "knotspan/errors.hpp"
#include "knotspan/plan.hpp"
#include "knotspan/verify.hpp"
#include "knotspan/version.hpp"
#include "knotspan/world.hpp"

int main(int argc, char** argv) {
  using namespace knotspan;
  const std::string data = KNOTSPAN_DATA_DIR;
  const int index = argc > 1 ? std::atoi(argv[1]) : 0;
  try {
    // The UR5e standing on the kitchen's base pose.
    const World world =
        World::load(RobotFiles{data + "/models/ur5e.urdf", "", ""}, data + "/scenes/kitchen.yaml");
    const TaskSet tasks = TaskSet::load(data + "/scenes/kitchen_tasks.yaml", world.robot());
    if (index < 0 || index >= static_cast<int>(tasks.tasks.size()))
      throw_input_error(data + "/scenes/kitchen_tasks.yaml", "task",
                        std::to_string(index) + " is outside 0.." + std::to_string(tasks.tasks.size() - 1));
    const Task& task = tasks.tasks[index];
    const Plan p = plan(PlanRequest(world, task.start, task.goal));
    std::printf("knotspan %s, task %d (%s): %s, T = %.3f s, %.3f s compute, %ld evaluations\n", version(),
                index, task.name.c_str(), p.success ? "feasible" : p.failure_reason.c_str(),
                p.trajectory.duration, p.stats.compute_s, p.stats.n_eval);
    if (!p.success) return 3;
    const VerifyReport report = verify(SimModel::build(world), p.trajectory);
    std::printf("MuJoCo: %s (%zu violations)\n", report.passed ? "PASSED" : "FAILED",
                report.violations.size());
    return report.passed ? 0 : 4;
  } catch (const InputError& e) {  // a missing or malformed file, a task out of range: the CLI's exit 2
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());  // e.g. SimError
    return 1;
  }
}
