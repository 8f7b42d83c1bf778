// Class of defect: a bad flag value or an unusable output path found late, after files were read, a plan was
// made or outputs were written (and then reported as an internal error, exit 1), or silently wrapped (a
// negative seed).
// Rule: every flag is checked against its bounds (which live beside the options they fill:
// check_problem_options, check_sim_options, check_render_options, check_csv_rate, parse_seed) and every
// output path (check_output_folder, check_output_file) before any file is read for work: bad input, exit 2,
// one line naming the flag, nothing created.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

constexpr int kBadInput = 2;

// Inputs that do not exist: a command that read a file before checking its flags would name them instead.
const std::string kNoScene = " --scene /nonexistent/scene.yaml";
const std::string kNoTrajectory = " /nonexistent/trajectory.json";

struct Case {
  std::string args, names;  // the command line and what its one-line error must name
};

void expect_refused_first(const Case& c, const std::string& out) {
  const CliResult r = run_knotspan(c.args);
  EXPECT_EQ(r.code, kBadInput) << c.args << "\n" << r.out;
  EXPECT_NE(r.out.find(c.names), std::string::npos) << c.args << "\n" << r.out;
  EXPECT_EQ(r.out.find("/nonexistent/"), std::string::npos) << "a file was read first: " << c.args << "\n" << r.out;
  EXPECT_EQ(r.out.find("planning"), std::string::npos) << c.args << "\n" << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << c.args << "\n" << r.out;
  EXPECT_FALSE(fs::exists(out)) << "created for: " << c.args;
}

TEST(BadInputValidateFirst, EveryOutOfRangeFlagIsRefusedBeforeAnyFileIsRead) {
  const std::string out = temp_dir("validate_flags") + "/never";
  const std::string o = " --out " + out;
  const std::vector<Case> cases = {
      // ProblemOptions (check_problem_options), found before the files, not by the spline after planning.
      {"plan --degree 10" + kNoScene + o, "degree: 10 is above the largest supported 9"},
      {"plan --degree 2" + kNoScene + o, "degree: must be at least 3"},
      {"plan -K 3" + kNoScene + o, "K: must be at least"},
      {"plan --samples-per-span 0" + kNoScene + o, "samples per span"},
      {"bench --degree 10" + kNoScene + o, "degree: 10 is above the largest supported 9"},
      // Seeds: [0, 2^64 - 1], refused outside rather than wrapped.
      {"plan --seed -1" + kNoScene + o, "--seed: '-1' is not an integer"},
      {"plan --seed 18446744073709551616" + kNoScene + o, "--seed: '18446744073709551616'"},
      {"plan --seed 1.5" + kNoScene + o, "--seed: '1.5'"},
      {"plan-and-verify --seed -3" + kNoScene + o, "--seed: '-3'"},
      {"bench --seed -1" + kNoScene + o, "--seed: '-1'"},
      {"bench --seed 99999999999999999999" + kNoScene + o, "--seed: '99999999999999999999'"},
      // trajectory.csv's rate.
      {"plan --csv-rate 0" + kNoScene + o, "--csv-rate: must be in (0, 10000]"},
      {"plan --csv-rate 1e6" + kNoScene + o, "--csv-rate: must be in (0, 10000]"},
      // The simulation and the video (SimOptions, RenderOptions), for every command that takes them.
      {"plan-and-verify --width 0" + kNoScene + o, "--width: must be an even number in [2, 1280]"},
      {"plan-and-verify --width 161" + kNoScene + o, "--width: must be an even number"},
      {"plan-and-verify --width 4000" + kNoScene + o, "--width: must be an even number"},
      {"plan-and-verify --height -2" + kNoScene + o, "--height: must be an even number in [2, 720]"},
      {"plan-and-verify --fps 0" + kNoScene + o, "--fps: must be in [1, 240]"},
      {"plan-and-verify --fps 1000" + kNoScene + o, "--fps: must be in [1, 240]"},
      {"plan-and-verify --timestep 0" + kNoScene + o, "--timestep: must be in [1e-05, 0.002]"},
      {"plan-and-verify --timestep 0.01" + kNoScene + o, "--timestep: must be in [1e-05, 0.002]"},
      {"plan-and-verify --limit-tolerance -1" + kNoScene + o, "--limit-tolerance"},
      {"plan-and-verify --degree 10" + kNoScene + o, "degree: 10 is above the largest supported 9"},
      {"verify --timestep 1e-9" + kNoTrajectory + o, "--timestep: must be in"},
      {"verify --max-tcp-tracking-error 0" + kNoTrajectory + o, "--max-tcp-tracking-error"},
      {"render --width 0" + kNoTrajectory + o, "--width: must be an even number"},
      {"render --fps 500" + kNoTrajectory + o, "--fps: must be in [1, 240]"},
      {"render --timestep 1" + kNoTrajectory + o, "--timestep: must be in"},
      {"render --no-video" + kNoTrajectory + o, "--no-video: leaves render nothing to write"},
  };
  for (const Case& c : cases) expect_refused_first(c, out);
}

TEST(BadInputValidateFirst, AnOutputPathThatCannotTakeOutputsIsRefusedBeforeAnyFileIsRead) {
  const std::string dir = temp_dir("validate_out");
  const std::string file = dir + "/a_file";
  std::ofstream(file) << "not a folder\n";
  // Not writable: as root only a folder of a read-only kind is (root ignores permission bits).
  std::string locked = dir + "/locked";
  fs::create_directories(locked);
  ::chmod(locked.c_str(), 0555);
  if (::geteuid() == 0) locked = "/proc/1";
  for (const std::string& command :
       {"plan" + kNoScene, "plan-and-verify" + kNoScene, "verify" + kNoTrajectory, "render" + kNoTrajectory,
        "bench" + kNoScene}) {
    expect_refused_first({command + " --out " + file, file + ": --out"}, dir + "/never");
    expect_refused_first({command + " --out " + file + "/sub", file + " is a file, not a folder"},
                         dir + "/never");
    expect_refused_first({command + " --out " + locked + "/sub", "is not writable"}, dir + "/never");
  }
  // The folder itself is left as it was.
  EXPECT_EQ(read_text(file), "not a folder\n");
  ::chmod((dir + "/locked").c_str(), 0755);
}

// The flags are checked before the output folder is locked and before anything is read, so a valid command
// after them still runs: the checks refuse only what is out of range.
TEST(BadInputValidateFirst, TheBoundsAdmitTheirEnds) {
  const std::string out = temp_dir("validate_ends") + "/t";
  const CliResult r = run_knotspan("plan --task 0 --seed 18446744073709551615 --csv-rate 10000 --out " + out);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(out + "/trajectory.csv"));
  const CliResult v = run_knotspan("render " + out + "/trajectory.json --width 2 --height 2 --fps 1");
  EXPECT_EQ(v.code, 0) << v.out;
  EXPECT_GT(fs::file_size(out + "/video.mp4"), 0u);
}

}  // namespace
}  // namespace knotspan::test
