// The closed-form worst torque over a RobustSet (robust_torque.hpp) against plain RNEA on explicit plants:
// the regressor reproduces RNEA, the bound equals the largest |tau| over every vertex of a box enumerated by
// brute force, no plant of the spec (random payloads and link scalings, attached as the planner attaches
// them) exceeds it, and its derivatives match central differences.
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/dynamics.hpp"
#include "planner/robot/robust_torque.hpp"
#include "planner/util/errors.hpp"
#include "support/random_configuration.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

const RobotModel& ur5e() {
  static const RobotModel r = RobotModel::load(test::source_path("models/ur5e.urdf"));
  return r;
}

// The UR5e with drives on every joint (rotor inertia and viscous friction, as a side file's joint_dynamics
// gives them): the same torque on every plant of a box, which the bound must still carry.
const RobotModel& ur5e_with_drives() {
  static const RobotModel r = [] {
    RobotModel m = ur5e();
    for (int j = 0; j < m.dof(); ++j) {
      m.bodies[j].drive.armature_kgm2 = 0.1 + 0.05 * j;
      m.bodies[j].drive.viscous_nms = 2.0 + j;
    }
    return m;
  }();
  return r;
}

struct State {
  JointVector q, qd, qdd;
};

State random_state(const RobotModel& r, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{test::random_q(r, rng), JointVector(r.dof()), JointVector(r.dof())};
  for (int j = 0; j < r.dof(); ++j) {
    s.qd[j] = 2.0 * u(rng);
    s.qdd[j] = 8.0 * u(rng);
  }
  return s;
}

// A copy of `r` whose body b has the ten parameters p[b].
RobotModel with_parameters(const RobotModel& r, const std::vector<InertialParameters>& p) {
  RobotModel out = r;
  for (int b = 0; b < r.dof(); ++b) {
    Body& body = out.bodies[b];
    body.mass = p[b][0];
    body.com = p[b].segment<3>(1) / p[b][0];
    Eigen::Matrix3d I;
    I << p[b][4], p[b][7], p[b][8], p[b][7], p[b][5], p[b][9], p[b][8], p[b][9], p[b][6];
    const Eigen::Vector3d& c = body.com;
    body.inertia_com = I - body.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  return out;
}

JointVector torques(const RobotModel& r, const State& s) {
  JointVector tau(r.dof());
  rnea(r, s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
  return tau;
}

JointVector bound(const RobotModel& r, const RobustSet& set, const State& s) {
  JointVector tau(r.dof());
  robust_torques(r, set, s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
  return tau;
}

RobustSpec spec(double payload_max_kg, double inertia) {
  RobustSpec s;
  s.has_payload = payload_max_kg > 0.0;
  s.payload_max_kg = payload_max_kg;
  s.inertia_fraction = inertia;
  return s;
}

TEST(RobustTorque, TheRegressorTimesTheParametersIsRnea) {
  const RobotModel& r = ur5e();
  std::mt19937 rng(1);
  const RobustSet nominal = robust_set(r, RobustSpec{}, "test");
  Eigen::VectorXd pi(10 * r.dof());
  for (int b = 0; b < r.dof(); ++b) pi.segment<10>(10 * b) = nominal.centre[b];
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(r, rng);
    Eigen::MatrixXd Y;
    torque_regressor(r, s.q.data(), s.qd.data(), s.qdd.data(), Y);
    const JointVector tau = torques(r, s);
    EXPECT_LT((Y * pi - tau).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, tau.cwiseAbs().maxCoeff()));
    // Without uncertainty the bound is the torque itself.
    EXPECT_LT((bound(r, nominal, s) - tau).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, tau.cwiseAbs().maxCoeff()));
  }
}

