#include "sim/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "planner/robot/dynamics.hpp"
#include "planner/util/errors.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {
namespace {

std::vector<std::string> warning_counts(const mjData* d) {
  static const char* names[mjNWARNING] = {"inertia",
                                          "contact buffer full",
                                          "constraint buffer full",
                                          "visual geoms full",
                                          "bad qpos",
                                          "bad qvel",
                                          "bad qacc",
                                          "bad ctrl"};
  std::vector<std::string> out;
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number > 0)
      out.push_back(std::string("MuJoCo warning '") + (i < 8 ? names[i] : "other") + "' x" +
                    std::to_string(d->warning[i].number));
  return out;
}

}  // namespace

void check_physics_steps(double duration_s, double settle_s, double timestep_s) {
  const double steps = (duration_s + settle_s) / timestep_s;
  if (!(steps <= static_cast<double>(kMaxPhysicsSteps))) {
    std::ostringstream os;
    os << duration_s << " s + " << settle_s << " s settling at a " << timestep_s << " s step is "
       << std::ceil(steps) << " steps, above the largest supported " << kMaxPhysicsSteps
       << " (kMaxPhysicsSteps)";
    throw_input_error("", "physics steps", os.str());
  }
}

ExecutionResult execute(const SimModel& sim, const JointTrajectory& traj, const ExecutionOptions& options,
                        const StepObserver& observer) {
  install_mujoco_handlers();
  const RobotModel& robot = sim.robot();
  const int n = robot.dof();
  if (traj.dof() != n)
    throw SimError("trajectory has " + std::to_string(traj.dof()) + " joints, the sim model " +
                   std::to_string(n));
  if (!(traj.duration_s() > 0.0)) throw SimError("trajectory duration must be positive");
  check_physics_steps(traj.duration_s(), options.settle_time, sim.model()->opt.timestep);
  const mjModel* m = sim.model();
  SimData data(sim);
  mjData* d = data.get();
  const auto wall_start = std::chrono::steady_clock::now();
  take_mujoco_warnings();

  StepRecord r;
  for (JointVector* v :
       {&r.q_des, &r.qd_des, &r.qdd_des, &r.q, &r.qd, &r.qdd, &r.tau_ff, &r.tau_cmd, &r.tau_applied})
    v->setZero(n);
  JointVector q_goal(n), error(n), feedback(n);
  traj.evaluate(0.0, r.q_des.data(), r.qd_des.data(), nullptr);
  traj.evaluate(traj.duration_s(), q_goal.data(), nullptr, nullptr);
  for (int i = 0; i < n; ++i) {
    d->qpos[sim.qpos_address(i)] = r.q_des[i];
    d->qvel[sim.dof_address(i)] = r.qd_des[i];
  }
  const double dt = m->opt.timestep;
  const int move_steps = static_cast<int>(std::ceil(traj.duration_s() / dt - 1e-9));
  const int total_steps = move_steps + static_cast<int>(std::ceil(options.settle_time / dt - 1e-9));
  const double kp = options.bandwidth * options.bandwidth;
  const double kd = 2.0 * options.damping_ratio * options.bandwidth;
  std::vector<mjtNum> acc(m->nv, 0.0), force(m->nv, 0.0);

  ExecutionResult result;
  for (int k = 0; k <= total_steps; ++k) {
    r.step = k;
    r.t = k * dt;
    r.settling = k > move_steps;
    mj_step1(m, d);  // kinematics, contacts, velocities and M(q) at time t
    if (r.settling) {
      r.q_des = q_goal;
      r.qd_des.setZero();
      r.qdd_des.setZero();
    } else {
      traj.evaluate(r.t, r.q_des.data(), r.qd_des.data(), r.qdd_des.data());
    }
    for (int i = 0; i < n; ++i) {
      r.q[i] = d->qpos[sim.qpos_address(i)];
      r.qd[i] = d->qvel[sim.dof_address(i)];
    }
    rnea(robot, r.q_des.data(), r.qd_des.data(), r.qdd_des.data(), r.tau_ff.data());
    std::fill(acc.begin(), acc.end(), 0.0);
    if (options.feedback)
      for (int i = 0; i < n; ++i)
        acc[sim.dof_address(i)] = kp * (r.q_des[i] - r.q[i]) + kd * (r.qd_des[i] - r.qd[i]);
    mj_mulM(m, d, force.data(), acc.data());
    for (int i = 0; i < n; ++i) {
      r.tau_cmd[i] = r.tau_ff[i] + force[sim.dof_address(i)];
      const double limit = robot.bodies[i].limits.effort;
      d->ctrl[sim.actuator(i)] = std::clamp(r.tau_cmd[i], -limit, limit);
    }
    if (k == total_steps) break;  // the final state is measured, not integrated further
    const int bad_before = d->warning[mjWARN_BADQACC].number;
    mj_step2(m, d);
    for (int i = 0; i < n; ++i) {
      r.qdd[i] = d->qacc[sim.dof_address(i)];
      r.tau_applied[i] = d->actuator_force[sim.actuator(i)];
    }
    if (d->warning[mjWARN_BADQACC].number > bad_before) {
      result.diverged = true;
      break;
    }
    if (observer) observer(*d, r);
    ++result.steps;
  }
  result.q_final = r.q;
  result.qd_final = r.qd;
  result.goal_position_error = (r.q - q_goal).cwiseAbs().maxCoeff();
  result.goal_velocity_error = r.qd.cwiseAbs().maxCoeff();
  result.goal_reached = !result.diverged && result.goal_position_error <= options.goal_position_tolerance &&
                        result.goal_velocity_error <= options.goal_velocity_tolerance;
  result.sim_time = result.steps * dt;
  result.warnings = warning_counts(d);
  for (std::string& w : take_mujoco_warnings()) result.warnings.push_back(std::move(w));
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace knotspan
