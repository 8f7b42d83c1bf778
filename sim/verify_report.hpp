#pragma once
// What the verifier found in one simulated execution (see verifier.hpp for how each number is measured).
#include <limits>
#include <string>
#include <vector>

#include "planner/io/model_provenance.hpp"
#include "sim/executor.hpp"

namespace knotspan {

// Names of the checks, as they appear in Violation::check and verify.json.
namespace check {
inline constexpr const char* kTorque = "joint_torque";                 // commanded torque (saturation)
inline constexpr const char* kAppliedTorque = "joint_torque_applied";  // actuator force MuJoCo applied
inline constexpr const char* kPosition = "joint_position";
inline constexpr const char* kVelocity = "joint_velocity";
inline constexpr const char* kAcceleration = "joint_acceleration";
inline constexpr const char* kTcpSpeed = "tcp_speed";
/// The command stream at the controller's rate, differenced as the robot does (command_stream.hpp).
inline constexpr const char* kCommandVelocity = "command_velocity";
inline constexpr const char* kCommandAcceleration = "command_acceleration";
inline constexpr const char* kCommandJerk = "command_jerk";  // only for a robot with jerk limits
/// MuJoCo's qacc differenced per physics step, against VerifyOptions::simulated_jerk_factor x the jerk limit.
inline constexpr const char* kJerk = "joint_jerk";
/// The planned (feed-forward) torque differenced per physics step, against the torque-rate limits.
inline constexpr const char* kTorqueRate = "torque_rate";
inline constexpr const char* kCollision = "collision";           // robot vs scene
inline constexpr const char* kSelfCollision = "self_collision";  // robot vs robot (SRDF pairs)
inline constexpr const char* kJointTracking = "joint_tracking";
inline constexpr const char* kTcpTracking = "tcp_tracking";
/// A shape's deviation from the plan against the clearance the plan keeps there (clearance_tube.hpp): judged
/// only when VerifyOptions::clearance_tube is given (a plant study).
inline constexpr const char* kTrackingClearance = "tracking_clearance";
inline constexpr const char* kTorqueModel = "torque_model";  // |tau_applied - tau_plan| over its bound
inline constexpr const char* kGoal = "goal";                 // goal state not reached
inline constexpr const char* kSimulation = "simulation";     // MuJoCo diverged or warned
/// A Franka-style controller aborted the motion on a command that broke its rate limits (controller.hpp).
inline constexpr const char* kReflex = "reflex";
}  // namespace check

/// One violated check on one subject (a joint name, "tcp", "final_state", or "robot/<shape> vs
/// scene/<obstacle>").
struct Violation {
  std::string check;
  std::string subject;
  double first_time = 0.0;   ///< s, first step in violation
  double last_time = 0.0;    ///< s, last step in violation (the steps between need not all be)
  double worst_time = 0.0;   ///< s, step of the worst value
  double worst_value = 0.0;  ///< raw: N m, rad, rad/s, rad/s^2, m/s, m (collisions: penetration depth)
  double limit = 0.0;        ///< the bound that worst_value crossed (collisions: 0)
  /// worst value over its limit, 1 = at the limit; for joint_position the normalised position
  /// (q - mid) / (bound - mid); NaN for collisions and the goal.
  double ratio = std::numeric_limits<double>::quiet_NaN();
  int steps = 0;  ///< steps in violation
};

/// Contacts MuJoCo reported as penetrating between two shapes whose exact distance (sim/contact_check.hpp) was
/// positive at those steps: the simulator's approximation, not a collision, so not a violation. One per
/// subject ("robot/<shape> vs scene/<obstacle>" or two robot shapes).
struct ApproximateContact {
  std::string subject;
  double first_time = 0.0, last_time = 0.0;  ///< s
  double worst_time = 0.0;                   ///< s, step of the deepest MuJoCo depth
  double worst_mujoco_depth = 0.0;           ///< m, > 0: the deepest penetration MuJoCo reported
  double exact_distance = 0.0;               ///< m, > 0: the exact distance at worst_time
  double min_exact_distance = 0.0;           ///< m, > 0: the least exact distance over its steps
  int steps = 0;                             ///< steps MuJoCo reported it penetrating
};

/// Per joint maxima over the whole run (trajectory and settle), with the limits they are judged against.
struct JointSummary {
  std::string joint;
  double effort_limit = 0.0, velocity_limit = 0.0, acceleration_limit = 0.0, lower = 0.0, upper = 0.0;
  double jerk_limit = 0.0;  ///< rad/s^3; 0: the robot has none (command jerk is reported, not judged)
  double max_torque_cmd = 0.0, max_torque_applied = 0.0;  ///< |.|, N m
  double max_velocity = 0.0, max_acceleration = 0.0;      ///< |.|
  /// |.| of the command stream's finite differences (VerifyOptions::command_rate_hz).
  double max_command_velocity = 0.0, max_command_acceleration = 0.0, max_command_jerk = 0.0;
  double max_jerk = 0.0;  ///< |.| of the simulated qacc differenced per physics step, rad/s^3
  double torque_rate_limit = 0.0;  ///< N m/s; 0: none (reported, not judged)
  double max_torque_rate = 0.0;    ///< |.| of the feed-forward torque differenced per physics step, N m/s
  double min_position = 0.0, max_position = 0.0;
  double max_tracking_error = 0.0;      ///< |q_des - q|, rad
  double max_torque_model_error = 0.0;  ///< |applied - planner rnea(desired)|, N m
  int saturated_steps = 0;              ///< steps the command was clipped
};

/// One row of verify.csv.
struct VerifySample {
  double t = 0.0;
  JointVector q, qd, qdd, q_des, tau_cmd, tau_applied, tau_ff;
  /// The simulated qdd and the feed-forward torque differenced from the step before (0 at the first step):
  /// what the joint_jerk and torque_rate checks judge (rad/s^3, N m/s).
  JointVector jerk, torque_rate;
  double tcp_speed = 0.0;
  double joint_tracking_error = 0.0;  ///< max over joints, rad
  double tcp_tracking_error = 0.0;    ///< m
  /// m, min over reported contacts (the exact distance for one MuJoCo reports as penetrating); the contact
  /// margin when there is none
  double min_contact_distance = 0.0;
};

struct VerifyReport {
  bool passed = false;
  /// The trajectory file judged and its content hash, written to verify.json so that a verdict names exactly
  /// what it is about; empty for a trajectory that never was a file (the library's verify() of a plan).
  RecordedFile trajectory;
  std::vector<Violation> violations;  ///< ordered by first_time
  std::vector<JointSummary> joints;
  double tcp_speed_limit = 0.0, max_tcp_speed = 0.0;
  double max_joint_tracking_error = 0.0, max_tcp_tracking_error = 0.0;
  /// With a clearance tube: the largest deviation / planned clearance over the run, and where it was.
  double max_tracking_clearance_ratio = 0.0;
  double max_tracking_clearance_deviation_m = 0.0;
  std::string max_tracking_clearance_subject;
  /// Over the run, as VerifySample::min_contact_distance; the contact margin when nothing came that close.
  double min_contact_distance = 0.0;
  double max_penetration = 0.0;  ///< m, >= 0: MuJoCo's deepest depth of a real (exactly re-measured) contact
  int contact_steps = 0;         ///< steps with at least one real penetrating contact
  /// MuJoCo's penetrating contacts that the exact distance refutes (not violations), by subject, and the
  /// steps with at least one of them.
  std::vector<ApproximateContact> approximate_contacts;
  int approximate_contact_steps = 0;
  double max_torque_model_error = 0.0;
  double torque_model_error_bound = 0.0;  ///< N m, VerifyOptions::max_torque_model_error
  double limit_tolerance = 0.0;           ///< VerifyOptions::limit_tolerance the limits were judged with
  double trajectory_duration = 0.0;
  double command_rate_hz = 0.0;  ///< the rate the command stream was differenced at
  /// How the caller chose the model and trajectory (e.g. "forced model: ..."); written to verify.json.
  std::vector<std::string> notes;
  ExecutionResult execution;
  std::vector<VerifySample> series;  ///< every csv_stride-th step

  /// First violation of `check` whose subject contains `subject_part` (nullptr if none).
  const Violation* find(const std::string& check, const std::string& subject_part = "") const;
};

}  // namespace knotspan
