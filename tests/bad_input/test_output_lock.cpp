// Class of defect: outputs of different runs mixed in one folder: two concurrent runs into one --out both
// exited 0 and left one task's trajectory.json beside the other's verify.json; a new run left the older
// run's verdict, plot, video or frames beside its own trajectory; bench --merge overwrote a shard it read.
// Rule: one run per folder. OutputFolder holds an exclusive flock on <dir>/.knotspan.lock from before
// planning to after the commit; a second run does not wait: exit 2 naming the folder and the pid of the
// holder, before it reads a file. Every commit removes the older files its own make stale (a new trajectory:
// the verification, video and frames; a new verification: the older verification's files; a new video: the
// older frames), the verdict last. bench --merge refuses an --out that is one of its inputs.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bad_input/output_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

constexpr int kBadInput = 2;

// Planning that takes tens of seconds (a fifth of that under sanitizers would still be seconds).
const std::string kSlowPlan = "plan --task 5 --method baseline -K 40 --samples-per-span 40";

TEST(BadInputOutputLock, ASecondRunIntoAFolderInUseIsRefusedNamingTheHolder) {
  const std::string dir = temp_dir("lock_held");
  const std::string out = dir + "/t";
  ASSERT_EQ(run_knotspan("plan --task 0 --out " + out).code, 0);
  // This process holds the folder as a run would.
  const int fd = ::open((out + "/.knotspan.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::write(fd, pid.data(), pid.size()), static_cast<ssize_t>(pid.size()));
  const auto before = folder_contents(out);
  for (const std::string& command : std::vector<std::string>{
           "plan --task 1", "plan-and-verify --task 1", "verify " + out + "/trajectory.json",
           "render " + out + "/trajectory.json", "bench --tasks 0 --runs 1 --methods spdup3"}) {
    const CliResult r = run_knotspan(command + " --out " + out);
    EXPECT_EQ(r.code, kBadInput) << command << "\n" << r.out;
    EXPECT_NE(r.out.find(out + ": --out"), std::string::npos) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("is in use by another knotspan run (pid " + pid + ")"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("planning"), std::string::npos) << "refused only after planning: " << command;
    EXPECT_TRUE(folder_contents(out) == before) << command;
  }
  ::close(fd);  // released: the next run may have the folder
  ::unlink((out + "/.knotspan.lock").c_str());
  EXPECT_EQ(run_knotspan("plan --task 1 --out " + out).code, 0);
  EXPECT_FALSE(fs::exists(out + "/.knotspan.lock")) << "a finished run leaves its lock file behind";
}

TEST(BadInputOutputLock, TwoConcurrentRunsNeverMixTheirFiles) {
  const std::string out = temp_dir("lock_concurrent") + "/t";
  KnotspanProcess first(kSlowPlan + " --out " + out);
  ASSERT_TRUE(first.wait_until([&] { return first.said("knotspan: planning"); })) << first.output();
  const CliResult second = run_knotspan("plan-and-verify --task 1 --no-video --no-plot --out " + out);
  EXPECT_EQ(second.code, kBadInput) << second.out;
  EXPECT_NE(second.out.find("(pid " + std::to_string(first.pid()) + ")"), std::string::npos) << second.out;
  ::kill(first.pid(), SIGTERM);
  first.wait();
  EXPECT_FALSE(fs::exists(out)) << "the interrupted run's folder stays behind";
  // Now the folder is free, and holds one run's files.
  const CliResult again = run_knotspan("plan-and-verify --task 1 --no-video --no-plot --out " + out);
  ASSERT_EQ(again.code, 0) << again.out;
  EXPECT_NE(read_json(out + "/trajectory.json")["task"].get<std::string>().find("task 1 "), std::string::npos);
  EXPECT_TRUE(read_json(out + "/verify.json")["passed"].get<bool>());
}

TEST(BadInputOutputLock, ANewRunRemovesTheOlderFilesThatNoLongerMatch) {
  const std::string out = temp_dir("lock_stale") + "/t";
  ASSERT_EQ(run_knotspan("plan-and-verify --task 0 --no-video --out " + out).code, 0);
  ASSERT_EQ(run_knotspan("render " + out + "/trajectory.json --width 32 --height 18 --fps 4 --pngs").code, 0);
  ASSERT_TRUE(fs::exists(out + "/frame_00006.png"));  // (T + 0.5 s) x 4 fps + 1 frames, T > 1 s
  ASSERT_TRUE(fs::exists(out + "/verify.png"));
  // A render with fewer frames: the older ones beyond them go, the verification stays.
  ASSERT_EQ(run_knotspan("render " + out + "/trajectory.json --width 32 --height 18 --fps 1 --pngs").code, 0);
  EXPECT_TRUE(fs::exists(out + "/frame_00002.png"));
  EXPECT_FALSE(fs::exists(out + "/frame_00006.png")) << "a frame of the older render";
  EXPECT_TRUE(fs::exists(out + "/verify.json"));
  // A new verification without a plot: the older plot goes, the trajectory and the video stay.
  const std::string trajectory = read_text(out + "/trajectory.json");
  ASSERT_EQ(run_knotspan("verify " + out + "/trajectory.json --no-plot").code, 0);
  EXPECT_FALSE(fs::exists(out + "/verify.png"));
  EXPECT_TRUE(fs::exists(out + "/verify.json") && fs::exists(out + "/video.mp4"));
  EXPECT_EQ(read_text(out + "/trajectory.json"), trajectory);
  // A new trajectory: nothing that described the older one stays.
  ASSERT_EQ(run_knotspan("plan --task 1 --out " + out).code, 0);
  const auto files = folder_contents(out);
  EXPECT_EQ(files.size(), 2u) << "left: " << [&] {
    std::string names;
    for (const auto& [name, bytes] : files) names += name + " ";
    return names;
  }();
  EXPECT_TRUE(files.count("trajectory.json") && files.count("trajectory.csv"));
  EXPECT_NE(read_json(out + "/trajectory.json")["task"].get<std::string>().find("task 1 "), std::string::npos);
}

TEST(BadInputOutputLock, BenchMergeRefusesAnOutThatIsOneOfItsInputs) {
  const std::string dir = temp_dir("lock_merge");
  for (const char* shard : {"/a", "/b"}) {
    fs::create_directories(dir + shard);
    std::ofstream(dir + shard + "/runs.csv") << "a shard's rows\n";
  }
  fs::create_symlink(dir + "/a", dir + "/link_to_a");
  const auto before = folder_contents(dir + "/a");
  for (const std::string& out : {dir + "/a", dir + "/a/", dir + "/a/.", dir + "/b/../a", dir + "/link_to_a"}) {
    const CliResult r = run_knotspan("bench --merge " + dir + "/a " + dir + "/b --out " + out);
    EXPECT_EQ(r.code, kBadInput) << out << "\n" << r.out;
    EXPECT_NE(r.out.find("is one of the shard folders given to --merge"), std::string::npos) << r.out;
    EXPECT_TRUE(folder_contents(dir + "/a") == before) << out;
  }
}

}  // namespace
}  // namespace knotspan::test
