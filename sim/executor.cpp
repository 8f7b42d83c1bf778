#include "sim/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "sim/command_stream.hpp"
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

namespace {

// What the controller sees of the state: `delay` steps late, positions with encoder noise.
class Measurement {
 public:
  Measurement(int joints, int delay_steps, double noise_rad, std::uint64_t seed)
      : delay_(delay_steps), noise_(noise_rad), rng_(seed), q_(delay_steps + 1), qd_(delay_steps + 1) {
    for (auto* v : {&q_, &qd_})
      for (JointVector& x : *v) x = JointVector::Zero(joints);
  }
  void push(const JointVector& q, const JointVector& qd, int step) {
    const int slot = step % (delay_ + 1);
    q_[slot] = q;
    qd_[slot] = qd;
    if (step == 0)  // before the first step the robot stood where it starts
      for (int k = 0; k <= delay_; ++k) q_[k] = q, qd_[k] = qd;
    if (noise_ > 0.0)
      for (int i = 0; i < q.size(); ++i) q_[slot][i] += noise_ * normal_(rng_);
  }
  const JointVector& q(int step) const { return q_[(step + 1) % (delay_ + 1)]; }
  const JointVector& qd(int step) const { return qd_[(step + 1) % (delay_ + 1)]; }

 private:
  int delay_;
  double noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<JointVector> q_, qd_;  // ring buffers of delay + 1 measurements
};

// The UR-style target stream (controller.hpp): targets at a fixed period, the loop following the straight
// line between the last two received, with velocity and acceleration from their differences.
class TargetStream {
 public:
  TargetStream(const JointTrajectory& traj, double rate_hz) : traj_(traj), period_(1.0 / rate_hz) {
    const int n = traj.dof();
    for (JointVector* v : {&previous_, &latest_, &velocity_, &previous_velocity_}) v->setZero(n);
  }
  void at(double t, JointVector& q, JointVector& qd, JointVector& qdd) {
    const long k = static_cast<long>(std::floor(t / period_ + 1e-9));
    while (received_ < k) receive(received_ + 1);
    const double s = std::clamp((t - k * period_) / period_, 0.0, 1.0);
    q = previous_ + s * (latest_ - previous_);
    qd = velocity_;
    qdd = (velocity_ - previous_velocity_) / period_;
  }

