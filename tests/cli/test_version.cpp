// The version has one source, CMakeLists.txt's project(knotspan VERSION x.y.z): `knotspan --version` prints
// it, knotspan::version() returns it, and every trajectory.json the command writes records it, while a file
// written before the field existed still reads and a value that is no version is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli/cli_support.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/version.hpp"

namespace knotspan {
namespace {

// The x.y.z of project(knotspan VERSION x.y.z ...) in the top-level CMakeLists.txt.
std::string cmake_project_version() {
  const std::string text = test::read_text(test::source_path("CMakeLists.txt"));
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(project\(knotspan VERSION (\d+\.\d+\.\d+))")))
    throw std::runtime_error("no project(knotspan VERSION x.y.z) in CMakeLists.txt");
  return m[1];
}

TEST(Version, TheCommandAndTheLibraryReportTheCMakeProjectVersion) {
  const std::string version = cmake_project_version();
  const test::CliResult r = test::run_knotspan("--version");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "knotspan " + version + "\n");
  EXPECT_EQ(std::string(knotspan::version()), version);
}

TEST(Version, EveryWrittenTrajectoryRecordsItAndAFileWithoutItStillReads) {
  const std::string out = test::temp_dir("version_plan") + "/task0";
  const test::CliResult r = test::run_knotspan("plan --task 0 --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  nlohmann::json j = test::read_json(out + "/trajectory.json");
  ASSERT_TRUE(j.contains("knotspan_version")) << j.dump(2);
  EXPECT_EQ(j["knotspan_version"], cmake_project_version());
  EXPECT_NO_THROW(read_trajectory_json(out + "/trajectory.json"));

  j.erase("knotspan_version");  // as a file of an older version was written
  const std::string older = out + "/older.json";
  std::ofstream(older) << j.dump(2);
  EXPECT_NO_THROW(read_trajectory_json(older));

  for (const nlohmann::json& bad : {nlohmann::json(9), nlohmann::json("nine")}) {
    j["knotspan_version"] = bad;
    const std::string wrong = out + "/wrong.json";
    std::ofstream(wrong) << j.dump(2);
    try {
      read_trajectory_json(wrong);
      ADD_FAILURE() << "knotspan_version " << bad.dump() << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("knotspan_version: expected a version x.y.z"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace knotspan
