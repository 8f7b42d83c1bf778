// Class of defect: an output left half-written or mixed after a failed write: a full disk left a truncated
// verify.csv beside a verify.json saying passed, or trajectory.json plus `*.tmp`; ffmpeg wrote straight to
// video.mp4, so a full disk gave exit 0 and a broken video; one fixed temporary name let two writers collide.
// Rule: every output is staged under a unique temporary name in its folder (StagedFile) and renamed only when
// complete and synced; a run commits its files together, the verdict last (OutputFolder). A failed write
// removes every temporary, keeps the folder's earlier files byte for byte, and exits 5 naming the file and
// the system's reason; no report claims a verdict.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "bad_input/output_support.hpp"
#include "planner/io/atomic_file.hpp"
#include "planner/io/output_folder.hpp"
#include "sim/frame_writers.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

constexpr int kOutputFailed = 5;

// The files of a plan-and-verify --no-video run, in the order it stages them (verify.json, the verdict, is
// put in place last but staged last too).
const std::vector<std::string> kStagedInOrder = {"trajectory.json", "trajectory.csv", "model.xml",  "verify.csv",
                                                 "verify.png",      "report.html",    "verify.json"};

// One run into `out` under a file size limit that stops it at `expected`: exit 5 naming the file and the
// reason, no verdict claimed, the earlier files byte for byte, no temporary.
void expect_failed_write_changes_nothing(const std::string& args, long limit, const std::string& expected,
                                         const std::string& out) {
  const auto before = folder_contents(out);
  KnotspanProcess run(args + " --out " + out, limit);
  const int code = run.exit_code();
  const std::string said = run.output();
  EXPECT_EQ(code, kOutputFailed) << args << " (limit " << limit << ")\n" << said;
  EXPECT_NE(said.find("cannot write "), std::string::npos) << said;
  EXPECT_NE(said.find(expected), std::string::npos) << "expected a failure at " << expected << "\n" << said;
  EXPECT_NE(said.find("File too large"), std::string::npos) << said;
  EXPECT_EQ(said.find("PASSED"), std::string::npos) << "a verdict beside a failed write";
  EXPECT_TRUE(folder_contents(out) == before) << "the earlier files changed at a failure in " << expected;
  EXPECT_TRUE(temporaries_in(out).empty()) << expected;
}

TEST(BadInputAtomicOutputs, AFullDiskLeavesTheEarlierGoodFilesAndNoTemporaryFile) {
  // The earlier run's complete folder.
  const std::string out = temp_dir("atomic_full") + "/t";
  ASSERT_EQ(run_knotspan("plan-and-verify --task 0 --no-video --out " + out).code, 0);
  ASSERT_EQ(folder_contents(out).size(), kStagedInOrder.size());
  // The new run's file sizes, to place a size limit under each file in turn.
  const std::string scratch = temp_dir("atomic_sizes") + "/t";
  ASSERT_EQ(run_knotspan("plan-and-verify --task 1 --no-video --out " + scratch).code, 0);
  auto size_of = [&](const std::string& n) { return static_cast<double>(fs::file_size(scratch + "/" + n)); };
  // Planning alone writes no scratch file: the first output is the first to fail.
  expect_failed_write_changes_nothing("plan --task 1", static_cast<long>(0.9 * size_of("trajectory.json")),
                                      out + "/trajectory.json", out);
  // The verification first imports the URDF through a scratch copy: under a limit below that, the copy
  // fails (a full scratch folder is not a bad robot), after it the outputs in staging order.
  const double scratch_copy = static_cast<double>(fs::file_size(source_path("models/ur5e.urdf")));
  expect_failed_write_changes_nothing("plan-and-verify --task 1 --no-video", static_cast<long>(0.5 * scratch_copy),
                                      "knotspan_import_", out);
  std::vector<std::string> failing_seen;
  for (const std::string& name : kStagedInOrder) {
    const long limit = static_cast<long>(0.9 * size_of(name));
    if (limit < 2 * scratch_copy) continue;
    // The first file in staging order larger than the limit is where the write fails; only a clear margin
    // counts (the timings in the JSON files make their sizes vary by a few bytes).
    std::string expected;
    bool clear = true;
    for (const std::string& n : kStagedInOrder) {
      if (size_of(n) > limit) {
        expected = n;
        clear = clear && size_of(n) > 1.05 * limit;
        break;
      }
      clear = clear && size_of(n) < 0.95 * limit;
    }
    if (!clear || std::find(failing_seen.begin(), failing_seen.end(), expected) != failing_seen.end()) continue;
    failing_seen.push_back(expected);
    expect_failed_write_changes_nothing("plan-and-verify --task 1 --no-video", limit, out + "/" + expected, out);
  }
  EXPECT_EQ(failing_seen, (std::vector<std::string>{"trajectory.csv", "verify.csv"}));
}

