// Class of defect: a size-like input without an upper bound, so that an absurd value runs for minutes, ends
// in bad_alloc or exhausts memory instead of being refused (-K 100000, --samples-per-span 1000000, a
// trajectory of 1e9 s, a scene of a million triangles).
// Rule: every size-like input has a documented upper bound (docs/cli.md, "Bounds"), far above anything the shipped
// tasks and benchmarks use, checked before any work: exit 2, one line naming the field and the bound,
// nothing written. The bounds live beside what they bound (problem_options.hpp, plan_options.hpp,
// dense_work.hpp, spline/trajectory.hpp, sampled_trajectory.hpp, sim/executor.hpp, scene_bounds.hpp,
// apps/bench_config.hpp); each test here is one member of the class.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/cli_support.hpp"
#include "planner/request/plan_options.hpp"
#include "planner/request/problem_options.hpp"
#include "planner/scene/scene_bounds.hpp"
#include "planner/spline/sampled_trajectory.hpp"
#include "planner/spline/trajectory.hpp"
#include "sim/executor.hpp"

namespace {

namespace fs = std::filesystem;
using knotspan::test::model_copies;
using knotspan::test::read_json;
using knotspan::test::run_knotspan;
using knotspan::test::temp_dir;

constexpr int kBadInput = 2;

// Refused before any work: exit 2, the message names `field` and `bound`, quickly (no planning started: a
// refused -K 100000 used to run for minutes), and `out` is never written.
void expect_refused(const std::string& args, const std::string& field, const std::string& bound) {
  const std::string out = temp_dir("size_bounds_out") + "/never";
  const auto t0 = std::chrono::steady_clock::now();
  const knotspan::test::CliResult r = run_knotspan(args + " --out " + out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, kBadInput) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(field), std::string::npos) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(bound), std::string::npos) << args << "\n" << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  EXPECT_LT(wall, 20.0) << args;  // loading and checking only (a sanitizer build is slower)
  EXPECT_FALSE(fs::exists(out)) << args;
}

// A plan of kitchen task 0 to edit: its trajectory.json.
std::string planned_trajectory() {
  static const std::string path = [] {
    const std::string dir = temp_dir("size_bounds_plan");
    const knotspan::test::CliResult r = run_knotspan("plan --task 0 --out " + dir);
    EXPECT_EQ(r.code, 0) << r.out;
    return dir + "/trajectory.json";
  }();
  return path;
}

std::string edited_trajectory(const std::string& key, const nlohmann::json& value) {
  nlohmann::json j = read_json(planned_trajectory());
  j[key] = value;
  const std::string path = temp_dir("size_bounds_traj") + "/trajectory.json";
  std::ofstream(path) << j.dump(2);
  return path;
}

TEST(BadInputSizeBounds, ControlPointsDegreeAndSamplesAboveTheirBoundsAreRefusedBeforePlanning) {
  expect_refused("plan -K 100000 --time-limit 5", "K: 100000", std::to_string(knotspan::kMaxControlPoints));
  expect_refused("plan -K " + std::to_string(knotspan::kMaxControlPoints + 1),
                 "K:", "above the largest supported " + std::to_string(knotspan::kMaxControlPoints));
  expect_refused("plan --degree 10", "degree: 10", "largest supported 9");
  expect_refused("plan --samples-per-span 1000000", "samples per span: 1000000",
                 std::to_string(knotspan::kMaxSamplesPerSpan));
  expect_refused("bench --tasks 0 --runs 1 --methods spdup3 --guess default -K 100000", "K: 100000",
                 std::to_string(knotspan::kMaxControlPoints));
}

TEST(BadInputSizeBounds, DenseWorkBeyondWhatTheTimeLimitCanInterruptIsRefusedForItsSolverAndMethod) {
  // SLSQP's dense QP at K = 128 (2.6e9 operations, ~1 s each, inside NLopt); the sqp takes the same problem.
  expect_refused("plan -K 128 --solver slsqp", "solver: slsqp's QP", "above the largest supported 5e+08");
  expect_refused("plan -K 128 --guess paper", "solver: slsqp's QP", "use the sqp");
  // baseline's dense Jacobian of every sample's rows at K = 128 (3e7 entries).
  expect_refused("plan -K 128 --method baseline", "method: baseline's Jacobian", "1.68e+07");
  expect_refused("bench --tasks 0 --runs 1 --methods spdup3,spdup1 --guess default -K 128",
                 "spdup1's Jacobian", "1.68e+07");
}

TEST(BadInputSizeBounds, PlanBudgetsAndCountsAboveTheirBoundsAreRefused) {
  expect_refused("plan --restarts 100000", "--restarts: 100000", std::to_string(knotspan::kMaxRestarts));
  expect_refused("plan --attempt-threads 1000", "--attempt-threads: 1000",
                 std::to_string(knotspan::kMaxAttemptThreads));
  expect_refused("plan --max-evaluations 100000000", "--max-evaluations: 100000000",
                 std::to_string(knotspan::kMaxEvaluations));
  expect_refused("plan --time-limit 1e9", "--time-limit: 1e+09 s", "86400 s");
  expect_refused("plan --time-limit inf", "--time-limit", "86400 s");
  expect_refused("plan --coarse-control 3", "--coarse-control", "at least 7");
  expect_refused("plan --degree 9 -K 16 --coarse-control 8", "coarse control: 8",
                 "smallest K for degree 9 (10");
  expect_refused("bench --tasks 0 --time-limit 1e9", "--time-limit", "86400 s");
  expect_refused("bench --tasks 0 --runs 100000", "--runs: 100000", "1000");
  expect_refused("bench --tasks 0 --threads 1000", "--threads: 1000", "64");
}

