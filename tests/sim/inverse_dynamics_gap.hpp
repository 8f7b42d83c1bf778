#pragma once
// MuJoCo's inverse dynamics against the planner's RNEA on random states, for tests of what a model carries
// (a tool, a payload): both sides must agree, and the part under test must change the torques.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "planner/robot/dynamics.hpp"
#include "sim/sim_model.hpp"
#include "support/random_configuration.hpp"

namespace knotspan::test {

// {worst |RNEA - MuJoCo|, worst |RNEA - RNEA of `without`|} in N m over `trials` random states within the
// robot's velocity and acceleration limits. MuJoCo runs `plant` (default: the sim model's own mjModel) and
// RNEA `robot` (default: the sim model's robot).
inline std::pair<double, double> inverse_dynamics_gap(const SimModel& sim, const RobotModel& without,
                                                      unsigned seed, int trials = 200,
                                                      const mjModel* plant = nullptr,
                                                      const RobotModel* reference = nullptr) {
  const RobotModel& robot = reference ? *reference : sim.robot();
  const int n = robot.dof();
  mjModel* m = mj_copyModel(nullptr, plant ? plant : sim.model());
  m->opt.disableflags |= mjDSBL_CONSTRAINT;  // random states may penetrate the scene
  mjData* d = mj_makeData(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0, effect = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    JointVector q = random_q(robot, rng), qd(n), qdd(n), tau(n), tau_without(n);
    for (int i = 0; i < n; ++i) {
      qd[i] = unit(rng) * robot.bodies[i].limits.velocity;
      qdd[i] = unit(rng) * robot.bodies[i].limits.acceleration;
      d->qpos[sim.qpos_address(i)] = q[i];
      d->qvel[sim.dof_address(i)] = qd[i];
      d->qacc[sim.dof_address(i)] = qdd[i];
    }
    mj_inverse(m, d);
    rnea(robot, q.data(), qd.data(), qdd.data(), tau.data());
    rnea(without, q.data(), qd.data(), qdd.data(), tau_without.data());
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, std::abs(tau[i] - d->qfrc_inverse[sim.dof_address(i)]));
      effect = std::max(effect, std::abs(tau[i] - tau_without[i]));
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return {worst, effect};
}

}  // namespace knotspan::test
