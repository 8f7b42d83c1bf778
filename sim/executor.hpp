#pragma once
// Runs a trajectory (knotspan's spline or another planner's samples) on the sim model under torque control,
// step by step at the physics rate, then holds the goal for a settle time and checks that the goal state was
// reached.
//
// Controller, evaluated at every physics step from the measured state (q, qd) at time t:
//   tau_ff  = rnea(q_d, qd_d, qdd_d)                                   (planner dynamics, desired state)
//   tau_cmd = tau_ff + M(q) (Kp (q_d - q) + Kd (qd_d - qd)),  Kp = w^2, Kd = 2 zeta w
//   ctrl    = clip(tau_cmd, +-effort limit)                            (clipping = saturation)
// M(q) is MuJoCo's joint-space inertia at the measured state, so the feedback is PD with inertia-shaped
// gain matrices: every joint's error obeys e'' + 2 zeta w e' + w^2 e = 0 regardless of how light it is
// (the UR5e's wrist 3 has ~1e-4 kg m^2, the shoulder ~3 kg m^2; equal scalar gains would be unstable on one
// or useless on the other at a 1 ms step). Defaults w = 2 pi 10 rad/s, zeta = 1 (critically damped):
//   - Feed-forward alone is not enough: most arm poses are open-loop unstable under gravity, and the kitchen
//     test plan drifts off by radians within seconds without feedback.
//   - The feed-forward is exact up to integration error; what is left is the semi-implicit Euler step's
//     half-step lead (~dt/2 * qd, 1.5 mrad at 3 rad/s). A 10 Hz loop cuts that to ~2 zeta/w * dt/2 * |qdd|,
//     i.e. < 0.3 mrad, well under 1 mm at the TCP.
//   - w dt = 0.063 (0.13 at 2 ms) keeps the discrete loop far from its stability limit (w dt ~ 2).
//   - Feedback torque stays tiny for tracking errors of that size (M * w^2 * 3e-4 < 4 N m on the shoulder),
//     so a feasible plan does not saturate because of the controller.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/spline/joint_trajectory.hpp"
#include "sim/controller.hpp"
#include "sim/sim_model.hpp"

namespace knotspan {

struct ExecutionOptions {
  double settle_time = 0.5;               // s, goal held after the trajectory ends
  double goal_position_tolerance = 1e-3;  // rad, per joint, at the end of the settle time
  double goal_velocity_tolerance = 1e-2;  // rad/s
  double bandwidth = 2.0 * M_PI * 10.0;   // w, rad/s
  double damping_ratio = 1.0;             // zeta
  bool feedback = true;                   // false: feed-forward only (for tests and diagnosis)
  ControllerKind controller = ControllerKind::kTorque;  // sim/controller.hpp
  double integral_hz = 0.0;         // torque and franka: integral action's corner frequency; 0: none
  double position_rate_hz = 500.0;  // position: the target stream's rate
  /// Franka's rate limiting: a command beyond (1 + this) x a limit is a reflex (round-off is not).
  double reflex_tolerance = 1e-3;
  /// The plant simulated instead of the sim model's own mjModel (same structure: sim/plant.hpp). With a
  /// plant, or delay or noise, the feedback's inertia is the planner's M(q) at the measured state (what a
  /// controller knows), not MuJoCo's.
  const mjModel* plant = nullptr;
  /// Data to run in instead of a fresh mj_makeData (reset first, so the run is the same): made for the
  /// simulated model or one of the same structure. Saves the allocation a run would otherwise begin with.
  mjData* data = nullptr;
  /// Torque and franka: the controller acts on the state measured this many physics steps ago. Position: the
  /// targets arrive this late (the drive's own loop measures its encoder at once).
  int delay_steps = 0;
  double noise_rad = 0.0;       // standard deviation of the encoder noise on measured positions
  std::uint64_t noise_seed = 0;
  /// Asked after every observed step; false ends the run there (a plant study stops at the first violation,
  /// as the robot would). Empty: the run goes to the end.
  std::function<bool()> keep_going;
};

/// The first command a Franka-style controller refused (ExecutionOptions::controller kFranka).
struct Reflex {
  bool fired = false;
  double t = 0.0;       ///< s
  std::string joint;
  std::string what;     ///< "command velocity", "command acceleration", "command jerk", "torque rate"
  double value = 0.0, limit = 0.0;
};

// The most physics steps one execution takes (docs/cli.md, "Bounds"): (duration + settle_time) / timestep.
// A step costs ~60 us here (MuJoCo and the verifier) and ~1 kB of the verifier's series and verify.csv when
// every step is kept (VerifyOptions::csv_stride 1): ~30 s and ~0.5 GB at the bound, which the longest
// trajectory (spline/trajectory.hpp, 300 s) at the default 1 ms step stays within.
inline constexpr long kMaxPhysicsSteps = 500000;

// Throws InputError (field "physics steps") when a trajectory of `duration_s` with `settle_s` after it
// takes more than kMaxPhysicsSteps steps of `timestep_s`, naming the bound. execute() runs it first.
void check_physics_steps(double duration_s, double settle_s, double timestep_s);

// One physics step, in planner joint order. All quantities refer to the state at time t.
struct StepRecord {
  int step = 0;
  double t = 0.0;
  bool settling = false;  // t > trajectory duration: holding the goal
  /// The plan's time that q_des stands for: t, the duration while settling, and for the position servo the
  /// time of its late reference (command delay and one target period behind; in between two targets).
  double plan_time_s = 0.0;
  JointVector q_des, qd_des, qdd_des;
  JointVector q, qd, qdd;   // MuJoCo's qpos, qvel at t and the qacc it integrated
  JointVector tau_ff;       // planner-predicted torque (feed-forward)
  JointVector tau_cmd;      // controller output before clipping
  JointVector tau_applied;  // actuator force MuJoCo applied
};

// Called after every step with the mjData whose contacts, kinematics (xpos, site_xpos, cvel) and forces all
// belong to time t (qpos/qvel in it have already advanced to t + dt; use record.q and record.qd).
using StepObserver = std::function<void(const mjData& data, const StepRecord& record)>;

struct ExecutionResult {
  bool goal_reached = false;
  double goal_position_error = 0.0;  // max |q - q_goal| at the end, rad
  double goal_velocity_error = 0.0;  // max |qd - qd_goal| at the end, rad/s
  JointVector q_final, qd_final;
  int steps = 0;
  double sim_time = 0.0;   // simulated seconds (trajectory + settle)
  double wall_time = 0.0;  // seconds spent simulating, verifier checks (observer) included
  bool diverged = false;   // MuJoCo found a non-finite state and reset it; the run was stopped there
  Reflex reflex;           // a Franka-style controller aborted the motion (the run stopped there)
  bool stopped = false;    // ExecutionOptions::keep_going ended the run early
  std::vector<std::string> warnings;  // MuJoCo warnings raised during the run
};

// Starts from the trajectory's initial state (q(0), qd(0)). Throws SimError if the trajectory does not match
// the model's joint count or MuJoCo fails; InputError for options a run cannot take (a Franka-style stream
// off 1 kHz physics, integral action at or above the bandwidth, a negative delay or noise).
ExecutionResult execute(const SimModel& model, const JointTrajectory& trajectory,
                        const ExecutionOptions& options = {}, const StepObserver& observer = {});

}  // namespace knotspan