TEST(BadInputSizeBounds, TrajectoryFileDurationAndSizeAboveTheirBoundsAreRefusedBeforeAnyStep) {
  expect_refused("verify " + edited_trajectory("duration_s", 1e9), "duration_s", "300 s");
  expect_refused("verify " + edited_trajectory("duration_s", 300.5), "duration_s", "300 s");
  expect_refused("verify " + edited_trajectory("num_control_points", 100000), "num_control_points",
                 std::to_string(knotspan::kMaxControlPoints));
  expect_refused("render " + edited_trajectory("degree", 12), "degree", "[3, 9]");
}

TEST(BadInputSizeBounds, CsvReplaysAboveTheirSamplesSpanOrPhysicsStepsAreRefused) {
  const std::string dir = temp_dir("size_bounds_csv");
  const std::string q = "1.94822,0.4736,-0.0255,-0.4484,0.3704,-3.1288";
  const std::string header =
      "t,shoulder_pan_joint,shoulder_lift_joint,elbow_joint,wrist_1_joint,wrist_2_joint,wrist_3_joint\n";
  std::ofstream(dir + "/long.csv") << header << "0," << q << "\n400," << q << "\n";
  expect_refused("verify --csv " + dir + "/long.csv", "line 3, column t", "300 s");
  {
    std::ofstream many(dir + "/many.csv");
    many << header;
    for (int i = 0; i <= knotspan::kMaxTrajectorySamples; ++i) many << i * 1e-4 << "," << q << "\n";
  }
  expect_refused("verify --csv " + dir + "/many.csv",
                 "line " + std::to_string(knotspan::kMaxTrajectorySamples + 2),
                 std::to_string(knotspan::kMaxTrajectorySamples));
  // 250 s at a 0.2 ms step: 1.25 million steps.
  std::ofstream(dir + "/slow.csv") << header << "0," << q << "\n250," << q << "\n";
  expect_refused("verify --csv " + dir + "/slow.csv --timestep 0.0002", "physics steps",
                 std::to_string(knotspan::kMaxPhysicsSteps));
}

TEST(BadInputSizeBounds, ScenesAboveTheirObstacleTriangleOrPointBoundsAreRefusedAsTheyAreRead) {
  const std::string dir = model_copies("size_bounds_scene");
  {
    std::ofstream s(dir + "/crowded.yaml");
    s << "name: crowded\nobstacles:\n";
    for (int i = 0; i <= knotspan::kMaxObstacles; ++i)
      s << "  - {name: b" << i << ", type: box, center: [3, " << i
        << ", 0], half_extents: [0.1, 0.1, 0.1]}\n";
  }
  expect_refused("plan --scene " + dir + "/crowded.yaml", "obstacles",
                 std::to_string(knotspan::kMaxObstacles + 1) + " obstacles, above the largest supported " +
                     std::to_string(knotspan::kMaxObstacles));
  // A binary STL with one triangle more than the bound (its header says so; assimp reads it).
  {
    std::ofstream stl(dir + "/big.stl", std::ios::binary);
    const std::string title(80, ' ');
    stl.write(title.data(), 80);
    const std::uint32_t n = static_cast<std::uint32_t>(knotspan::kMaxMeshTriangles) + 1;
    stl.write(reinterpret_cast<const char*>(&n), 4);
    for (std::uint32_t i = 0; i < n; ++i) {
      const float f[12] = {0, 0, 1, float(i), 0, 0, float(i) + 1, 0, 0, float(i), 1, 0};
      stl.write(reinterpret_cast<const char*>(f), sizeof f);
      const std::uint16_t attribute = 0;
      stl.write(reinterpret_cast<const char*>(&attribute), 2);
    }
  }
  std::ofstream(dir + "/meshy.yaml") << "name: meshy\nobstacles:\n  - {name: m, type: mesh, file: big.stl}\n";
  expect_refused("plan --scene " + dir + "/meshy.yaml", "mesh '",
                 "above the largest supported " + std::to_string(knotspan::kMaxMeshTriangles) + " triangles");
  // A mesh file larger than assimp is let read (sparse: no disk written).
  {
    std::ofstream(dir + "/huge.stl");
    fs::resize_file(dir + "/huge.stl", knotspan::kMaxMeshFileBytes + 1);
  }
  std::ofstream(dir + "/huge.yaml") << "name: huge\nobstacles:\n  - {name: m, type: mesh, file: huge.stl}\n";
  expect_refused("plan --scene " + dir + "/huge.yaml", "bytes",
                 "above the largest supported " + std::to_string(knotspan::kMaxMeshFileBytes));
  // A cloud whose header declares more points than the bound: refused before its (absent) data is read.
  std::ofstream(dir + "/cloud.ply") << "ply\nformat ascii 1.0\nelement vertex "
                                    << knotspan::kMaxCloudPoints + 1
                                    << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  std::ofstream(dir + "/cloudy.yaml")
      << "name: cloudy\nobstacles:\n  - {name: c, type: occupancy, file: cloud.ply, voxel_size: 0.01}\n";
  expect_refused("plan --scene " + dir + "/cloudy.yaml",
                 "declares " + std::to_string(knotspan::kMaxCloudPoints + 1),
                 std::to_string(knotspan::kMaxCloudPoints));
}

}  // namespace
