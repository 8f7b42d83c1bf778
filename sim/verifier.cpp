#include "sim/verifier.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "planner/io/output_folder.hpp"
#include "planner/robot/kinematics.hpp"
#include "sim/command_stream.hpp"
#include "sim/contact_check.hpp"
#include "sim/report_writers.hpp"
#include "sim/run_page.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {

const Violation* VerifyReport::find(const std::string& check, const std::string& subject_part) const {
  for (const Violation& v : violations)
    if (v.check == check && v.subject.find(subject_part) != std::string::npos) return &v;
  return nullptr;
}

Verifier::Verifier(const SimModel& model, double trajectory_duration, const VerifyOptions& options)
    : sim_(model), options_(options) {
  const RobotModel& robot = model.robot();
  report_.trajectory_duration = trajectory_duration;
  report_.torque_model_error_bound = options.max_torque_model_error;
  report_.limit_tolerance = options.limit_tolerance;
  // The series is most of the verifier's memory traffic; growing it step by step copies it ~12 times.
  const double settle = ExecutionOptions{}.settle_time;
  check_physics_steps(trajectory_duration, settle, model.timestep());  // before the reserve below
  if (options.keep_series)
    report_.series.reserve(static_cast<std::size_t>((trajectory_duration + settle) / model.timestep()) /
                               std::max(1, options.csv_stride) +
                           2);
  report_.tcp_speed_limit = robot.tcp_speed_limit;
  report_.min_contact_distance = model.options().contact_margin_m;
  for (const Body& b : robot.bodies) {
    JointSummary j;
    j.joint = b.joint_name;
    j.effort_limit = b.limits.effort;
    j.velocity_limit = b.limits.velocity;
    j.acceleration_limit = b.limits.acceleration;
    j.jerk_limit = b.limits.jerk;
    j.torque_rate_limit = b.limits.torque_rate;
    j.lower = b.limits.lower;
    j.upper = b.limits.upper;
    j.min_position = std::numeric_limits<double>::infinity();
    j.max_position = -j.min_position;
    report_.joints.push_back(j);
  }
}

void Verifier::judge(const char* check, const std::string& subject, double t, double value, double limit,
                     double ratio, bool violated) {
  if (!violated) return;
  for (const std::string& c : options_.unjudged_checks)
    if (c == check) return;
  const std::string key = std::string(check) + "|" + subject;
  auto it = open_.find(key);
  if (it == open_.end()) {
    Violation v;
    v.check = check;
    v.subject = subject;
    v.first_time = v.worst_time = v.last_time = t;
    v.worst_value = value;
    v.limit = limit;
    v.ratio = ratio;
    it = open_.emplace(key, v).first;
  }
  Violation& v = it->second;
  ++v.steps;
  v.last_time = t;
  const bool worse = std::isnan(ratio) ? value > v.worst_value : ratio > v.ratio;
  if (worse) {
    v.worst_time = t;
    v.worst_value = value;
    v.limit = limit;
    v.ratio = ratio;
  }
}

