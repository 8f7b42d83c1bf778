// Class of defect: a stage of the planner that does not see the call's time limit, so that --time-limit 5
// runs for 77 s (set-up, a coarse level, a refit, one huge QP, a finite-difference Jacobian, an evaluation
// near a large mesh, a re-solve, the verdict's re-sampling, replan()'s fallback).
// Rule: plan() and replan() set one deadline from the time limit (planner/util/deadline.hpp) and every stage
// stops by it; the verdict on what the work found may run for a grace of max(0.25 s, 5 %) after it. So a call
// returns within 10 % or 0.5 s of its limit, judged (exit 0, notes saying the time ran out) or failed naming
// the time limit (exit 3), and a success is one the verdict passed at every sample. Each test is one member
// of the class, at the size bounds (or where the stage is slowest); the bound is a property, checked with a
// sanitizer allowance (Debug -O1 with ASan is 3-10x slower, and a factorisation is one step).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "cli/cli_support.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/solve/feasibility.hpp"
#include "planner/solve/path_search.hpp"
#include "planner/solve/planner.hpp"
#include "support/kitchen.hpp"

namespace {

using knotspan::Deadline;
using knotspan::test::run_knotspan;
using knotspan::test::temp_dir;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

// The promise, 10 % or 0.5 s over the limit; under the sanitizers the uninterruptible steps (a QP's
// factorisation, one evaluation) are several times longer.
double allowed_s(double limit_s) {
  const double promise = 1.1 * limit_s + 0.5;
  return kSanitized ? 3.0 * promise + 5.0 : promise;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::json summary(const std::string& out) {
  return nlohmann::json::parse(out.substr(out.find('{')));
}

// A CLI plan with a time limit: it returns within it (the plan() call, and the whole process but for
// `loading_s` of reading large scene files), exit 0 or 3, says that the time ran out, and a plan it reports
// is one the verdict passes at every sample.
void expect_plan_within(const std::string& args, double limit_s, double loading_s = 0.0) {
  const std::string out = temp_dir("time_limit") + "/plan";
  const auto t0 = std::chrono::steady_clock::now();
  const knotspan::test::CliResult r =
      run_knotspan("plan " + args + " --time-limit " + std::to_string(limit_s) + " --json --out " + out);
  const double wall = seconds_since(t0);
  EXPECT_LT(wall, allowed_s(limit_s) + loading_s) << args << "\n" << r.out;
  ASSERT_TRUE(r.code == 0 || r.code == 3) << args << "\n" << r.out;
  const nlohmann::json plan = summary(r.out)["plan"];
  EXPECT_LT(plan["compute_s"].get<double>(), allowed_s(limit_s)) << args;
  bool said = plan["failure_reason"].get<std::string>().find("time limit") != std::string::npos;
  for (const auto& n : plan["notes"]) said = said || n.get<std::string>().rfind("time limit:", 0) == 0;
  EXPECT_TRUE(said) << args << "\n" << r.out;
  if (r.code != 0) return;
  // Judged again, without a deadline: what the CLI wrote passes at the samples and between them.
  const knotspan::TrajectoryRecord rec = knotspan::read_trajectory_json(out + "/trajectory.json");
  knotspan::ProblemOptions po;
  po.num_control = rec.trajectory.basis.num_control();
  const std::size_t s = args.find("--samples-per-span ");
  if (s != std::string::npos) po.samples_per_span = std::stoi(args.substr(s + 19));
  const auto& k = knotspan::test::kitchen();
  if (args.find("--scene") != std::string::npos) return;  // only kitchen plans are judged again here
  const knotspan::TrajectoryProblem problem(k.world, rec.start, rec.goal, po);
  EXPECT_TRUE(knotspan::check_feasibility(problem, rec.trajectory).success) << args;
}

TEST(BadInputTimeLimit, TheLargestProblemOfTheSqpWithItsCoarseLevelsEndsWithinTheLimit) {
  // K and samples at their bounds: 25,100 samples, 1501 variables, four coarse levels, refits, QPs of
  // seconds; it ran past its limit by 2 s before every stage saw the deadline (and K = 2000 for 77 s).
  expect_plan_within("--task 0 -K 256 --samples-per-span 100", 2.0);
}

TEST(BadInputTimeLimit, ParallelAttemptsEndWithinTheLimit) {
  expect_plan_within("--task 8 -K 256 --attempt-threads 2", 1.0);
}

TEST(BadInputTimeLimit, SlsqpAtItsQpBoundEndsWithinTheLimit) {
  // The paper's protocol (SLSQP from a random guess) at K = 64: 2.9e8 operations a QP, below kMaxSlsqpQpWork.
  expect_plan_within("--task 8 -K 64 --guess paper", 1.0);
}

TEST(BadInputTimeLimit, FiniteDifferenceJacobiansStopPartWayAtTheLimit) {
  // baseline at 20 samples per span and K = 64: 1.4e7 entries a Jacobian (below its bound), 700 full
  // evaluations each, ~3 s.
  expect_plan_within("--task 8 -K 64 --samples-per-span 20 --method baseline", 1.0);
}

TEST(BadInputTimeLimit, AnEvaluationNearALargeMeshStopsPartWayAtTheLimit) {
  // A closed sphere of 20,224 triangles just above the table, where the arm passes: every sample near it
  // scans them all (~0.45 ms a sample), and one evaluation of 2950 samples took 1.3 s.
  const std::string dir = temp_dir("time_limit_mesh");
  {
    std::ofstream stl(dir + "/ball.stl", std::ios::binary);
    const std::string title(80, ' ');
    stl.write(title.data(), 80);
    constexpr int kSegments = 128, kRings = 80;
    const std::uint32_t n = 2 * kSegments * (kRings - 1);  // one triangle a segment at each pole
    stl.write(reinterpret_cast<const char*>(&n), 4);
    auto point = [&](int ring, int segment) {  // ring 0 and kRings are the poles, one vertex each
      if (ring == 0 || ring == kRings) return std::array<float, 3>{0, 0, ring == 0 ? 1.0f : -1.0f};
      const double theta = M_PI * ring / kRings, phi = 2.0 * M_PI * (segment % kSegments) / kSegments;
      return std::array<float, 3>{float(std::sin(theta) * std::cos(phi)),
                                  float(std::sin(theta) * std::sin(phi)), float(std::cos(theta))};
    };
    auto triangle = [&](std::array<float, 3> a, std::array<float, 3> b, std::array<float, 3> c) {
      const float normal[3] = {0, 0, 0};
      stl.write(reinterpret_cast<const char*>(normal), 12);
      for (const auto* p : {&a, &b, &c}) stl.write(reinterpret_cast<const char*>(p->data()), 12);
      const std::uint16_t attribute = 0;
      stl.write(reinterpret_cast<const char*>(&attribute), 2);
    };
    for (int r = 0; r < kRings; ++r)
      for (int s = 0; s < kSegments; ++s) {  // outward: counter-clockwise seen from outside
        if (r > 0) triangle(point(r, s), point(r + 1, s + 1), point(r, s + 1));
        if (r < kRings - 1) triangle(point(r, s), point(r + 1, s), point(r + 1, s + 1));
      }
  }
  const std::string table = knotspan::test::read_text(knotspan::test::source_path("scenes/tabletop.yaml"));
  std::ofstream(dir + "/scene.yaml")
      << table.substr(0, table.find("obstacles:"))
      << "obstacles:\n  - {name: table, type: box, center: [0.35, 0, -0.025], half_extents: [0.65, 0.7, "
         "0.025]}\n"
      << "  - {name: ball, type: mesh, file: ball.stl, scale: 0.3, center: [0.5, 0.0, 0.9]}\n";
  expect_plan_within("--scene " + dir + "/scene.yaml --robot " +
                         knotspan::test::source_path("models/ur5e.urdf") + " --tasks " +
                         knotspan::test::source_path("scenes/tabletop_tasks_ur5e.yaml") +
                         " --task 0 -K 64 --samples-per-span 50",
                     1.0, 1.0);  // assimp and the pseudo-normals take ~0.4 s for the sphere
}

TEST(BadInputTimeLimit, TheRestorationEndsWithinTheLimit) {
  // Kitchen task 2 from a guess the sqp cannot solve, where IPOPT's restoration runs 1000 iterations (~9 s).
  expect_plan_within("--task 2 --guess paper --solver sqp --seed 9779311590306539827 --restoration ipopt",
                     1.0);
}

TEST(BadInputTimeLimit, ReplanWithItsFallbackToPlanEndsWithinTheLimit) {
  // A warm start from a plan of another task (far from this one's ends), then plan() when it fails: one
  // deadline for both.
  using namespace knotspan;
  ProblemOptions big;
  big.num_control = kMaxControlPoints;
  const TrajectoryProblem problem = test::kitchen_problem(8, big);
  PlanOptions o;
  o.time_limit_s = 1.0;
  const Plan previous = plan(test::kitchen_problem(0), PlanOptions{});
  const auto t0 = std::chrono::steady_clock::now();
  const Plan p = replan(problem, o, previous);
  EXPECT_LT(seconds_since(t0), allowed_s(o.time_limit_s));
  EXPECT_EQ(p.trajectory.basis.num_control(), kMaxControlPoints);  // this problem's plan, however it ended
  if (p.success) {
    EXPECT_TRUE(check_feasibility(problem, p.trajectory).success);
  }
}

TEST(BadInputTimeLimit, APassedDeadlineEndsThePathSearchAndCutsTheVerdictWithoutASuccess) {
  using namespace knotspan;
  // Kitchen task 1's straight line (start0 -> goal1) is 7 cm inside the counter: the search grows trees.
  const TrajectoryProblem problem = test::kitchen_problem(1);
  std::mt19937_64 rng(1);
  PathSearchOptions search;
  search.deadline = Deadline::after(0.0);
  EXPECT_TRUE(find_path(problem, rng, search).empty());
  // A verdict whose grace has passed is no verdict: not a success, and it says why.
  const Plan p = plan(problem, PlanOptions{});
  ASSERT_TRUE(p.success) << p.failure_reason;
  Deadline over = Deadline::after(-0.1);  // passed 0.1 s ago: its grace (0.25 s) is still running
  EXPECT_TRUE(check_feasibility(problem, p.trajectory, over).success);
  over = Deadline::after(-Deadline::kMinGrace_s - 0.1);
  const FeasibilityReport cut = check_feasibility(problem, p.trajectory, over);
  EXPECT_TRUE(cut.timed_out);
  EXPECT_FALSE(cut.success);
  EXPECT_FALSE(cut.success_loose);
  EXPECT_NE(cut.worst.name.find("time limit"), std::string::npos);
}

}  // namespace