// Each column of the regressor on its own, against RNEA: tau is affine in the parameters, so a step h along
// parameter k of body b changes tau by exactly h Y_.,(10 b + k), whatever the others are.
TEST(RobustTorque, EveryRegressorColumnIsRneasResponseToItsParameter) {
  const RobotModel& r = ur5e();
  const RobustSet nominal = robust_set(r, RobustSpec{}, "test");
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = random_state(r, rng);
    Eigen::MatrixXd Y;
    torque_regressor(r, s.q.data(), s.qd.data(), s.qdd.data(), Y);
    const JointVector base = torques(with_parameters(r, nominal.centre), s);
    const double scale = std::max(1.0, base.cwiseAbs().maxCoeff());
    for (int b = 0; b < r.dof(); ++b)
      for (int k = 0; k < kInertialParameters; ++k) {
        // Steps of the parameters' own sizes (kg, kg m, kg m^2), small enough to keep every mass positive.
        const double h = k == 0 ? 0.5 * nominal.centre[b][0] : k < 4 ? 0.05 : 0.01;
        std::vector<InertialParameters> p = nominal.centre;
        p[b][k] += h;
        const JointVector column = (torques(with_parameters(r, p), s) - base) / h;
        for (int i = 0; i < r.dof(); ++i)
          EXPECT_NEAR(Y(i, 10 * b + k), column[i], 1e-9 * scale / h) << "joint " << i << " body " << b << " k " << k;
      }
  }
}

// The values the torque rows take (summed as the entries come, nothing stored) against the same rule applied
// to the whole regressor matrix, on the reality bench's box (payload, CoM, every link's inertia).
TEST(RobustTorque, TheBoundIsTheCentreTorquePlusTheAbsoluteRegressorTimesTheHalfWidths) {
  const RobotModel& r = ur5e();
  RobustSpec recipe = spec(5.0, 0.1);
  recipe.com_radius_m = 0.1;
  const RobustSet set = robust_set(r, recipe, "test");
  const int n = r.dof();
  Eigen::VectorXd centre(10 * n), half_width(10 * n);
  for (int b = 0; b < n; ++b) {
    centre.segment<10>(10 * b) = set.centre[b];
    half_width.segment<10>(10 * b) = set.half_width[b];
  }
  std::mt19937 rng(8);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(r, rng);
    Eigen::MatrixXd Y;
    torque_regressor(r, s.q.data(), s.qd.data(), s.qdd.data(), Y);
    const Eigen::VectorXd c = Y * centre, radius = Y.cwiseAbs() * half_width;
    const JointVector b = bound(r, set, s);
    for (int i = 0; i < n; ++i) {
      EXPECT_GT(radius[i], 0.0) << i;  // every joint feels the box
      EXPECT_NEAR(b[i], c[i] + (c[i] < 0 ? -1.0 : 1.0) * radius[i], 1e-10 * std::max(1.0, std::abs(b[i]))) << i;
    }
  }
}

// A box over 12 parameters (the masses and first moments of the last three bodies), so that all 4096
// vertices can be enumerated: the largest |tau_i| over them is the bound, and interior points stay below it.
void expect_the_maximum_over_every_vertex(const RobotModel& r) {
  RobustSet set = robust_set(r, RobustSpec{}, "test");
  std::vector<std::pair<int, int>> free;  // (body, parameter)
  for (int b = r.dof() - 3; b < r.dof(); ++b)
    for (int k = 0; k < 4; ++k) {
      free.emplace_back(b, k);
      // Half-widths that keep every mass positive; first moments of at least 1 cm kg.
      set.half_width[b][k] = k == 0 ? 0.3 * set.centre[b][0] : std::max(0.2 * std::abs(set.centre[b][k]), 0.01);
    }
  ASSERT_EQ(free.size(), 12u);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    const State s = random_state(r, rng);
    const JointVector b = bound(r, set, s);
    JointVector worst = JointVector::Zero(r.dof());
    for (int v = 0; v < (1 << 12); ++v) {
      std::vector<InertialParameters> p = set.centre;
      for (int f = 0; f < 12; ++f) {
        const auto [body, k] = free[f];
        p[body][k] += (v >> f & 1 ? 1.0 : -1.0) * set.half_width[body][k];
      }
      worst = worst.cwiseMax(torques(with_parameters(r, p), s).cwiseAbs());
    }
    for (int i = 0; i < r.dof(); ++i) EXPECT_NEAR(std::abs(b[i]), worst[i], 1e-9 * std::max(1.0, worst[i])) << i;
    for (int interior = 0; interior < 20; ++interior) {
      std::vector<InertialParameters> p = set.centre;
      for (const auto& [body, k] : free) p[body][k] += u(rng) * set.half_width[body][k];
      const JointVector tau = torques(with_parameters(r, p), s);
      for (int i = 0; i < r.dof(); ++i) EXPECT_LE(std::abs(tau[i]), std::abs(b[i]) * (1 + 1e-12) + 1e-12);
    }
  }
}

