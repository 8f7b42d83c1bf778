#include "support/test_paths.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

namespace knotspan::test {

namespace {

// Every temporary folder a test binary made. At exit they are removed when every test passed; after a
// failure they are kept as evidence and listed on stderr (KNOTSPAN_KEEP_TEST_DIRS=1 keeps them always).
class TempDirs {
 public:
  void add(const std::filesystem::path& dir) {
    std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }
  ~TempDirs() {
    const bool keep = std::getenv("KNOTSPAN_KEEP_TEST_DIRS") != nullptr;
    // GoogleTest's UnitTest is never destroyed, so its verdict is still there during static destruction.
    const bool passed = ::testing::UnitTest::GetInstance()->Passed();
    for (const auto& d : dirs_) {
      if (keep || !passed) {
        std::fprintf(stderr, "kept test folder %s\n", d.c_str());
        continue;
      }
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> dirs_;
};

TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}

}  // namespace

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
  temp_dirs().add(dir);
  return dir.string();
}
}  // namespace knotspan::test