TEST(BadInputAtomicOutputs, AFailedVideoKeepsTheEarlierVideoAndExitsFive) {
  const std::string out = temp_dir("atomic_video") + "/t";
  ASSERT_EQ(run_knotspan("plan --task 0 --out " + out).code, 0);
  ASSERT_EQ(run_knotspan("render " + out + "/trajectory.json --width 32 --height 18 --fps 1").code, 0);
  const auto before = folder_contents(out);
  ASSERT_TRUE(before.count("video.mp4"));
  // A larger video than the limit allows (above the URDF's scratch copy): ffmpeg's write fails, and its own
  // message says so.
  const long limit =
      std::max<long>(static_cast<long>(before.at("video.mp4").size()) + 4096,
                     static_cast<long>(1.3 * static_cast<double>(fs::file_size(source_path("models/ur5e.urdf")))));
  // ~20 kB of video (twice the limit) in 17 frames.
  KnotspanProcess run("render " + out + "/trajectory.json --width 480 --height 270 --fps 10", limit);
  EXPECT_EQ(run.exit_code(), kOutputFailed) << run.output();
  EXPECT_NE(run.output().find("cannot write " + out + "/video.mp4: ffmpeg"), std::string::npos) << run.output();
  EXPECT_TRUE(folder_contents(out) == before);
  EXPECT_TRUE(temporaries_in(out).empty());
  EXPECT_TRUE(processes_mentioning(out).empty());
}

