// RobotModel::load with one of its three files replaced by the input: the first byte picks which one (URDF,
// side file, SRDF); the rest is that file. The other two are the real UR5e files, copied next to it.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_support.hpp"
#include "planner/robot/robot_model.hpp"

namespace {

struct RealFiles {
  std::string urdf, side, srdf;
};

const RealFiles& real_files() {
  // The real side file names its SRDF relatively, so both sit side by side under their own names.
  static const RealFiles files{
      knotspan::fuzz::copy_source_file("models/ur5e.urdf", "ur5e.urdf"),
      knotspan::fuzz::copy_source_file("models/ur5e.collision.yaml", "ur5e.collision.yaml"),
      knotspan::fuzz::copy_source_file("models/ur5e.srdf", "ur5e.srdf")};
  return files;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const RealFiles& real = real_files();
  const int which = data[0] % 3;
  const std::string& dir = knotspan::fuzz::scratch_dir();
  static const std::string fuzzed[3] = {dir + "/fuzzed.urdf", dir + "/fuzzed.collision.yaml",
                                        dir + "/fuzzed.srdf"};
  knotspan::fuzz::write_file(fuzzed[which], data + 1, size - 1);
  knotspan::RobotFiles files{real.urdf, real.side, real.srdf, ""};  // no tool
  if (which == 0) files.urdf = fuzzed[0];
  if (which == 1) {
    files.side = fuzzed[1];
    // Half the side-file inputs leave the SRDF to the file's own 'srdf:' entry, so that path is fuzzed too.
    if ((data[0] / 3) % 2 == 1) files.srdf.clear();
  }
  if (which == 2) files.srdf = fuzzed[2];
  knotspan::fuzz::expect_input_error_only("RobotModel::load", [&] { knotspan::RobotModel::load(files); });
  return 0;
}
