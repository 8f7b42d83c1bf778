// What `knotspan info` does, on a world with one file replaced by the input: the first byte picks which
// (scene, side file, task file); the rest is that file, the others the real UR5e and kitchen files. The
// robot, scene and tasks load or throw InputError; then every task state's clearance is described (the step
// that crashed on a scene without obstacles and a robot without a shape checked against the scene).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_support.hpp"
#include "planner/request/task_set.hpp"
#include "planner/world/clearance_text.hpp"
#include "planner/world/world.hpp"

namespace {

struct RealFiles {
  std::string urdf, side, srdf, scene, tasks;
};

const RealFiles& real_files() {
  static const RealFiles files{
      knotspan::fuzz::copy_source_file("models/ur5e.urdf", "ur5e.urdf"),
      knotspan::fuzz::copy_source_file("models/ur5e.collision.yaml", "ur5e.collision.yaml"),
      knotspan::fuzz::copy_source_file("models/ur5e.srdf", "ur5e.srdf"),
      knotspan::fuzz::copy_source_file("scenes/kitchen.yaml", "kitchen.yaml"),
      knotspan::fuzz::copy_source_file("scenes/kitchen_tasks.yaml", "kitchen_tasks.yaml")};
  return files;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const RealFiles& real = real_files();
  const int which = data[0] % 3;
  const std::string& dir = knotspan::fuzz::scratch_dir();
  static const std::string fuzzed[3] = {dir + "/fuzzed_scene.yaml", dir + "/fuzzed.collision.yaml",
                                        dir + "/fuzzed_tasks.yaml"};
  knotspan::fuzz::write_file(fuzzed[which], data + 1, size - 1);
  knotspan::fuzz::expect_input_error_only("info", [&] {
    const knotspan::World world = knotspan::World::load(
        knotspan::RobotFiles{real.urdf, which == 1 ? fuzzed[1] : real.side, real.srdf, ""},
        which == 0 ? fuzzed[0] : real.scene);
    const knotspan::TaskSet tasks =
        knotspan::TaskSet::load(which == 2 ? fuzzed[2] : real.tasks, world.robot());
    // A few tasks suffice: every state goes through the same description.
    for (std::size_t t = 0; t < tasks.tasks.size() && t < 4; ++t)
      for (const knotspan::BoundaryState* s : {&tasks.tasks[t].start, &tasks.tasks[t].goal})
        (void)knotspan::clearance_text(world.robot(), world.scene(), s->q.data());
  });
  return 0;
}