void Verifier::observe(const mjData& d, const StepRecord& r) {
  const RobotModel& robot = sim_.robot();
  const mjModel* m = sim_.model();
  const bool judged = options_.check_settle_phase || !r.settling;
  const double tol = 1.0 + options_.limit_tolerance;
  auto magnitude = [&](const char* check, const std::string& subject, double value, double limit) {
    const double ratio = std::abs(value) / limit;
    judge(check, subject, r.t, value, limit, ratio, judged && ratio > tol);
    return std::abs(value);
  };
  JointVector step_jerk = JointVector::Zero(robot.dof()), step_torque_rate = JointVector::Zero(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    JointSummary& j = report_.joints[i];
    j.max_torque_cmd =
        std::max(j.max_torque_cmd, magnitude(check::kTorque, j.joint, r.tau_cmd[i], j.effort_limit));
    if (std::abs(r.tau_cmd[i]) > j.effort_limit) ++j.saturated_steps;
    j.max_torque_applied = std::max(
        j.max_torque_applied, magnitude(check::kAppliedTorque, j.joint, r.tau_applied[i], j.effort_limit));
    j.max_velocity =
        std::max(j.max_velocity, magnitude(check::kVelocity, j.joint, r.qd[i], j.velocity_limit));
    j.max_acceleration = std::max(j.max_acceleration,
                                  magnitude(check::kAcceleration, j.joint, r.qdd[i], j.acceleration_limit));
    if (previous_qdd_.size() == robot.dof() && r.t > previous_t_) {
      const double jerk = (r.qdd[i] - previous_qdd_[i]) / (r.t - previous_t_);
      step_jerk[i] = jerk;
      j.max_jerk = std::max(j.max_jerk, std::abs(jerk));
      if (j.jerk_limit > 0.0) {
        const double bound = options_.simulated_jerk_factor * j.jerk_limit;
        judge(check::kJerk, j.joint, r.t, jerk, bound, std::abs(jerk) / bound,
              judged && std::abs(jerk) > bound * tol);
      }
    }
    if (previous_tau_ff_.size() == robot.dof() && r.t > previous_t_) {
      const double rate = (r.tau_ff[i] - previous_tau_ff_[i]) / (r.t - previous_t_);
      step_torque_rate[i] = rate;
      j.max_torque_rate = std::max(j.max_torque_rate, std::abs(rate));
      if (j.torque_rate_limit > 0.0)
        judge(check::kTorqueRate, j.joint, r.t, rate, j.torque_rate_limit, std::abs(rate) / j.torque_rate_limit,
              judged && std::abs(rate) > j.torque_rate_limit * tol);
    }
    j.min_position = std::min(j.min_position, r.q[i]);
    j.max_position = std::max(j.max_position, r.q[i]);
    if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
      const double mid = 0.5 * (j.lower + j.upper);
      const double bound = r.q[i] >= mid ? j.upper : j.lower;
      const double ratio = (r.q[i] - mid) / (bound - mid);
      judge(check::kPosition, j.joint, r.t, r.q[i], bound, ratio, judged && ratio > tol);
    }
    const double err = std::abs(r.q_des[i] - r.q[i]);
    j.max_tracking_error = std::max(j.max_tracking_error, err);
    judge(check::kJointTracking, j.joint, r.t, err, options_.max_joint_tracking_error,
          err / options_.max_joint_tracking_error, judged && err > options_.max_joint_tracking_error);
    const double model_err = std::abs(r.tau_applied[i] - r.tau_ff[i]);
    j.max_torque_model_error = std::max(j.max_torque_model_error, model_err);
    judge(check::kTorqueModel, j.joint, r.t, model_err, options_.max_torque_model_error,
          model_err / options_.max_torque_model_error, judged && model_err > options_.max_torque_model_error);
    report_.max_torque_model_error = std::max(report_.max_torque_model_error, j.max_torque_model_error);
  }

  previous_qdd_ = r.qdd;
  previous_tau_ff_ = r.tau_ff;
  previous_t_ = r.t;
  mjtNum velocity[6];
  mj_objectVelocity(m, &d, mjOBJ_SITE, sim_.tcp_site(), velocity, 0);
  const double speed = Eigen::Map<const Eigen::Vector3d>(velocity + 3).norm();
  report_.max_tcp_speed =
      std::max(report_.max_tcp_speed, magnitude(check::kTcpSpeed, "tcp", speed, robot.tcp_speed_limit));

  FrameState fs;
  forward_kinematics(robot, r.q_des.data(), fs);
  const Eigen::Vector3d tcp_sim = Eigen::Map<const Eigen::Vector3d>(d.site_xpos + 3 * sim_.tcp_site());
  const double tcp_err = (tcp_position(robot, fs) - tcp_sim).norm();
  report_.max_tcp_tracking_error = std::max(report_.max_tcp_tracking_error, tcp_err);
  judge(check::kTcpTracking, "tcp", r.t, tcp_err, options_.max_tcp_tracking_error,
        tcp_err / options_.max_tcp_tracking_error, judged && tcp_err > options_.max_tcp_tracking_error);
  if (options_.clearance_tube) {
    const ClearanceTube& tube = *options_.clearance_tube;
    FrameState actual_fs;
    forward_kinematics(robot, r.q.data(), actual_fs);
    const TubeWorst w =
        tube_worst(robot, tube, static_cast<int>(std::lround(r.plan_time_s / tube.dt_s)), actual_fs);
    if (w.ratio > report_.max_tracking_clearance_ratio || report_.max_tracking_clearance_subject.empty()) {
      report_.max_tracking_clearance_ratio = w.ratio;
      report_.max_tracking_clearance_deviation_m = w.deviation_m;
      report_.max_tracking_clearance_subject = w.subject;
    }
    judge(check::kTrackingClearance, w.subject, r.t, w.deviation_m, w.clearance_m, w.ratio, judged && w.ratio >= 1.0);
  }
  const double joint_err = (r.q_des - r.q).cwiseAbs().maxCoeff();
  report_.max_joint_tracking_error = std::max(report_.max_joint_tracking_error, joint_err);

  double min_dist = sim_.options().contact_margin_m;
  observe_contacts(d, r, judged, min_dist);
  report_.min_contact_distance = std::min(report_.min_contact_distance, min_dist);

  if (options_.keep_series && r.step % std::max(1, options_.csv_stride) == 0) {
    VerifySample s;
    s.t = r.t;
    s.q = r.q;
    s.qd = r.qd;
    s.qdd = r.qdd;
    s.q_des = r.q_des;
    s.tau_cmd = r.tau_cmd;
    s.tau_applied = r.tau_applied;
    s.tau_ff = r.tau_ff;
    s.jerk = step_jerk;
    s.torque_rate = step_torque_rate;
    s.tcp_speed = speed;
    s.joint_tracking_error = joint_err;
    s.tcp_tracking_error = tcp_err;
    s.min_contact_distance = min_dist;
    report_.series.push_back(std::move(s));
  }
}

