#pragma once
// Nearest-obstacle queries along a sequence of nearby configurations (the samples of one trajectory, in
// order). An obstacle's lower bound is 1-Lipschitz in the shape's centre, so a bound computed some samples
// ago minus the distance the centre has travelled since is still a lower bound: most obstacles are dismissed
// with one subtraction, and the nearest obstacle of the previous sample is tried first. The answers equal
// nearest_obstacle()'s (same exact distances; on an exact tie either obstacle may be named).
#include <limits>
#include <vector>

#include "planner/world/clearance.hpp"

namespace knotspan {

class CoherentBroadPhase {
 public:
  // Forget every track (call before the first sample of a sequence). Allocates only when sizes grow.
  void reset(int num_shapes, int num_obstacles);
  // Nearest obstacle to robot shape `c`, tracked as shape slot `slot` (one slot per robot shape). A shape's
  // reach about its centre is fixed (it is rigid), so the moved bound stays a lower bound for boxes too.
  //
  // With a finite `far` (>= 0) the caller needs the answer only when the nearest obstacle is within `far`:
  // if every obstacle is certainly farther (moved bound, fresh bound, then obstacle_farther_than), the
  // answer is {infinity, -1} ("none within far") without an exact distance; otherwise it is the exact one.
  NearestObstacle nearest(int slot, const RobotShape& c, const Scene& scene, DistanceBackend backend,
                          double far = std::numeric_limits<double>::infinity());

 private:
  struct Track {
    bool valid = false;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double travelled = 0.0;  // path length of the centre since the track started
    int hint = 0;
    // The far test of a capsule: its segment's ends, the sum over queries of the farther move of the two
    // (no point of the segment moved more), and min over obstacles of far bound + `swept` when computed
    // (the far bounds minus the moves since then are all above far once that minus `swept` is).
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    double swept = 0.0;
    double far_floor = -std::numeric_limits<double>::infinity();
  };
  bool capsule_beyond(Track& t, int slot, const RobotShape& c, const Scene& scene, DistanceBackend backend,
                      double far);
  bool shape_beyond(Track& t, double* bound, double* at, const RobotShape& c, const Scene& scene,
                    DistanceBackend backend, double far);

  int num_obstacles_ = 0;
  std::vector<Track> tracks_;
  std::vector<double> bound_, bound_at_;    // per (slot, obstacle): bound and `travelled` when computed
  std::vector<double> far_bound_, far_at_;  // capsules: capsule_obstacle_lower_bound and `swept` then
};

// is_clear()'s answer along a sequence of nearby configurations (the points of one edge, in order): each
// external shape's obstacles through `broad` (one slot per external shape; reset it per sequence), whose
// far test dismisses most of them without a bound of their own.
bool is_clear(const RobotModel& model, const Scene& scene, const double* q, double self_min_m,
              const double* external_min_m, DistanceBackend backend, CoherentBroadPhase& broad);

}  // namespace knotspan
