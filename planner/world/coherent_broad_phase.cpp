#include "planner/world/coherent_broad_phase.hpp"

namespace knotspan {

void CoherentBroadPhase::reset(int num_shapes, int num_obstacles) {
  num_obstacles_ = num_obstacles;
  tracks_.assign(num_shapes, Track{});
  const std::size_t n = static_cast<std::size_t>(num_shapes) * num_obstacles;
  if (bound_.size() < n) {
    bound_.resize(n);
    bound_at_.resize(n);
  }
}

NearestObstacle CoherentBroadPhase::nearest(int slot, const RobotShape& c, const Scene& scene,
                                            DistanceBackend backend, double far) {
  const int n = num_obstacles_;
  if (n == 0) return {std::numeric_limits<double>::infinity(), -1};
  Track& t = tracks_[slot];
  double* bound = bound_.data() + static_cast<std::ptrdiff_t>(slot) * n;
  double* at = bound_at_.data() + static_cast<std::ptrdiff_t>(slot) * n;
  const Eigen::Vector3d centre = c.centre();
  const double reach = c.reach();
  if (!t.valid) {
    t = Track{true, centre, 0.0, 0};
    for (int k = 0; k < n; ++k) {
      bound[k] = obstacle_lower_bound(scene.obstacles[k], centre, reach);
      at[k] = 0.0;
      if (bound[k] < bound[t.hint]) t.hint = k;
    }
  } else {
    t.travelled += (centre - t.centre).norm();
    t.centre = centre;
  }
  if (far < std::numeric_limits<double>::infinity()) {
    bool none_within = true;
    for (int i = 0; i < n && none_within; ++i) {
      const int k = (t.hint + i) % n;  // the last nearest first: if one is within far, most likely that
      if (bound[k] - (t.travelled - at[k]) > far) continue;
      bound[k] = obstacle_lower_bound(scene.obstacles[k], centre, reach);
      at[k] = t.travelled;
      none_within = bound[k] > far || obstacle_farther_than(c, scene.obstacles[k], far, backend);
    }
    if (none_within) return {std::numeric_limits<double>::infinity(), -1};
  }
  NearestObstacle best{obstacle_distance(c, scene.obstacles[t.hint], backend), t.hint};
  for (int k = 0; k < n; ++k) {
    if (k == t.hint || bound[k] - (t.travelled - at[k]) >= best.distance) continue;
    bound[k] = obstacle_lower_bound(scene.obstacles[k], centre, reach);
    at[k] = t.travelled;
    if (bound[k] >= best.distance) continue;
    const double d = obstacle_distance(c, scene.obstacles[k], backend);
    if (d < best.distance) best = {d, k};
  }
  t.hint = best.obstacle;
  return best;
}

}  // namespace knotspan
