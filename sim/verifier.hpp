#pragma once
// Independent check of an executed plan, from MuJoCo's own state at every physics step:
//   - commanded torque vs effort limit (a command beyond it is clipped: saturation) and applied actuator
//   force;
//   - joint position, velocity and acceleration (qpos, qvel, and the qacc MuJoCo integrated) vs the limits;
//   - TCP speed from MuJoCo's velocity of the `tcp` site (mj_objectVelocity), not from the planner;
//   - every contact MuJoCo reports (robot-scene and SRDF self pairs): dist < 0 is a collision, named by its
//     two geoms; near contacts within the margin only feed the minimum-distance statistics;
//   - tracking error, per joint and at the TCP (planner FK of the desired q vs MuJoCo's site position);
//   - |applied torque - planner rnea(desired state)|, the sim-vs-planner torque discrepancy, against a bound;
//   - the goal state at the end of the settle time, and MuJoCo's own health (divergence, warnings);
//   - the command stream: the plan sampled at the controller's rate (command_rate_hz) and differenced as a
//     position-streaming robot does (command_stream.hpp): its velocity, acceleration and, for a robot with
//     jerk limits, jerk against the limits (Franka aborts a motion on these at 1 kHz);
//   - for a robot with jerk limits, the simulated jerk (qacc differenced per step) against a looser multiple
//     of them (simulated_jerk_factor);
//   - the torque rate of the planned torques (the feed-forward, RNEA of the desired state, differenced per
//     physics step: the commanded torque stream's smooth part) against the side file's torque-rate limits.
// Magnitude limits get a small relative tolerance (limit_tolerance): a plan that rides a limit exactly must
// not fail on round-off; the maxima in the report always show the untolerated ratios.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/clearance_tube.hpp"
#include "sim/executor.hpp"
#include "sim/verify_report.hpp"

namespace knotspan {

inline constexpr double kForeignLimitTolerance = 1e-6;

struct VerifyOptions {
  /// Relative, for torque, position, velocity, acceleration and TCP speed. 1e-3 suits knotspan's own plans,
  /// which aim at 0.99 x the limits; kForeignLimitTolerance is for trajectories knotspan did not plan.
  double limit_tolerance = 1e-3;
  double penetration_tolerance = 0.0;      ///< m; contacts deeper than this count
  double max_tcp_tracking_error = 1e-3;    ///< m
  double max_joint_tracking_error = 2e-3;  ///< rad
  /// Bound on |tau_applied - tau_plan| per joint, N m (check torque_model). What separates the two is the
  /// controller's feedback (executor.hpp), tau_fb = M(q) (Kp e + Kd e'), Kp = w^2 = 3948 s^-2 at the default
  /// 10 Hz. The TCP tracking check allows 1 mm, i.e. ~1 mrad at the shoulder and elbow of a ~1 m arm, whose
  /// inertia is up to ~3 kg m^2 on the UR5e: M Kp e = 3 * 3948 * 1e-3 ~ 12 N m. A larger gap means the
  /// planner's dynamics or the clipping, not tracking, make the difference, so the planned torques are
  /// not what the robot needs. knotspan's kitchen plans stay under ~1 N m.
  double max_torque_model_error = 12.0;
  bool check_settle_phase = true;  ///< also judge the goal-holding steps
  /// The rate of the command stream judged by the command_* checks: Franka's 1 kHz (a UR's servoj takes
  /// 500 Hz, where the same differences are gentler).
  double command_rate_hz = 1000.0;
  /// The simulated motion's jerk (qacc differenced per physics step, check joint_jerk) is judged against this
  /// multiple of the jerk limit: the feedback's step-to-step corrections ride on the plan's jerk (measured on
  /// the Panda's tabletop plans: at most ~1.1 x the command stream's peak), and a motor cannot follow a
  /// command's jerk exactly either; a jump (an impact, a reset) is far beyond it.
  double simulated_jerk_factor = 2.0;
  int csv_stride = 1;              ///< keep every n-th step in the series
  /// The per-step series only feeds verify.csv and the plot; a caller that writes neither (the benchmark)
  /// skips it: about a third of a verification's time goes into storing it.
  bool keep_series = true;
  /// Checks measured and reported but not judged (check:: names). A plant study (sim/plant_study.hpp) leaves
  /// out those that compare the plant with the planner's model (torque_model, joint_tracking, the simulated
  /// joint_acceleration and joint_jerk): on a plant that differs from the model they measure the difference.
  std::vector<std::string> unjudged_checks;
  /// The clearances of the very plan being run, on the physics grid (clearance_tube.hpp): judges
  /// tracking_clearance. Null: not judged (plain verify judges tcp_tracking against its fixed bound).
  std::shared_ptr<const ClearanceTube> clearance_tube;
};

/// Accumulates the checks step by step; pass observer() to execute(). Keeps a reference to `model`.
/// The report's series stores every csv_stride-th step (~0.5 kB each).
class Verifier {
 public:
  Verifier(const SimModel& model, double trajectory_duration, const VerifyOptions& options = {});
  void observe(const mjData& data, const StepRecord& record);
  /// The command_* checks of the trajectory's command stream (independent of the physics).
  void observe_commands(const JointTrajectory& trajectory);
  StepObserver observer() {
    return [this](const mjData& d, const StepRecord& r) { observe(d, r); };
  }
  /// Whether any check has been violated so far.
  bool violated() const { return !open_.empty(); }
  /// Adds the goal and simulation-health checks and sorts the violations.
  VerifyReport finish(const ExecutionResult& execution);

 private:
  void judge(const char* check, const std::string& subject, double t, double value, double limit,
             double ratio, bool violated);
  const SimModel& sim_;
  VerifyOptions options_;
  VerifyReport report_;
  void observe_contacts(const mjData& d, const StepRecord& r, bool judged, double& min_dist);
  std::map<std::string, Violation> open_;  ///< keyed by check + subject
  std::map<std::string, ApproximateContact> approximate_;  ///< keyed by subject
  JointVector previous_qdd_, previous_tau_ff_;  ///< the last step's (empty before the first step)
  double previous_t_ = 0.0;
};

/// execute() + Verifier, no files and no plot: the path for the benchmark and library callers.
VerifyReport verify(const SimModel& model, const JointTrajectory& trajectory,
                    const ExecutionOptions& execution = {}, const VerifyOptions& options = {});

/// verify(), then writes into out_dir (created if missing, locked for the call: planner/io/output_folder.hpp):
/// model.xml, verify.csv, verify.png when write_plot (needs gnuplot on PATH; throws SimError naming it
/// otherwise), report.html (sim/run_page.hpp), verify.json last; all or none of them (OutputError, InputError for a folder in use or unusable).
/// For the video of the same run: render(model, trajectory, options, &report) with options.out_dir = out_dir.
VerifyReport execute_and_verify(const SimModel& model, const JointTrajectory& trajectory,
                                const std::string& out_dir, const ExecutionOptions& execution = {},
                                const VerifyOptions& options = {}, bool write_plot = true);

}  // namespace knotspan
