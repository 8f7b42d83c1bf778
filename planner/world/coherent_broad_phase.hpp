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
  };
  int num_obstacles_ = 0;
  std::vector<Track> tracks_;
  std::vector<double> bound_, bound_at_;  // per (slot, obstacle): bound and `travelled` when computed
};

}  // namespace knotspan
