// Another planner's samples: the quintic Hermite interpolation, the finite differences on non-uniform times,
// and the CSV reader's named errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "planner/io/trajectory_csv.hpp"
#include "planner/spline/sampled_trajectory.hpp"
#include "planner/util/errors.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

// q(t) = 0.3 + 0.5 t - 0.2 t^2 + 0.7 t^3 - 0.4 t^4 + 0.1 t^5 and its derivatives.
double poly(double t, int d) {
  const double c[6] = {0.3, 0.5, -0.2, 0.7, -0.4, 0.1};
  double v = 0.0;
  for (int k = d; k < 6; ++k) {
    double f = 1.0;
    for (int i = 0; i < d; ++i) f *= k - i;
    v += c[k] * f * std::pow(t, k - d);
  }
  return v;
}

const std::vector<double> kTimes = {0.0, 0.07, 0.1, 0.31, 0.42, 0.9, 1.0};  // non-uniform

TEST(SampledTrajectory, GivenDerivativesReproduceAQuinticExactlyBetweenSamples) {
  const int m = static_cast<int>(kTimes.size());
  Eigen::MatrixXd q(m, 1), qd(m, 1), qdd(m, 1);
  for (int i = 0; i < m; ++i) {
    q(i, 0) = poly(kTimes[i], 0);
    qd(i, 0) = poly(kTimes[i], 1);
    qdd(i, 0) = poly(kTimes[i], 2);
  }
  SampledTrajectory s(kTimes, q, qd, qdd);
  EXPECT_DOUBLE_EQ(s.duration_s(), 1.0);
  for (double t = 0.0; t <= 1.0; t += 0.0137) {
    double v[3];
    s.evaluate(t, &v[0], &v[1], &v[2]);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(v[d], poly(t, d), 1e-11) << "t " << t << " derivative " << d;
  }
}

TEST(SampledTrajectory, FiniteDifferencesOnNonUniformTimesAreExactForQuadratics) {
  const int m = static_cast<int>(kTimes.size());
  Eigen::MatrixXd q(m, 2);
  for (int i = 0; i < m; ++i) {
    const double t = kTimes[i];
    q(i, 0) = 1.0 - 2.0 * t + 3.0 * t * t;
    q(i, 1) = -t;
  }
  const Eigen::MatrixXd d = finite_difference(kTimes, q);
  for (int i = 0; i < m; ++i) {
    EXPECT_NEAR(d(i, 0), -2.0 + 6.0 * kTimes[i], 1e-12) << i;
    EXPECT_NEAR(d(i, 1), -1.0, 1e-12) << i;
  }
  // Positions only: velocities and accelerations estimated, so the quadratic is still exact.
  SampledTrajectory s(kTimes, q);
  EXPECT_FALSE(s.velocities_given());
  double v[2], a[2];
  s.evaluate(0.5, nullptr, v, a);
  EXPECT_NEAR(v[0], 1.0, 1e-10);
  EXPECT_NEAR(a[0], 6.0, 1e-9);
}

TEST(SampledTrajectory, TimesAreShiftedToStartAtZeroAndMustIncrease) {
  Eigen::MatrixXd q(3, 1);
  q << 0.0, 1.0, 2.0;
  SampledTrajectory s({2.0, 2.5, 3.0}, q);
  EXPECT_DOUBLE_EQ(s.time_offset(), 2.0);
  EXPECT_DOUBLE_EQ(s.duration_s(), 1.0);
  EXPECT_THROW(SampledTrajectory({0.0, 0.5, 0.5}, q), std::invalid_argument);
}

std::string write_csv(const std::string& text) {
  const std::string path = test::temp_dir("csv") + "/t.csv";
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    read_trajectory_csv(write_csv(text), {"a", "b"});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryCsv, ColumnsAreMatchedByNameInAnyOrderAndBareNamesArePositions) {
  const std::string path =
      write_csv("# exported\nt,b_q,a_q,b_qd,a_qd\n0,1,2,0,0\n\n0.5,1.5,2.5,1,1\n1.5,2,3,0,0\n");
  SampledTrajectory s = read_trajectory_csv(path, {"a", "b"});
  EXPECT_EQ(s.samples(), 3);
  EXPECT_TRUE(s.velocities_given());
  EXPECT_FALSE(s.accelerations_given());
  double q[2], qd[2];
  s.evaluate(0.5, q, qd, nullptr);
  EXPECT_DOUBLE_EQ(q[0], 2.5);
  EXPECT_DOUBLE_EQ(q[1], 1.5);
  EXPECT_DOUBLE_EQ(qd[0], 1.0);
  SampledTrajectory bare = read_trajectory_csv(write_csv("t,a,b\n0,1,2\n1,2,3\n"), {"a", "b"});
  bare.evaluate(1.0, q, nullptr, nullptr);
  EXPECT_DOUBLE_EQ(q[1], 3.0);
}

