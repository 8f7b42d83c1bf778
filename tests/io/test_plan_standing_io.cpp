// trajectory.json carries a plan's status, KKT certificate, duration bound and restoration use; they read
// back exactly (shortest round-trip numbers, non-finite as null -> NaN), and files without them still read.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "planner/io/trajectory_io.hpp"
#include "planner/util/errors.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

TrajectoryRecord minimal_record() {
  TrajectoryRecord r;
  r.trajectory.basis = BSplineBasis(5, 8);
  r.trajectory.duration = 1.5;
  r.trajectory.control = Eigen::MatrixXd::Zero(8, 1);
  r.joint_names = {"j"};
  r.start = r.goal = BoundaryState::at_rest(JointVector::Zero(1));
  r.models = provenance_of(
      RobotFiles{test::source_path("models/ur5e.urdf"), test::source_path("models/ur5e.collision.yaml"), "", ""},
      test::source_path("scenes/kitchen.yaml"));
  return r;
}

Plan standing_plan() {
  Plan p;
  p.success = true;
  p.status = PlanStatus::kOptimal;
  p.kkt.evaluated = true;
  p.kkt.holds = true;
  p.kkt.stationarity = 1.0 / 3.0 * 1e-5;
  p.kkt.complementarity = 0.1 + 0.2;  // not a short decimal
  p.kkt.primal = -0.7123456789012345;
  p.kkt.active_rows = 17;
  p.kkt.bound_active = {"T lower", "q[j] c4 upper"};
  p.duration_bound.lower_s = 0.123456789012345678;
  p.duration_bound.binding = "joint[j]";
  p.duration_bound.joint_s = {0.123456789012345678};
  p.duration_bound.tcp_s = 0.05;
  p.duration_ratio = 1.5 / 0.123456789012345678;
  p.restoration_used = true;
  return p;
}

TEST(PlanStandingIo, RoundTripsExactly) {
  const std::string path = test::temp_dir("standing") + "/trajectory.json";
  const Plan p = standing_plan();
  write_trajectory_json(path, minimal_record(), &p);
  const PlanStanding s = read_trajectory_json(path).standing;
  ASSERT_TRUE(s.present);
  EXPECT_EQ(s.status, p.status);
  EXPECT_TRUE(s.kkt.evaluated);
  EXPECT_EQ(s.kkt.holds, p.kkt.holds);
  EXPECT_EQ(s.kkt.stationarity, p.kkt.stationarity);
  EXPECT_EQ(s.kkt.stationarity_tol, p.kkt.stationarity_tol);
  EXPECT_EQ(s.kkt.complementarity, p.kkt.complementarity);
  EXPECT_EQ(s.kkt.complementarity_tol, p.kkt.complementarity_tol);
  EXPECT_EQ(s.kkt.primal, p.kkt.primal);
  EXPECT_EQ(s.kkt.primal_tol, p.kkt.primal_tol);
  EXPECT_EQ(s.kkt.active_rows, p.kkt.active_rows);
  EXPECT_EQ(s.kkt.bound_active, p.kkt.bound_active);
  EXPECT_EQ(s.duration_bound.lower_s, p.duration_bound.lower_s);
  EXPECT_EQ(s.duration_bound.binding, p.duration_bound.binding);
  EXPECT_EQ(s.duration_bound.joint_s, p.duration_bound.joint_s);
  EXPECT_EQ(s.duration_bound.tcp_s, p.duration_bound.tcp_s);
  EXPECT_EQ(s.duration_ratio, p.duration_ratio);
  EXPECT_EQ(s.restoration_used, p.restoration_used);
}

TEST(PlanStandingIo, UncheckedCertificateAndMissingRatioReadAsNullAndNaN) {
  const std::string path = test::temp_dir("standing") + "/trajectory.json";
  Plan p;
  p.status = PlanStatus::kTimeLimit;
  write_trajectory_json(path, minimal_record(), &p);
  nlohmann::json j;
  std::ifstream(path) >> j;
  EXPECT_TRUE(j["kkt"].is_null());
  EXPECT_TRUE(j["duration_ratio"].is_null());
  const PlanStanding s = read_trajectory_json(path).standing;
  EXPECT_EQ(s.status, PlanStatus::kTimeLimit);
  EXPECT_FALSE(s.kkt.evaluated);
  EXPECT_TRUE(std::isnan(s.duration_ratio));
}

TEST(PlanStandingIo, OlderFilesWithoutThemStillRead) {
  const std::string path = test::temp_dir("standing") + "/trajectory.json";
  const Plan p = standing_plan();
  write_trajectory_json(path, minimal_record(), &p);
  nlohmann::json j;
  std::ifstream(path) >> j;
  for (const char* k : {"status", "kkt", "duration_lower_bound", "duration_ratio", "restoration_used"}) j.erase(k);
  std::ofstream(path) << j.dump();
  const TrajectoryRecord old = read_trajectory_json(path);
  EXPECT_FALSE(old.standing.present);
  EXPECT_EQ(old.solver, "");
}

TEST(PlanStandingIo, AnUnknownStatusIsNamed) {
  const std::string path = test::temp_dir("standing") + "/trajectory.json";
  const Plan p = standing_plan();
  write_trajectory_json(path, minimal_record(), &p);
  nlohmann::json j;
  std::ifstream(path) >> j;
  j["status"] = "CONVERGED";
  std::ofstream(path) << j.dump();
  try {
    read_trajectory_json(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("status"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CONVERGED"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace knotspan
