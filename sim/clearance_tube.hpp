#pragma once
// The clearance the plan keeps, as the bound on how far the executed robot may stray from it (a plant study's
// tracking rule, check tracking_clearance). A shape none of whose points moved more than d from where the plan
// put it is at most d nearer to anything; so if every scene-checked shape deviates by less than its planned
// clearance to the scene, and in every enabled self pair one shape deviates by less than the pair's planned
// distance relative to the other (their distance does not change when both move rigidly together, so the
// pair is compared in the frame of either shape's body, the tighter kept: only the joints between them count), the executed
// robot touches nothing, whichever way it deviates. A shape's largest point
// displacement is its segment ends' for a capsule (the moved capsule is the moved segment swept by the same
// ball) and its corners' for a box (displacement under a rigid motion is affine in the point, so its norm is
// convex and peaks at a vertex). The bound asks nothing of the direction: it is what a plan's margin must
// cover for a robot that tracks worse than the simulated one in an unlucky direction.
#include <vector>

#include "planner/robot/robot_model.hpp"
#include "planner/robot/self_collision.hpp"
#include "planner/scene/scene.hpp"
#include "planner/spline/joint_trajectory.hpp"

namespace knotspan {

/// The plan's clearances on a time grid: every shape checked against the scene to its nearest obstacle and
/// every enabled self pair, at the plan's configuration at k * dt_s, k = 0 .. steps (the last at the duration).
struct ClearanceTube {
  double dt_s = 0.0;
  std::vector<JointVector> q;                 ///< the plan at each grid time
  std::vector<std::vector<double>> external;  ///< [k][e], indexed like RobotModel::external_shapes (m)
  std::vector<std::vector<double>> self;      ///< [k][p], indexed like RobotModel::self_pairs (m)
};

ClearanceTube clearance_tube(const RobotModel& robot, const Scene& scene, const JointTrajectory& plan,
                             double dt_s);

/// The largest displacement of any point of `planned` to its place in `actual` (the same shape, moved).
double shape_deviation(const RobotShape& planned, const RobotShape& actual);

/// The tightest of a configuration's tube bounds: deviation / clearance (>= 1: the bound is broken; a
/// clearance <= 0, which no passing plan has, counts as broken for any deviation).
struct TubeWorst {
  double ratio = 0.0;
  double deviation_m = 0.0;
  double clearance_m = 0.0;
  std::string subject;  ///< the shape's link, or "link_a/link_b" for a self pair
};
/// The executed robot, placed by its FK `actual`, against the tube's grid point k (the plan point the executed
/// state is compared with).
TubeWorst tube_worst(const RobotModel& robot, const ClearanceTube& tube, int k, const FrameState& actual);

/// `shape` after the rigid motion x -> R x + p.
RobotShape rigidly_moved(const RobotShape& shape, const Eigen::Matrix3d& R, const Eigen::Vector3d& p);
/// `shape` moved by the rigid motion that takes body `body`'s frame from `from` to `to`.
RobotShape moved_with_body(const RobotShape& shape, int body, const FrameState& from, const FrameState& to);

}  // namespace knotspan