// One naming, <joint>_<quantity>, in trajectory.csv, verify.csv and verify --csv's input; verify.csv's former
// <quantity>_<joint> columns read the same, and joints whose names look like either form stay joints.
TEST(TrajectoryCsv, TheFormerQuantityFirstNamesReadAsTheJointFirstOnes) {
  const std::string rows = "0,1,2,0,0,0,0\n0.5,1.5,2.5,1,1,0.1,0.2\n1.5,2,3,0,0,0,0\n";
  const SampledTrajectory now = read_trajectory_csv(write_csv("t,b_q,a_q,b_qd,a_qd,b_qdd,a_qdd\n" + rows), {"a", "b"});
  const SampledTrajectory former = read_trajectory_csv(write_csv("t,q_b,q_a,qd_b,qd_a,qdd_b,qdd_a\n" + rows), {"a", "b"});
  EXPECT_TRUE(former.velocities_given() && former.accelerations_given());
  for (double t : {0.0, 0.3, 0.5, 1.1, 1.5}) {
    double q[2], qd[2], qdd[2], p[2], pd[2], pdd[2];
    now.evaluate(t, q, qd, qdd);
    former.evaluate(t, p, pd, pdd);
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(q[j], p[j]) << t;
      EXPECT_EQ(qd[j], pd[j]) << t;
      EXPECT_EQ(qdd[j], pdd[j]) << t;
    }
  }
  // A joint named q_a or a_q is that joint's position column, not a quantity of a.
  const SampledTrajectory named = read_trajectory_csv(write_csv("t,q_a,a_q\n0,1,2\n1,3,4\n"), {"q_a", "a_q"});
  double q[2];
  named.evaluate(1.0, q, nullptr, nullptr);
  EXPECT_DOUBLE_EQ(q[0], 3.0);
  EXPECT_DOUBLE_EQ(q[1], 4.0);
  // Both namings of one column are one column given twice.
  EXPECT_NE(error_of("t,a_q,q_a,b_q\n0,1,1,2\n").find("column 'q_a' repeats a_q"), std::string::npos)
      << error_of("t,a_q,q_a,b_q\n0,1,1,2\n");
  EXPECT_NE(error_of("t,a_q,q_c,b_q\n0,1,1,2\n").find("column 'q_c' names no joint"), std::string::npos);
}

TEST(TrajectoryCsv, BadInputNamesTheLineColumnAndValue) {
  EXPECT_NE(error_of("time,a,b\n").find("header: first column must be 't', got 'time'"), std::string::npos);
  EXPECT_NE(error_of("t,a,c\n0,1,2\n").find("column 'c' names no joint of the robot (a, b)"),
            std::string::npos);
  EXPECT_NE(error_of("t,a\n0,1\n").find("no position column for joint 'b'"), std::string::npos);
  EXPECT_NE(
      error_of("t,a,b,a_qd\n0,1,2,0\n").find("velocity columns are given for some joints but not for 'b'"),
      std::string::npos);
  EXPECT_NE(error_of("t,a,b,a_q\n").find("column 'a_q' repeats a"), std::string::npos);
  EXPECT_NE(error_of("t,a,b\n0,1,2\n0.1,x,2\n").find("line 3, column a: 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of("t,a,b\n0,1,2\n0.1,nan,2\n").find("'nan' is not finite"), std::string::npos);
  EXPECT_NE(error_of("t,a,b\n0,1,2\n0,1,2\n").find("line 3, column t: time 0 s does not increase"),
            std::string::npos);
  EXPECT_NE(error_of("t,a,b\n0,1\n").find("line 2: expected 3 values, got 2"), std::string::npos);
  EXPECT_NE(error_of("t,a,b\n0,1,2\n").find("needs at least 2 samples, got 1"), std::string::npos);
}

}  // namespace
}  // namespace knotspan
