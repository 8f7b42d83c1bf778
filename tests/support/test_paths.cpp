#include "support/test_paths.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>

namespace knotspan::test {
std::string source_path(const std::string& relative) {
  return std::string(KNOTSPAN_SOURCE_DIR) + "/" + relative;
}
std::string binary_path(const std::string& relative) {
  return std::string(KNOTSPAN_BINARY_DIR) + "/" + relative;
}
std::string temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto dir = std::filesystem::temp_directory_path() /
             ("knotspan_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}
}  // namespace knotspan::test
