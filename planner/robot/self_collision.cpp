#include "planner/robot/self_collision.hpp"

#include <limits>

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
  for (std::size_t k = 0; k < model.self_pairs.size(); ++k) {
    const auto& [i, j] = model.self_pairs[k];
    double d = distance_value(shapes[i], shapes[j]);
    if (d < best.distance) best = {d, static_cast<int>(k)};
  }
  return best;
}

}  // namespace knotspan