TEST(RobustTorque, TheBoundIsTheMaximumOverEveryVertexOfTheBox) { expect_the_maximum_over_every_vertex(ur5e()); }

TEST(RobustTorque, WithJointDrivesTheBoundIsStillTheMaximumOverEveryVertex) {
  expect_the_maximum_over_every_vertex(ur5e_with_drives());
}

// The box encloses the spec's plants as the planner builds them: a payload of any mass in [0, 5] kg with its
// CoM anywhere within 0.1 m of the TCP (attach_payload), on links whose masses and inertias are scaled by
// factors in [0.9, 1.1] (CoMs held). Plants on the edge of the spec get within a few percent of the bound.
TEST(RobustTorque, NoPlantOfTheSpecExceedsTheBound) {
  const RobotModel& r = ur5e();
  const RobustSet set = robust_set(r, spec(5.0, 0.1), "test");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double closest = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const State s = random_state(r, rng);
    const JointVector b = bound(r, set, s);
    for (int plant = 0; plant < 50; ++plant) {
      RobotModel m = r;
      const bool edge = plant % 2 == 0;  // masses and scalings at the ends of their ranges
      for (Body& body : m.bodies) {
        body.mass *= 1.0 + 0.1 * (edge ? (u(rng) < 0 ? -1.0 : 1.0) : u(rng));
        body.inertia_com *= 1.0 + 0.1 * (edge ? (u(rng) < 0 ? -1.0 : 1.0) : u(rng));
      }
      Payload p;
      p.mass_kg = edge ? (u(rng) < 0 ? 1e-9 : 5.0) : 2.5 * (1.0 + u(rng));
      Eigen::Vector3d d(u(rng), u(rng), u(rng));
      p.com_m = 0.1 * (edge ? d.normalized() : d / std::max(1.0, d.norm()));
      attach_payload(p, m);
      const JointVector tau = torques(m, s);
      for (int i = 0; i < r.dof(); ++i) {
        EXPECT_LE(std::abs(tau[i]), std::abs(b[i]) * (1 + 1e-12) + 1e-9) << "joint " << i;
        closest = std::max(closest, std::abs(tau[i]) / std::abs(b[i]));
      }
    }
  }
  EXPECT_GT(closest, 0.9);  // the bound is not loose by an order of magnitude
}

void expect_derivatives_match_central_differences(const RobotModel& r) {
  const RobustSet set = robust_set(r, spec(5.0, 0.1), "test");
  std::mt19937 rng(4);
  const int n = r.dof();
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    State s = random_state(r, rng);
    JointVector tau(n);
    JointMatrix dq, dqd, dqdd;
    robust_torque_derivatives(r, set, s.q.data(), s.qd.data(), s.qdd.data(), tau.data(), dq, dqd, dqdd);
    EXPECT_LT((tau - bound(r, set, s)).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, tau.cwiseAbs().maxCoeff()));
    for (int which = 0; which < 3; ++which)
      for (int j = 0; j < n; ++j) {
        JointVector& x = which == 0 ? s.q : which == 1 ? s.qd : s.qdd;
        const JointMatrix& d = which == 0 ? dq : which == 1 ? dqd : dqdd;
        const double x0 = x[j], h = 1e-6 * std::max(1.0, std::abs(x0));
        x[j] = x0 + h;
        const JointVector plus = bound(r, set, s);
        x[j] = x0 - h;
        const JointVector minus = bound(r, set, s);
        x[j] = x0;
        for (int i = 0; i < n; ++i) {
          const double fd = (plus[i] - minus[i]) / (2 * h);
          // A vertex switch within +-h (a kink of the bound) shows as a one-sided slope change; skip it.
          const double one_sided = (plus[i] - tau[i]) / h - (tau[i] - minus[i]) / h;
          if (std::abs(one_sided) > 1e-3 * std::max(1.0, std::abs(fd))) continue;
          ++compared;
          EXPECT_NEAR(d(i, j), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "joint " << i << " var " << which << j;
        }
      }
  }
  EXPECT_GT(compared, 2000);
}