// A contact MuJoCo reports as penetrating is judged on the exact distance of the two planner shapes at the
// step's joint angles (contact_check.hpp): a collision only if that too is within the penetration tolerance,
// else the simulator's approximation, reported apart.
void Verifier::observe_contacts(const mjData& d, const StepRecord& r, bool judged, double& min_dist) {
  bool penetrating = false, approximate = false;
  FrameState fs;
  bool placed = false;
  for (int c = 0; c < d.ncon; ++c) {
    const mjContact& con = d.contact[c];
    double dist = con.dist;
    if (dist < 0.0) {
      if (!placed) forward_kinematics(sim_.robot(), r.q.data(), fs);
      placed = true;
      dist = exact_contact_distance(sim_, fs, con);
    }
    min_dist = std::min(min_dist, dist);
    if (!(con.dist < -options_.penetration_tolerance) || !judged) continue;
    const bool self = sim_.is_robot_geom(con.geom1) && sim_.is_robot_geom(con.geom2);
    // Robot geom first, so a subject reads "robot/<shape> vs scene/<obstacle>".
    const bool swap = !sim_.is_robot_geom(con.geom1);
    const std::string subject =
        sim_.geom_name(swap ? con.geom2 : con.geom1) + " vs " + sim_.geom_name(swap ? con.geom1 : con.geom2);
    if (dist > kExactContactTolerance_m - options_.penetration_tolerance) {
      approximate = true;
      auto it = approximate_.find(subject);
      if (it == approximate_.end()) {
        ApproximateContact a;
        a.subject = subject;
        a.first_time = r.t;
        a.min_exact_distance = dist;
        it = approximate_.emplace(subject, a).first;
      }
      ApproximateContact& a = it->second;
      ++a.steps;
      a.last_time = r.t;
      a.min_exact_distance = std::min(a.min_exact_distance, dist);
      if (-con.dist > a.worst_mujoco_depth) {
        a.worst_mujoco_depth = -con.dist;
        a.exact_distance = dist;
        a.worst_time = r.t;
      }
      continue;
    }
    penetrating = true;
    judge(self ? check::kSelfCollision : check::kCollision, subject, r.t, -con.dist, 0.0,
          std::numeric_limits<double>::quiet_NaN(), true);
    report_.max_penetration = std::max(report_.max_penetration, -static_cast<double>(con.dist));
  }
  if (penetrating) ++report_.contact_steps;
  if (approximate) ++report_.approximate_contact_steps;
}

void Verifier::observe_commands(const JointTrajectory& trajectory) {
  report_.command_rate_hz = options_.command_rate_hz;
  const double tol = 1.0 + options_.limit_tolerance;
  static constexpr const char* kChecks[] = {"", check::kCommandVelocity, check::kCommandAcceleration,
                                            check::kCommandJerk};
  for_each_command_difference(trajectory, options_.command_rate_hz, [&](const CommandDifference& c) {
    for (int i = 0; i < c.value.size(); ++i) {
      JointSummary& j = report_.joints[i];
      const double value = c.value[i];
      double& worst = c.order == 1 ? j.max_command_velocity
                      : c.order == 2 ? j.max_command_acceleration
                                     : j.max_command_jerk;
      worst = std::max(worst, std::abs(value));
      const double limit = c.order == 1 ? j.velocity_limit : c.order == 2 ? j.acceleration_limit : j.jerk_limit;
      if (!(limit > 0.0)) continue;  // no jerk limit: reported, not judged
      const double ratio = std::abs(value) / limit;
      judge(kChecks[c.order], j.joint, c.t, value, limit, ratio, ratio > tol);
    }
  });
}

