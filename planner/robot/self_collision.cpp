#include "planner/robot/self_collision.hpp"

#include <limits>

namespace knotspan {

Capsule world_shape(const RobotModel& model, const FrameState& fs, int i) {
  const CollisionShape& s = model.shapes[i];
  Capsule c;
  c.a = fs.point(s.body, s.p1);
  c.b = fs.point(s.body, s.p2);
  c.radius = s.radius;
  return c;
}

void world_shapes(const RobotModel& model, const FrameState& fs, ShapeArray& out) {
  for (std::size_t i = 0; i < model.shapes.size(); ++i) out[i] = world_shape(model, fs, static_cast<int>(i));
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
