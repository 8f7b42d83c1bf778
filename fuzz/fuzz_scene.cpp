// Scene::load on arbitrary bytes: a scene or an InputError, nothing else.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_support.hpp"
#include "planner/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = knotspan::fuzz::scratch_dir() + "/scene.yaml";
  knotspan::fuzz::write_file(path, data, size);
  knotspan::fuzz::expect_input_error_only("Scene::load", [&] { knotspan::Scene::load(path); });
  return 0;
}
