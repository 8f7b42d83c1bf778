#include "planner/world/coherent_broad_phase.hpp"

#include <algorithm>

namespace knotspan {

void CoherentBroadPhase::reset(int num_shapes, int num_obstacles) {
  num_obstacles_ = num_obstacles;
  tracks_.assign(num_shapes, Track{});
  const std::size_t n = static_cast<std::size_t>(num_shapes) * num_obstacles;
  if (bound_.size() < n) {
    bound_.resize(n);
    bound_at_.resize(n);
    far_bound_.resize(n);
    far_at_.resize(n);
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
  const bool fresh = !t.valid;
  if (fresh) {
    t = Track{};
    t.valid = true;
    t.centre = centre;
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
    if (c.kind != RobotShapeKind::kBox) {
      if (fresh) {
        t.a = c.capsule.a;
        t.b = c.capsule.b;
      } else {
        t.swept += std::max((c.capsule.a - t.a).norm(), (c.capsule.b - t.b).norm());
        t.a = c.capsule.a;
        t.b = c.capsule.b;
      }
      if (capsule_beyond(t, slot, c, scene, backend, far))
        return {std::numeric_limits<double>::infinity(), -1};
    } else if (shape_beyond(t, bound, at, c, scene, backend, far)) {
      return {std::numeric_limits<double>::infinity(), -1};
    }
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

// Whether every obstacle is certainly farther than `far` from capsule c: the far bounds moved by what the
// segment swept since, refreshed where that is not enough, then the separating-axis certificate.
bool CoherentBroadPhase::capsule_beyond(Track& t, int slot, const RobotShape& c, const Scene& scene,
                                        DistanceBackend backend, double far) {
  if (t.far_floor - t.swept > far) return true;
  const int n = num_obstacles_;
  double* bound = far_bound_.data() + static_cast<std::ptrdiff_t>(slot) * n;
  double* at = far_at_.data() + static_cast<std::ptrdiff_t>(slot) * n;
  double floor = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const int k = (t.hint + i) % n;  // the last nearest first: if one is within far, most likely that
    if (t.far_floor == -std::numeric_limits<double>::infinity() || bound[k] - (t.swept - at[k]) <= far) {
      bound[k] = capsule_obstacle_lower_bound(c.capsule, scene.obstacles[k]);
      at[k] = t.swept;
      if (!(bound[k] > far) && !obstacle_farther_than(c, scene.obstacles[k], far, backend)) {
        t.far_floor = -std::numeric_limits<double>::infinity();  // bounds of the others may be unset
        return false;
      }
    }
    floor = std::min(floor, bound[k] + at[k]);
  }
  t.far_floor = floor;
  return true;
}

// The same for a box shape, with the centre's bounds (a box turns about its centre, so its corners may move
// farther than the centre: the exact path's centre-and-reach bounds are the ones that stay bounds).
bool CoherentBroadPhase::shape_beyond(Track& t, double* bound, double* at, const RobotShape& c,
                                      const Scene& scene, DistanceBackend backend, double far) {
  const Eigen::Vector3d centre = c.centre();
  const double reach = c.reach();
  for (int i = 0; i < num_obstacles_; ++i) {
    const int k = (t.hint + i) % num_obstacles_;
    if (bound[k] - (t.travelled - at[k]) > far) continue;
    bound[k] = obstacle_lower_bound(scene.obstacles[k], centre, reach);
    at[k] = t.travelled;
    if (!(bound[k] > far) && !obstacle_farther_than(c, scene.obstacles[k], far, backend)) return false;
  }
  return true;
}

bool is_clear(const RobotModel& model, const Scene& scene, const double* q, double self_min_m,
              const double* external_min_m, DistanceBackend backend, CoherentBroadPhase& broad) {
  FrameState fs;
  forward_kinematics(model, q, fs);
  ShapeArray shapes;
  world_shapes(model, fs, shapes);
  for (std::size_t e = 0; e < model.external_shapes.size(); ++e) {
    const double need = external_min_m[e];
    // "None within far" needs far >= 0; below that the exact nearest decides, as it does within far.
    const NearestObstacle n =
        broad.nearest(static_cast<int>(e), shapes[model.external_shapes[e]], scene, backend,
                      need >= 0.0 ? need : std::numeric_limits<double>::infinity());
    if (n.obstacle >= 0 && n.distance < need) return false;
  }
  return model.self_pairs.empty() || !(self_distance(model, shapes).distance < self_min_m);
}

}  // namespace knotspan