 private:
  void receive(long k) {
    JointVector target(latest_.size());
    traj_.evaluate(std::min(k * period_, traj_.duration_s()), target.data(), nullptr, nullptr);
    if (k == 0) previous_ = latest_ = target;
    previous_ = latest_;
    latest_ = target;
    previous_velocity_ = velocity_;
    velocity_ = (latest_ - previous_) / period_;
    received_ = k;
  }
  const JointTrajectory& traj_;
  double period_;
  long received_ = -1;
  JointVector previous_, latest_, velocity_, previous_velocity_;
};

// The first command of a Franka-style stream that breaks a limit (command_stream.hpp's differences).
Reflex first_command_reflex(const RobotModel& robot, const JointTrajectory& traj, double rate_hz, double tol) {
  Reflex first;
  static const char* what[] = {"", "command velocity", "command acceleration", "command jerk"};
  for_each_command_difference(traj, rate_hz, [&](const CommandDifference& c) {
    if (first.fired) return;
    for (int i = 0; i < c.value.size(); ++i) {
      const JointLimits& l = robot.bodies[i].limits;
      const double limit = c.order == 1 ? l.velocity : c.order == 2 ? l.acceleration : l.jerk;
      if (limit > 0.0 && std::abs(c.value[i]) > limit * (1.0 + tol)) {
        first = {true, c.t, robot.bodies[i].joint_name, what[c.order], c.value[i], limit};
        return;
      }
    }
  });
  return first;
}

// M(q) a of the planner's model: RNEA's torque for acceleration a at rest, less gravity.
void model_inertia_times(const RobotModel& robot, const JointVector& q, const JointVector& a, JointVector& out,
                         JointVector& scratch) {
  const JointVector zero = JointVector::Zero(q.size());
  FrameState fk;
  forward_kinematics(robot, q.data(), fk);  // once for both passes: RNEA from it needs no trigonometry
  rnea(robot, fk, zero.data(), a.data(), out.data());
  rnea(robot, fk, zero.data(), zero.data(), scratch.data());
  out -= scratch;
}

// The diagonal of the planner's M(q), one unit acceleration per joint.
void model_inertia_diagonal(const RobotModel& robot, const JointVector& q, JointVector& diag) {
  const int n = static_cast<int>(q.size());
  JointVector unit = JointVector::Zero(n), column(n), gravity(n);
  FrameState fk;
  forward_kinematics(robot, q.data(), fk);
  const JointVector zero = JointVector::Zero(n);
  rnea(robot, fk, zero.data(), zero.data(), gravity.data());
  for (int i = 0; i < n; ++i) {
    unit[i] = 1.0;
    rnea(robot, fk, zero.data(), unit.data(), column.data());
    diag[i] = column[i] - gravity[i];
    unit[i] = 0.0;
  }
}

void check_execution_options(const ExecutionOptions& o, double timestep_s) {
  if (o.controller == ControllerKind::kFranka && std::abs(timestep_s - 1e-3) > 1e-12)
    throw_input_error("", "--timestep", "the franka controller streams at 1 kHz: it needs a 0.001 s step");
  if (!(o.integral_hz >= 0.0) || !(2.0 * M_PI * o.integral_hz < o.bandwidth))
    throw_input_error("", "integral action",
                      number_text(o.integral_hz) + " Hz must be >= 0 and below the loop's bandwidth (" +
                          number_text(o.bandwidth / (2.0 * M_PI)) + " Hz)");
  if (!(o.position_rate_hz > 0.0 && o.position_rate_hz <= 1.0 / timestep_s + 1e-9))
    throw_input_error("", "position servo rate", "must be positive and at most the physics rate");
  if (o.delay_steps < 0 || !(o.noise_rad >= 0.0))
    throw_input_error("", "plant", "delay and noise must not be negative");
}

}  // namespace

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
  check_execution_options(options, sim.model()->opt.timestep);
  const mjModel* m = options.plant ? options.plant : sim.model();
  if (m->nv != sim.model()->nv || m->nu != sim.model()->nu || m->ngeom != sim.model()->ngeom)
    throw SimError("the plant's model does not have the sim model's structure");
  // The feedback's inertia: MuJoCo's M(q) is the model's own only for the model itself, measured exactly.
  const bool model_inertia =
      options.plant || options.delay_steps > 0 || options.noise_rad > 0.0 ||
      options.controller == ControllerKind::kPosition;
  std::unique_ptr<mjData, void (*)(mjData*)> data_owner(options.data ? nullptr : mj_makeData(m), mj_deleteData);
  mjData* d = options.data ? options.data : data_owner.get();
  if (!d) throw SimError("MuJoCo could not allocate data for the run");
  mj_resetData(m, d);
  const auto wall_start = std::chrono::steady_clock::now();
  take_mujoco_warnings();

  StepRecord r;
  for (JointVector* v :
       {&r.q_des, &r.qd_des, &r.qdd_des, &r.q, &r.qd, &r.qdd, &r.tau_ff, &r.tau_cmd, &r.tau_applied})
    v->setZero(n);
  JointVector q_goal(n), feedback(n), scratch(n), diag(n), integral = JointVector::Zero(n);
  JointVector previous_tau_cmd(n);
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
  const double ki = kp * 2.0 * M_PI * options.integral_hz;
  std::vector<mjtNum> acc(m->nv, 0.0), force(m->nv, 0.0);
  // A UR-style drive closes its joint loop on its own encoder; its delay is the command path's (the targets
  // arrive late). The torque and Franka loops are external: they act on a late measurement.
  const bool position = options.controller == ControllerKind::kPosition;
  const double command_delay_s = position ? options.delay_steps * m->opt.timestep : 0.0;
  Measurement measured(n, position ? 0 : options.delay_steps, options.noise_rad, options.noise_seed);
  TargetStream targets(traj, options.position_rate_hz);
  const bool franka = options.controller == ControllerKind::kFranka;
  const Reflex command_reflex =
      franka ? first_command_reflex(robot, traj, 1.0 / dt, options.reflex_tolerance) : Reflex{};

  ExecutionResult result;
  for (int k = 0; k <= total_steps; ++k) {
    r.step = k;
    r.t = k * dt;
    r.settling = k > move_steps;
    mj_step1(m, d);  // kinematics, contacts, velocities and M(q) at time t
    if (position) {
      // the stream holds the goal after the end; the loop runs one target period behind what it received
      targets.at(std::max(0.0, r.t - command_delay_s), r.q_des, r.qd_des, r.qdd_des);
      r.plan_time_s = std::clamp(r.t - command_delay_s - 1.0 / options.position_rate_hz, 0.0, traj.duration_s());
    } else if (r.settling) {
      r.q_des = q_goal;
      r.qd_des.setZero();
      r.qdd_des.setZero();
      r.plan_time_s = traj.duration_s();
    } else {
      traj.evaluate(r.t, r.q_des.data(), r.qd_des.data(), r.qdd_des.data());
      r.plan_time_s = r.t;
    }
    for (int i = 0; i < n; ++i) {
      r.q[i] = d->qpos[sim.qpos_address(i)];
      r.qd[i] = d->qvel[sim.dof_address(i)];
    }
    measured.push(r.q, r.qd, k);
    const JointVector& qm = measured.q(k);
    const JointVector& qdm = measured.qd(k);
    rnea(robot, r.q_des.data(), r.qd_des.data(), r.qdd_des.data(), r.tau_ff.data());
    std::fill(acc.begin(), acc.end(), 0.0);
    if (options.feedback)
      for (int i = 0; i < n; ++i)
        acc[sim.dof_address(i)] =
            kp * (r.q_des[i] - qm[i]) + kd * (r.qd_des[i] - qdm[i]) + ki * integral[i];
    if (!model_inertia) {
      mj_mulM(m, d, force.data(), acc.data());
      for (int i = 0; i < n; ++i) feedback[i] = force[sim.dof_address(i)];
    } else {
      JointVector a(n);
      for (int i = 0; i < n; ++i) a[i] = acc[sim.dof_address(i)];
      if (options.controller == ControllerKind::kPosition) {
        model_inertia_diagonal(robot, qm, diag);
        feedback = diag.cwiseProduct(a);
      } else {
        model_inertia_times(robot, qm, a, feedback, scratch);
      }
    }
    bool saturated = false;
    for (int i = 0; i < n; ++i) {
      r.tau_cmd[i] = r.tau_ff[i] + feedback[i];
      const double limit = robot.bodies[i].limits.effort;
      saturated = saturated || std::abs(r.tau_cmd[i]) > limit;
      d->ctrl[sim.actuator(i)] = std::clamp(r.tau_cmd[i], -limit, limit);
    }
    if (ki > 0.0 && !saturated)  // conditional integration: no wind-up against a torque limit
      for (int i = 0; i < n; ++i) integral[i] += dt * (r.q_des[i] - qm[i]);
    if (franka) {
      if (command_reflex.fired && r.t >= command_reflex.t - 1e-12) result.reflex = command_reflex;
      for (int i = 0; i < n && !result.reflex.fired && k > 0; ++i) {
        const double limit = robot.bodies[i].limits.torque_rate;
        const double rate = (r.tau_cmd[i] - previous_tau_cmd[i]) / dt;
        if (limit > 0.0 && std::abs(rate) > limit * (1.0 + options.reflex_tolerance))
          result.reflex = {true, r.t, robot.bodies[i].joint_name, "torque rate", rate, limit};
      }
      previous_tau_cmd = r.tau_cmd;
      if (result.reflex.fired) break;  // the robot stops here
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
    if (options.keep_going && !options.keep_going()) {
      result.stopped = true;
      break;
    }
  }
  result.q_final = r.q;
  result.qd_final = r.qd;
  result.goal_position_error = (r.q - q_goal).cwiseAbs().maxCoeff();
  result.goal_velocity_error = r.qd.cwiseAbs().maxCoeff();
  result.goal_reached = !result.diverged && !result.reflex.fired && !result.stopped &&
                        result.goal_position_error <= options.goal_position_tolerance &&
                        result.goal_velocity_error <= options.goal_velocity_tolerance;
  result.sim_time = result.steps * dt;
  result.warnings = warning_counts(d);
  for (std::string& w : take_mujoco_warnings()) result.warnings.push_back(std::move(w));
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace knotspan