VerifyReport Verifier::finish(const ExecutionResult& execution) {
  report_.execution = execution;
  const bool goal_judged = std::find(options_.unjudged_checks.begin(), options_.unjudged_checks.end(),
                                     check::kGoal) == options_.unjudged_checks.end();
  if (!execution.goal_reached && !execution.reflex.fired && !execution.stopped && goal_judged) {
    Violation v;
    v.check = check::kGoal;
    v.subject = "final_state";
    v.first_time = v.worst_time = v.last_time = execution.sim_time;
    v.worst_value = execution.goal_position_error;
    v.steps = 1;
    open_.emplace(std::string(check::kGoal), v);
  }
  if (execution.reflex.fired) {
    Violation v;
    v.check = check::kReflex;
    v.subject = execution.reflex.joint + " " + execution.reflex.what;
    v.first_time = v.worst_time = v.last_time = execution.reflex.t;
    v.worst_value = execution.reflex.value;
    v.limit = execution.reflex.limit;
    v.ratio = std::abs(execution.reflex.value) / execution.reflex.limit;
    v.steps = 1;
    open_.emplace(std::string(check::kReflex), v);
  }
  if (execution.diverged) {
    Violation v;
    v.check = check::kSimulation;
    v.subject = "diverged";
    v.first_time = v.worst_time = v.last_time = execution.sim_time;
    v.steps = 1;
    open_.emplace(std::string(check::kSimulation), v);
  }
  // A full contact or constraint buffer means contacts went unseen: the run proves nothing.
  for (std::size_t i = 0; i < execution.warnings.size(); ++i) {
    Violation v;
    v.check = check::kSimulation;
    v.subject = execution.warnings[i];
    v.first_time = v.worst_time = v.last_time = 0.0;
    v.steps = 1;
    open_.emplace(std::string(check::kSimulation) + "|warning" + std::to_string(i), v);
  }
  report_.approximate_contacts.clear();
  for (const auto& [subject, a] : approximate_) report_.approximate_contacts.push_back(a);
  report_.violations.clear();
  for (const auto& [key, v] : open_) report_.violations.push_back(v);
  std::stable_sort(report_.violations.begin(), report_.violations.end(),
                   [](const Violation& a, const Violation& b) { return a.first_time < b.first_time; });
  report_.passed = report_.violations.empty();
  return report_;
}

VerifyReport verify(const SimModel& model, const JointTrajectory& trajectory,
                    const ExecutionOptions& execution, const VerifyOptions& options) {
  check_physics_steps(trajectory.duration_s(), execution.settle_time, model.timestep());
  Verifier verifier(model, trajectory.duration_s(), options);
  verifier.observe_commands(trajectory);
  const ExecutionResult result = execute(model, trajectory, execution, verifier.observer());
  return verifier.finish(result);
}

VerifyReport execute_and_verify(const SimModel& model, const JointTrajectory& trajectory,
                                const std::string& out_dir, const ExecutionOptions& execution,
                                const VerifyOptions& options, bool write_plot) {
  check_physics_steps(trajectory.duration_s(), execution.settle_time, model.timestep());  // nothing written
  OutputFolder folder(out_dir, "out_dir");
  VerifyReport report = verify(model, trajectory, execution, options);
  folder.stage(kModelXmlFile).write(model.xml());
  folder.stage(kVerifyCsvFile).write(verify_csv_text(report));
  if (write_plot) write_verify_plot(report, options, folder.stage(kVerifyPlotFile));
  RunFacts facts;  // a library call knows the trajectory, not the plan behind it
  facts.title = "verified run";
  facts.duration_s = trajectory.duration_s();
  folder.stage(kReportPageFile).write(run_page_text(model, report, options, facts));
  folder.stage(kVerifyJsonFile, true).write(verify_json_text(report));
  folder.commit({kVerifyPlotFile});  // an older plot is not this run's
  return report;
}

}  // namespace knotspan
