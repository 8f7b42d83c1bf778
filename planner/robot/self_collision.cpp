#include "planner/robot/self_collision.hpp"

#include <array>
#include <limits>
#include <vector>

namespace knotspan {

namespace {

// A capsule-only robot writes exactly what it did before boxes existed.
inline void place(const CollisionShape& s, const FrameState& fs, RobotShape& out) {
  out.kind = s.kind;
  if (s.kind == RobotShapeKind::kBox) {
    out.set_box(fs.point(s.body, s.box_center), fs.rotation(s.body) * s.box_rotation, s.half_extents);
    return;
  }
  out.capsule.a = fs.point(s.body, s.p1);
  out.capsule.b = fs.point(s.body, s.p2);
  out.capsule.radius = s.radius;
}

}  // namespace

RobotShape world_shape(const RobotModel& model, const FrameState& fs, int i) {
  RobotShape out;
  place(model.shapes[i], fs, out);
  return out;
}

void world_shapes(const RobotModel& model, const FrameState& fs, ShapeArray& out) {
  for (std::size_t i = 0; i < model.shapes.size(); ++i) place(model.shapes[i], fs, out[i]);
}

DistanceResult distance(const RobotShape& a, const RobotShape& b) {
  const bool box_a = a.kind == RobotShapeKind::kBox, box_b = b.kind == RobotShapeKind::kBox;
  if (!box_a) return box_b ? distance(a.capsule, b.box()) : distance(a.capsule, b.capsule);
  return box_b ? distance(a.box(), b.box()) : distance(a.box(), b.capsule);
}

double distance_value(const RobotShape& a, const RobotShape& b) {
  const bool box_a = a.kind == RobotShapeKind::kBox, box_b = b.kind == RobotShapeKind::kBox;
  if (!box_a) return box_b ? distance_value(a.capsule, b.box()) : distance_value(a.capsule, b.capsule);
  return box_b ? distance_value(a.box(), b.box()) : distance_value(a.box(), b.capsule);
}

SelfDistance self_distance(const RobotModel& model, const ShapeArray& shapes) {
  SelfDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::size_t np = model.self_pairs.size(), ns = model.shapes.size();
  if (np == 0) return best;
  // Each shape lies within reach() of centre(), so |c_i − c_j| − reach_i − reach_j bounds a pair's signed
  // distance from below (penetrating too: pushing one shape along c_j − c_i by the spheres' overlap
  // separates them). The exact distance of the pair with the smallest bound caps the minimum; pairs whose
  // bound exceeds that cap cannot be the minimum and are not measured. The others are measured in index
  // order, so the answer (value and first pair attaining it) is exactly the full scan's.
  std::array<Eigen::Vector3d, kMaxShapes> centre;
  std::array<double, kMaxShapes> reach;
  for (std::size_t s = 0; s < ns; ++s) {
    centre[s] = shapes[s].centre();
    reach[s] = shapes[s].reach();
  }
  std::array<double, kMaxShapes * kMaxShapes> bound_small;
  std::vector<double> bound_large;
  double* bound = bound_small.data();
  if (np > bound_small.size()) {
    bound_large.resize(np);
    bound = bound_large.data();
  }
  std::size_t first = 0;
  for (std::size_t k = 0; k < np; ++k) {
    const auto& [i, j] = model.self_pairs[k];
    bound[k] = (centre[i] - centre[j]).norm() - reach[i] - reach[j];
    if (bound[k] < bound[first]) first = k;
  }
  const double first_d = distance_value(shapes[model.self_pairs[first].first], shapes[model.self_pairs[first].second]);
  // A margin far above the bound's rounding error and far below any distance that matters.
  const double cap = first_d + 1e-9;
  for (std::size_t k = 0; k < np; ++k) {
    if (bound[k] > cap) continue;
    const auto& [i, j] = model.self_pairs[k];
    const double d = k == first ? first_d : distance_value(shapes[i], shapes[j]);
    if (d < best.distance) best = {d, static_cast<int>(k)};
  }
  return best;
}

}  // namespace knotspan
