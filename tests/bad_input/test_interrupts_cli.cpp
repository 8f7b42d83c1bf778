// Class of defect: an interrupted command damaging the previous outputs: ffmpeg wrote straight to video.mp4,
// so SIGINT or SIGTERM during rendering replaced a good video with a fragment; an interrupt could leave
// temporaries, a half-made folder or a running ffmpeg behind.
// Rule: nothing of a run appears before its commit (OutputFolder), and while it runs SIGINT and SIGTERM go
// through interrupt_cleanup: the programs writing for it are killed and reaped, its temporaries, its lock file
// and the folders it created are removed, and the command dies of the signal. In every phase (planning,
// verifying, rendering) the previous outputs stay byte for byte.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <string>

#include "bad_input/output_support.hpp"

namespace knotspan::test {
namespace {

// A folder holding a previous run's set: trajectory, verification and video (no plot: gnuplot would be most
// of the test's time).
std::string previous_outputs(const std::string& tag) {
  const std::string out = temp_dir(tag) + "/t";
  EXPECT_EQ(run_knotspan("plan-and-verify --task 0 --width 32 --height 18 --fps 1 --no-plot --out " + out).code, 0);
  return out;
}

bool has_temporary(const std::string& dir, const std::string& extension) {
  for (const std::string& name : temporaries_in(dir))
    if (name.size() > extension.size() && name.compare(name.size() - extension.size(), extension.size(), extension) == 0)
      return true;
  return false;
}

// Starts `args` into `out`, sends `signal_number` once `ready` holds, and checks that nothing changed.
template <typename Ready>
void expect_interrupt_changes_nothing(const std::string& args, const std::string& out, int signal_number,
                                      Ready ready) {
  const auto before = folder_contents(out);
  ASSERT_GE(before.size(), 6u);
  KnotspanProcess run(args + " --out " + out);
  ASSERT_TRUE(run.wait_until([&] { return ready(run); })) << args << "\n" << run.output();
  ASSERT_EQ(::kill(run.pid(), signal_number), 0);
  const int status = run.wait();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number)
      << args << ": status " << status << "\n" << run.output();
  EXPECT_TRUE(folder_contents(out) == before) << "the previous outputs changed: " << args;
  EXPECT_TRUE(temporaries_in(out).empty()) << args;
  EXPECT_TRUE(processes_mentioning(out).empty()) << "a writer outlived the run: " << args;
}

TEST(BadInputInterruptsCli, SigintWhilePlanningLeavesThePreviousOutputs) {
  const std::string out = previous_outputs("interrupt_plan");
  expect_interrupt_changes_nothing("plan --task 5 --method baseline -K 40 --samples-per-span 40", out, SIGINT,
                                   [](const KnotspanProcess& p) { return p.said("knotspan: planning"); });
}

TEST(BadInputInterruptsCli, SigtermWhileVerifyingLeavesThePreviousOutputs) {
  const std::string out = previous_outputs("interrupt_verify");
  // A 10 us physics step: a hundred times the steps, so the signal finds the trajectory files staged.
  expect_interrupt_changes_nothing("plan-and-verify --task 1 --no-video --timestep 1e-5", out, SIGTERM,
                                   [&](const KnotspanProcess& p) {
                                     return p.said("executing in MuJoCo") && has_temporary(out, ".json");
                                   });
}

TEST(BadInputInterruptsCli, SigintWhileRenderingLeavesThePreviousVideo) {
  const std::string out = previous_outputs("interrupt_render");
  // Every other file of the run is staged by then; ffmpeg is writing the video's temporary.
  expect_interrupt_changes_nothing("plan-and-verify --task 1 --width 1280 --height 720 --fps 240", out, SIGINT,
                                   [&](const KnotspanProcess& p) {
                                     return p.said("rendering") && has_temporary(out, ".mp4");
                                   });
}

TEST(BadInputInterruptsCli, SigtermWhileRenderingASavedTrajectoryLeavesThePreviousVideo) {
  const std::string out = previous_outputs("interrupt_render_only");
  expect_interrupt_changes_nothing("render " + out + "/trajectory.json --width 1280 --height 720 --fps 240 --pngs",
                                   out, SIGTERM,
                                   [&](const KnotspanProcess&) { return has_temporary(out, ".png"); });
}

}  // namespace
}  // namespace knotspan::test
