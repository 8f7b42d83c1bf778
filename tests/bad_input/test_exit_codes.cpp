// Class of defect: bad input reported as an internal error (exit 1), so that a script cannot tell a broken
// file from a bug.
// Rule: exit 1 is only for real internal errors. Bad input is exit 2 (InputError), a failed write exit 5
// (OutputError); 0, 3 and 4 are results. Checked here on every seed of the fuzz corpora, fed to the command
// that reads that kind of file (the distance corpus is geometry, not a file the CLI reads); the other files
// of this suite assert their own codes (2 and 5) input by input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli/cli_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> corpus(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(source_path("fuzz/corpus/" + target)))
    files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

void expect_not_internal(const std::string& args, const fs::path& seed) {
  const CliResult r = run_knotspan(args);
  EXPECT_GE(r.code, 0) << seed << ": died of a signal\n" << r.out;
  EXPECT_NE(r.code, 1) << seed << ": " << args << "\n" << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << seed << "\n" << r.out;
}

std::string bytes_of(const fs::path& p) {
  return read_text(p.string());
}

TEST(BadInputExitCodes, NoSeedOfTheFuzzCorporaYieldsExitOne) {
  // As fuzz_robot reads its seeds: the first byte picks the file (% 3: URDF, side file, SRDF; an odd / 3 lets
  // a side file name its own SRDF), the rest is that file; the other two are the real UR5e files beside it.
  for (const fs::path& seed : corpus("robot")) {
    const std::string dir = model_copies("exit_robot");
    const std::string bytes = bytes_of(seed);
    if (bytes.empty()) continue;
    const unsigned char pick = static_cast<unsigned char>(bytes[0]);
    const char* names[3] = {"/fuzzed.urdf", "/fuzzed.collision.yaml", "/fuzzed.srdf"};
    const std::string fuzzed = dir + names[pick % 3];
    std::ofstream(fuzzed, std::ios::binary) << bytes.substr(1);
    std::string args = "info --task 0";
    if (pick % 3 == 0)
      args += " --robot " + fuzzed + " --side " + dir + "/ur5e.collision.yaml --srdf " + dir + "/ur5e.srdf";
    if (pick % 3 == 1)
      args += " --side " + fuzzed + ((pick / 3) % 2 == 1 ? "" : " --srdf " + dir + "/ur5e.srdf");
    if (pick % 3 == 2) args += " --srdf " + fuzzed;
    expect_not_internal(args, seed);
  }
  for (const fs::path& seed : corpus("scene")) expect_not_internal("info --scene " + seed.string(), seed);
  for (const fs::path& seed : corpus("tasks"))
    expect_not_internal("info --task 0 --tasks " + seed.string(), seed);
  // A trajectory that reads is executed too (into a scratch folder, never the source tree).
  for (const fs::path& seed : corpus("trajectory"))
    expect_not_internal(
        "verify " + seed.string() + " --no-plot --timestep 0.002 --out " + temp_dir("exit_trajectory"), seed);
  // fuzz_formats' and fuzz_info's seeds: the first byte picks the format, the rest is the file, read here by
  // the command that reads that format (formats::all()'s order: scene, side file, tool, task file,
  // trajectory.json, bench configuration, ROS 2 JointTrajectory; the bench configuration is read by
  // bench --merge only and is left to the bench tests).
  const std::vector<std::string> by_format = {"info --scene ", "info --side ", "info --tool ", "info --tasks ",
                                              "verify --no-plot ", "", "verify --no-plot --csv "};
  const std::vector<std::string> by_info = {"info --scene ", "info --side ", "info --tasks "};
  for (const auto& [target, commands] :
       {std::pair<const char*, const std::vector<std::string>*>{"formats", &by_format}, {"info", &by_info}})
    for (const fs::path& seed : corpus(target)) {
      const std::string bytes = bytes_of(seed);
      if (bytes.empty()) continue;
      const std::size_t pick = static_cast<unsigned char>(bytes[0]) % commands->size();
      const std::string& command = (*commands)[pick];
      if (command.empty()) continue;
      const bool json = std::string(target) == "formats" && pick == 4;
      const std::string dir = temp_dir("exit_formats");
      const std::string file = dir + "/" + seed.filename().string() + (json ? ".json" : ".yaml");
      std::ofstream(file, std::ios::binary) << bytes.substr(1);
      const bool verifies = command.rfind("verify", 0) == 0;
      expect_not_internal(command + file + (verifies ? " --out " + dir : ""), seed);
    }
}

}  // namespace
}  // namespace knotspan::test