TEST(RobustTorque, DerivativesMatchCentralDifferences) { expect_derivatives_match_central_differences(ur5e()); }

TEST(RobustTorque, WithJointDrivesDerivativesMatchCentralDifferences) {
  expect_derivatives_match_central_differences(ur5e_with_drives());
}

void expect_rates_are_the_derivative_of_the_centre_torque(const RobotModel& r) {
  const RobustSet nominal = robust_set(r, RobustSpec{}, "test");
  const RobustSet set = robust_set(r, spec(5.0, 0.1), "test");
  std::mt19937 rng(5);
  const int n = r.dof();
  for (int trial = 0; trial < 20; ++trial) {
    const State s = random_state(r, rng);
    JointVector jerk(n);
    for (int j = 0; j < n; ++j) jerk[j] = 20.0 * std::uniform_real_distribution<double>(-1, 1)(rng);
    // d tau / dt along (qd, qdd, jerk) by a central difference in time.
    const double h = 1e-6;
    State plus = s, minus = s;
    plus.q += h * s.qd;
    plus.qd += h * s.qdd;
    plus.qdd += h * jerk;
    minus.q -= h * s.qd;
    minus.qd -= h * s.qdd;
    minus.qdd -= h * jerk;
    const JointVector fd = (torques(r, plus) - torques(r, minus)) / (2 * h);
    JointVector rate(n), robust(n);
    JointMatrix mass, robust_mass;
    robust_torque_rates(r, nominal, s.q.data(), s.qd.data(), s.qdd.data(), jerk.data(), rate.data(), &mass);
    EXPECT_LT((rate - fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fd.cwiseAbs().maxCoeff()));
    robust_torque_rates(r, set, s.q.data(), s.qd.data(), s.qdd.data(), jerk.data(), robust.data(), &robust_mass);
    for (int i = 0; i < n; ++i) EXPECT_GE(std::abs(robust[i]), std::abs(rate[i]) - 1e-9);
    // The mass matrix row of the nominal plant, from RNEA: tau(qdd + e_j) - tau(qdd) at qd = 0.
    State unit{s.q, JointVector::Zero(n), JointVector::Zero(n)};
    const JointVector base = torques(r, unit);
    for (int j = 0; j < n; ++j) {
      unit.qdd.setZero();
      unit.qdd[j] = 1.0;
      const JointVector col = torques(r, unit) - base;
      for (int i = 0; i < n; ++i) EXPECT_NEAR(mass(i, j), col[i], 1e-9 * std::max(1.0, std::abs(col[i])));
    }
  }
}

TEST(RobustTorque, TorqueRatesAreTheDerivativeOfTheCentreTorqueAlongTheMotionWithoutUncertainty) {
  expect_rates_are_the_derivative_of_the_centre_torque(ur5e());
}

TEST(RobustTorque, WithJointDrivesTorqueRatesAreStillTheDerivativeOfTheCentreTorque) {
  expect_rates_are_the_derivative_of_the_centre_torque(ur5e_with_drives());
}

TEST(RobustTorque, ADeclaredPayloadIsTheCentreOfNoOtherBox) {
  // Without payload= the declared payload is carried exactly (no width), with payload= it must lie in it.
  RobotModel r = ur5e();
  Payload p;
  p.mass_kg = 2.0;
  p.com_m = Eigen::Vector3d(0, 0, 0.05);
  attach_payload(p, r);
  std::mt19937 rng(6);
  const State s = random_state(r, rng);
  const JointVector tau = torques(r, s), exact = bound(r, robust_set(r, RobustSpec{}, "test"), s);
  EXPECT_LT((tau - exact).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, tau.cwiseAbs().maxCoeff()));
  EXPECT_THROW(robust_set(r, spec(1.5, 0.0), "--robust"), InputError);
  EXPECT_NO_THROW(robust_set(r, spec(2.0, 0.0), "--robust"));
}

}  // namespace
}  // namespace knotspan
