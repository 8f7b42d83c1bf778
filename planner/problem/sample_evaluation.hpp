#pragma once
// Everything about one sample point: the physical quantities y (tau, TCP speed, distances) from (q, qd, qdd),
// and the normalised constraint rows g(y) <= 0. One FK per sample is shared by RNEA's caller, the Jacobian
// and every distance query.
#include <array>
#include <memory>

#include "planner/problem/limits.hpp"
#include "planner/problem/row_layout.hpp"
#include "planner/robot/dynamics_derivatives.hpp"
#include "planner/robot/robust_set.hpp"
#include "planner/world/coherent_broad_phase.hpp"
#include "planner/world/clearance.hpp"

namespace knotspan {

struct SampleState {
  std::array<double, kMaxJoints> q{}, qd{}, qdd{};
  std::array<double, kMaxJoints> qddd{};  // jerk; set only when the layout needs_jerk()
};

// Raw physical values at one sample.
struct SampleValues {
  FrameState fs;
  ShapeArray shapes;
  std::array<double, kMaxJoints> tau{};
  std::array<double, kMaxJoints> tau_rate{};  // dtau/dt, N m/s; only with torque-rate rows
  double tcp_speed = 0.0;
  SelfDistance self;
  std::array<NearestObstacle, kMaxShapes> external{};
};

// Context the evaluation needs (no ownership).
struct SampleContext {
  const RobotModel* robot;
  const Scene* scene;
  RowLayout layout;
  DistanceBackend backend = DistanceBackend::kFast;
  /// Set (--robust): tau and the torque rate are the worst over this set's plants (robust_torque.hpp).
  std::shared_ptr<const RobustSet> robust;
};

// The joint torques the rows take at (the frames' q, qd, qdd): RNEA's, or with ctx.robust the signed worst
// over its plants.
void sample_torques(const SampleContext& ctx, const FrameState& fk_at_q, const double* qd, const double* qdd,
                    double* tau);
// torque_rate() below, or with ctx.robust the signed worst over its plants (and that plant's M).
void sample_torque_rate(const SampleContext& ctx, const SampleState& s, double* tau_rate,
                        JointMatrix* mass = nullptr);

// The torque rate at s: dtau/dq qd + dtau/dqd qdd + dtau/dqdd jerk, from RNEA's exact derivatives
// (dynamics_derivatives.hpp); M = dtau/dqdd is returned for the rows' jerk derivative when asked for.
void torque_rate(const RobotModel& robot, const SampleState& s, double* tau_rate, JointMatrix* mass = nullptr);

// Only the motion quantities of v: frames, joint torques and TCP speed (no shapes, no distances), for
// callers that time a path (initial_guess.cpp): the same values evaluate_values gives them.
void evaluate_motion(const SampleContext& ctx, const SampleState& s, SampleValues& v);
// Full evaluation: FK, RNEA, TCP speed, worst self pair, nearest obstacle per external shape. With `broad`,
// nearest obstacles come from its coherent broad phase (same answers, faster along a trajectory).
// With `far` (one distance per external shape, needs `broad`), a shape whose nearest obstacle is certainly
// farther than far[e] gets {infinity, -1} ("none within far": its row reads as unmeasured) instead of the
// exact distance (CoherentBroadPhase::nearest); an infinite far[e] asks for the exact one.
void evaluate_values(const SampleContext& ctx, const SampleState& s, SampleValues& v,
                     CoherentBroadPhase* broad = nullptr, const double* far = nullptr);

// Re-evaluates only the families selected, reusing the nearest obstacle / worst self pair of `reference`
// (the paper's hybrid rule: a perturbation re-queries only the nearest obstacle).
struct Families {
  bool torque = false, tcp = false, self = false, external = false, torque_rate = false;
  bool any() const { return torque || tcp || self || external || torque_rate; }
  // Selects the coupled family a row of `f` needs (the kinematic families need no re-evaluation).
  void add(RowFamily f) {
    torque |= f == RowFamily::kTorque;
    tcp |= f == RowFamily::kTcpSpeed;
    self |= f == RowFamily::kSelfCollision;
    external |= f == RowFamily::kCollision;
    torque_rate |= f == RowFamily::kTorqueRate;
  }
};
// s may differ from the reference's state only in q[moved] (and in any q̇, q̈): the frames of the bodies
// before `moved`, the shapes on them and their distances are the reference's, and so are the joint
// rotations of the bodies after it, so only the rest is recomputed with one sine and cosine (identical
// values: the same computations on the same inputs). Half the work of a finite difference in q on average
// for a 6-joint arm.
void evaluate_values_near_joint(const SampleContext& ctx, const SampleState& s, const SampleValues& reference,
                                const Families& which, int moved, SampleValues& v);

// g rows (layout.rows() values) from the values and limits, by the rules of constraint_families.hpp.
void constraint_rows(const SampleContext& ctx, const LimitSet& limits, const SampleState& s,
                     const SampleValues& v, double* g);

}  // namespace knotspan
