#pragma once
// One robot collision shape placed in the world: a capsule (a sphere is a zero-length capsule) or an
// oriented box. Both members are plain data in fixed-size per-sample storage; only the one named by `kind`
// is set. Every shipped robot is capsules only, and their hot path reads `capsule` after one
// well-predicted branch on `kind`.
#include <cstdint>

#include "planner/geometry/shapes.hpp"

namespace knotspan {

enum class RobotShapeKind : std::uint8_t { kCapsule, kBox };

struct RobotShape {
  RobotShapeKind kind = RobotShapeKind::kCapsule;
  Capsule capsule;
  Box box;

  RobotShape() = default;
  // A capsule is a robot shape as it stands (implicit, so capsule queries read naturally).
  RobotShape(const Capsule& c) : capsule(c) {}  // NOLINT(google-explicit-constructor)
  explicit RobotShape(const Box& b) : kind(RobotShapeKind::kBox), box(b) {}

  // The shape lies within reach() of centre(): for a capsule half its length plus the radius, for a box its
  // half diagonal. Broad phases bound distances with these.
  Eigen::Vector3d centre() const {
    return kind == RobotShapeKind::kBox ? box.center : Eigen::Vector3d(0.5 * (capsule.a + capsule.b));
  }
  double reach() const {
    return kind == RobotShapeKind::kBox ? box.half_extents.norm()
                                        : 0.5 * (capsule.b - capsule.a).norm() + capsule.radius;
  }
};

}  // namespace knotspan
