// Class of defect: memory that grows without a stated bound with the size of a request (-K 100000 reached
// 4.5 GB before anything failed; --samples-per-span 1000000 ended in bad_alloc).
// Rule: the size bounds (test_size_bounds.cpp) bound the memory of a call by a documented function of its
// samples and variables (plan_memory_bytes, problem_options.hpp) plus the dense Jacobians of SLSQP and the
// finite-difference strategies (dense_jacobian_bytes, dense_work.hpp). Each test runs the real CLI at a
// corner of the bounds (most samples; most variables; the largest dense Jacobian) and holds the peak resident
// memory of that process to the function, over what the same CLI takes for the smallest problem (the
// program, MuJoCo's libraries, the robot and scene). RSS under AddressSanitizer is its shadow memory and
// quarantine more than the program's: there the property is not measured.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <string>
#include <vector>

#include "planner/request/problem_options.hpp"
#include "planner/solve/dense_work.hpp"
#include "support/kitchen.hpp"
#include "support/test_paths.hpp"

extern char** environ;

namespace {

using knotspan::test::binary_path;
using knotspan::test::temp_dir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// Peak resident bytes of `knotspan plan <args>` (its output discarded), from the kernel's account of it.
double peak_rss_bytes(const std::vector<std::string>& args) {
  std::vector<std::string> all{binary_path("apps/knotspan"), "plan", "--out",
                               temp_dir("memory_bound") + "/plan"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  rusage usage{};
  EXPECT_EQ(wait4(pid, &status, 0, &usage), pid);
  EXPECT_TRUE(WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3)) << status;
  return usage.ru_maxrss * 1024.0;  // kB on Linux
}

// The CLI with the kitchen's robot and scene and the smallest problem: what the function does not count.
double program_bytes() {
  static const double bytes = peak_rss_bytes({"--task", "0", "-K", "7", "--samples-per-span", "1"});
  return bytes;
}

// Kitchen task 0 with these options, run by the CLI with a time limit that lets the largest structures be
// built (no coarse levels: the fine level's buffers, dense model and QP factors at once), against the
// function.
void expect_within_bound(const knotspan::ProblemOptions& po, const knotspan::SolverOptions& so,
                         const std::vector<std::string>& args) {
  if (kSanitized) GTEST_SKIP() << "RSS under AddressSanitizer is not the program's";
  const knotspan::TrajectoryProblem problem = knotspan::test::kitchen_problem(0, po);
  const double bound = program_bytes() + knotspan::plan_memory_bytes(problem.num_samples(), problem.num_z()) +
                       knotspan::dense_jacobian_bytes(problem, so);
  const double peak = peak_rss_bytes(args);
  EXPECT_LT(peak, bound) << "peak " << peak / 1e6 << " MB, bound " << bound / 1e6 << " MB (program "
                         << program_bytes() / 1e6 << " MB)";
  // Not a bound that holds by being far off: the call uses a good part of it.
  EXPECT_GT(peak - program_bytes(), 0.2 * (bound - program_bytes()))
      << "peak " << peak / 1e6 << " MB, bound " << bound / 1e6 << " MB";
}

TEST(BadInputMemoryBound, TheMostSamplesStayWithinTheDocumentedFunction) {
  knotspan::ProblemOptions po;
  po.num_control = knotspan::kMaxControlPoints;
  po.samples_per_span = knotspan::kMaxSamplesPerSpan;
  expect_within_bound(po, knotspan::SolverOptions{},
                      {"--task", "0", "-K", "256", "--samples-per-span", "100", "--coarse-control", "0",
                       "--time-limit", "3"});
}

TEST(BadInputMemoryBound, TheMostVariablesStayWithinTheDocumentedFunction) {
  knotspan::ProblemOptions po;
  po.num_control = knotspan::kMaxControlPoints;
  expect_within_bound(po, knotspan::SolverOptions{},
                      {"--task", "0", "-K", "256", "--coarse-control", "0", "--time-limit", "3"});
}

TEST(BadInputMemoryBound, TheLargestFiniteDifferenceJacobianStaysWithinTheDocumentedFunction) {
  // baseline at K = 64 and 20 samples per span: 1.4e7 entries, near kMaxDenseJacobianEntries.
  knotspan::ProblemOptions po;
  po.num_control = 64;
  po.samples_per_span = 20;
  knotspan::SolverOptions so;
  so.method = knotspan::Method::kBaseline;
  expect_within_bound(
      po, so,
      {"--task", "0", "-K", "64", "--samples-per-span", "20", "--method", "baseline", "--time-limit", "2"});
}

}  // namespace
