#pragma once
// The robot against the scene: signed distances from its shapes (capsules, boxes) to obstacles, the
// nearest obstacle per shape (pruned by 1-Lipschitz lower bounds), and every clearance at one configuration. This layer sits
// above robot/ and scene/, which know nothing of each other.
#include <array>

#include "planner/robot/self_collision.hpp"
#include "planner/scene/scene.hpp"

namespace knotspan {

enum class DistanceBackend { kFast, kFcl };

struct NearestObstacle {
  double distance = 0.0;
  int obstacle = -1;
};

/// Signed distance between a capsule and one obstacle (exact; witnesses when `result` is wanted).
double obstacle_distance(const Capsule& c, const Obstacle& o,
                         DistanceBackend backend = DistanceBackend::kFast);
/// The same with the witness points and the normal.
DistanceResult obstacle_distance_result(const Capsule& c, const Obstacle& o);
/// The same for a box shape, and for either kind of robot shape (one branch on the kind).
double obstacle_distance(const Box& b, const Obstacle& o, DistanceBackend backend = DistanceBackend::kFast);
/// The box's distance with the witness points and the normal.
DistanceResult obstacle_distance_result(const Box& b, const Obstacle& o);
/// Either kind of robot shape (one branch on the kind).
double obstacle_distance(const RobotShape& s, const Obstacle& o,
                         DistanceBackend backend = DistanceBackend::kFast);
/// Either kind of robot shape, with the witness points and the normal.
DistanceResult obstacle_distance_result(const RobotShape& s, const Obstacle& o);

/// A lower bound on the distance of a shape within `reach` of `centre` (a capsule: its centre, half length +
/// radius; a box: its centre, half diagonal) to an obstacle: the exact
/// distance from the centre to a box or sphere (the bounding sphere for capsules) minus the reach. It is
/// 1-Lipschitz in the centre, which CoherentBroadPhase relies on.
double obstacle_lower_bound(const Obstacle& o, const Eigen::Vector3d& centre, double reach);

/// A lower bound on a capsule's distance to an obstacle from the segment's bounding box in the frame of the
/// obstacle's box (of a mesh's or voxel map's bounding box), else obstacle_lower_bound(); tighter than the
/// latter for long capsules. It lags the exact distance by at most the farthest move of a segment end.
double capsule_obstacle_lower_bound(const Capsule& c, const Obstacle& o);

/// True only if the shape is farther than `distance` (>= 0) from the obstacle: a separating-axis certificate
/// for a capsule against a box (or against the bounding box of a mesh or voxel map, which holds the solid),
/// the exact distance otherwise. Cheaper than obstacle_distance() for the common case it serves: shapes far
/// from everything (CoherentBroadPhase::nearest's `far`).
bool obstacle_farther_than(const RobotShape& s, const Obstacle& o, double distance,
                           DistanceBackend backend = DistanceBackend::kFast);

/// Nearest obstacle to one capsule. Obstacles whose lower bound is already further than the best distance
/// found are skipped (the bound is a true lower bound, so the answer is exact).
NearestObstacle nearest_obstacle(const Capsule& c, const Scene& scene,
                                 DistanceBackend backend = DistanceBackend::kFast);
/// The same for either kind of robot shape.
NearestObstacle nearest_obstacle(const RobotShape& s, const Scene& scene,
                                 DistanceBackend backend = DistanceBackend::kFast);

/// Everything at one configuration, for reports and boundary checks.
struct ClearanceReport {
  SelfDistance self;
  std::array<NearestObstacle, kMaxShapes> external{};  ///< indexed like model.external_shapes
  double min_external = 1e9;
  int min_external_index = -1;  ///< into model.external_shapes
};
/// The robot's self distance and every external shape's nearest obstacle at q.
ClearanceReport clearance(const RobotModel& model, const Scene& scene, const double* q,
                          DistanceBackend backend = DistanceBackend::kFast);

/// Whether every external shape is at least external_min_m[e] from every obstacle and the enabled self
/// pairs at least self_min_m apart: the same answer as comparing clearance()'s distances, but it stops at
/// the first shape too close and skips obstacles whose lower bound already clears the threshold (the path
/// search asks this thousands of times and needs no distances).
bool is_clear(const RobotModel& model, const Scene& scene, const double* q, double self_min_m,
              const double* external_min_m, DistanceBackend backend = DistanceBackend::kFast);

}  // namespace knotspan
