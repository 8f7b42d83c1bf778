// read_trajectory_json on arbitrary bytes; an accepted trajectory is also evaluated, since callers go on to
// sample whatever the reader let through.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_support.hpp"
#include "planner/io/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = knotspan::fuzz::scratch_dir() + "/trajectory.json";
  knotspan::fuzz::write_file(path, data, size);
  knotspan::fuzz::expect_input_error_only("read_trajectory_json", [&] {
    const knotspan::TrajectoryRecord r = knotspan::read_trajectory_json(path);
    const knotspan::SplineTrajectory& t = r.trajectory;
    double q[knotspan::kMaxJoints], qd[knotspan::kMaxJoints], qdd[knotspan::kMaxJoints];
    for (double f : {0.0, 0.37, 1.0}) t.evaluate(f * t.duration, q, qd, qdd);
  });
  return 0;
}