// SIGKILL leaves no chance to clean up: the next run that takes the folder removes the temporaries of dead
// processes (never those of live ones, which may be a library call that takes no lock).
TEST(BadInputAtomicOutputs, TheTemporaryOfAKilledRunIsRemovedByTheNextRunInItsFolder) {
  const std::string out = temp_dir("atomic_killed") + "/t";
  ASSERT_EQ(run_knotspan("plan --task 0 --out " + out).code, 0);
  KnotspanProcess killed("render " + out + "/trajectory.json --width 1280 --height 720 --fps 240");
  ASSERT_TRUE(killed.wait_until([&] { return !temporaries_in(out).empty(); })) << killed.output();
  ::kill(killed.pid(), SIGKILL);
  killed.wait();
  // ffmpeg, left with the end of its input, finishes into the temporary and exits.
  for (int i = 0; i < 3000 && !processes_mentioning(out).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(processes_mentioning(out).empty());
  const std::vector<std::string> left = temporaries_in(out);
  ASSERT_EQ(left.size(), 1u);
  const std::string live = "." + std::string("video.mp4.knotspan-") + std::to_string(::getpid()) + "-abcdef.mp4";
  std::ofstream(out + "/" + live) << "a live writer's bytes";
  ASSERT_EQ(run_knotspan("plan --task 1 --out " + out).code, 0);
  EXPECT_FALSE(fs::exists(out + "/" + left[0])) << "the killed run's temporary stays";
  EXPECT_TRUE(fs::exists(out + "/" + live)) << "a live process's temporary was removed";
  EXPECT_FALSE(fs::exists(out + "/video.mp4"));
  fs::remove(out + "/" + live);
}

// ffmpeg 5 exits 0 after a failed trailer write, so the video's own structure decides: a whole MP4 passes,
// every truncation of it fails.
TEST(BadInputAtomicOutputs, ATruncatedVideoIsToldFromAWholeOne) {
  const std::string out = temp_dir("atomic_mp4") + "/t";
  ASSERT_EQ(run_knotspan("plan --task 0 --out " + out).code, 0);
  ASSERT_EQ(run_knotspan("render " + out + "/trajectory.json --width 64 --height 36 --fps 5").code, 0);
  const std::string whole = read_text(out + "/video.mp4");
  EXPECT_EQ(mp4_defect(out + "/video.mp4"), "");
  const std::string cut = out + "/cut.mp4";
  for (double fraction : {0.0, 0.001, 0.1, 0.5, 0.9, 0.999}) {
    std::ofstream(cut, std::ios::binary) << whole.substr(0, static_cast<std::size_t>(fraction * whole.size()));
    EXPECT_NE(mp4_defect(cut), "") << "a cut at " << fraction << " of " << whole.size() << " bytes passed";
  }
  std::ofstream(cut, std::ios::binary) << whole << "x";
  EXPECT_NE(mp4_defect(cut), "") << "a byte beyond the last box";
}

// The library's writers: in a child process under a file size limit, a write that does not fit is an
// OutputError, the older file stays, and no temporary is left.
TEST(BadInputAtomicOutputs, AStagedFileThatCannotBeCompletedLeavesTheOlderFile) {
  const std::string dir = temp_dir("atomic_library");
  const std::string path = dir + "/data.json";
  write_file_atomically(path, "old\n");
  const pid_t child = fork();
  if (child == 0) {
    const rlimit limit{1024, 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
    signal(SIGXFSZ, SIG_IGN);
    int code = 0;
    try {
      write_file_atomically(path, std::string(4096, 'x'));
      code = 10;  // the write should not have fitted
    } catch (const OutputError& e) {
      code = std::string(e.what()).find("cannot write " + path + ": File too large") == 0 ? 0 : 11;
    } catch (...) {
      code = 12;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(read_text(path), "old\n");
  EXPECT_TRUE(temporaries_in(dir).empty());
}

// Two writers of one file at once stage under different names: neither truncates the other's bytes, and
// the file is one of the two, complete. Committed files get the usual mode (0666 less the umask).
TEST(BadInputAtomicOutputs, ConcurrentWritersOfOneFileNeverMixTheirBytes) {
  const std::string dir = temp_dir("atomic_two");
  const std::string path = dir + "/same.csv";
  StagedFile a(path), b(path);
  EXPECT_NE(a.temp_path(), b.temp_path());
  a.write(std::string(100000, 'a'));
  b.write(std::string(10, 'b'));
  a.write("\n");
  b.commit();
  a.commit();
  EXPECT_EQ(read_text(path), std::string(100000, 'a') + "\n");
  EXPECT_TRUE(temporaries_in(dir).empty());
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
  {
    StagedFile abandoned(path);
    abandoned.write("half");
  }  // an exception would unwind the same way
  EXPECT_EQ(read_text(path), std::string(100000, 'a') + "\n");
  EXPECT_TRUE(temporaries_in(dir).empty());
}

// A folder's commit: nothing appears before it, the verdict appears after the files it describes, and an
// abandoned run leaves the folder as it was (a folder it created is removed again).
TEST(BadInputAtomicOutputs, AnUncommittedRunChangesNothing) {
  const std::string parent = temp_dir("atomic_commit");
  {
    OutputFolder folder(parent + "/new/deeper", "--out");
    folder.stage("verify.json", true).write("{}");
    folder.stage("verify.csv").write("t\n");
    EXPECT_TRUE(fs::exists(parent + "/new/deeper/.knotspan.lock"));
    EXPECT_FALSE(fs::exists(parent + "/new/deeper/verify.csv"));
  }
  EXPECT_FALSE(fs::exists(parent + "/new")) << "the folders the run created stay behind";
  {
    OutputFolder folder(parent + "/t", "--out");
    folder.stage("verify.json", true).write("{}");
    folder.stage("verify.csv").write("t\n");
    const std::vector<std::string> order = folder.commit();
    EXPECT_EQ(order, (std::vector<std::string>{parent + "/t/verify.csv", parent + "/t/verify.json"}));
  }
  EXPECT_EQ(folder_contents(parent + "/t").size(), 2u) << "the lock file stays behind";
}

}  // namespace
}  // namespace knotspan::test
