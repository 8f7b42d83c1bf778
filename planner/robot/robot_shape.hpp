#pragma once
// One robot collision shape placed in the world: a capsule (a sphere is a zero-length capsule) or an
// oriented box, in fixed-size per-sample storage. Every shipped robot is capsules only: their hot path reads
// `capsule` after one well-predicted branch on `kind`.
#include <Eigen/Geometry>
#include <cstdint>

#include "planner/geometry/shapes.hpp"

namespace knotspan {

enum class RobotShapeKind : std::uint8_t { kCapsule, kBox };

struct RobotShape {
  RobotShapeKind kind = RobotShapeKind::kCapsule;
  // A capsule's segment and radius. A box reuses the segment's ends for its centre (a) and half extents (b)
  // and keeps its axes as a unit quaternion, so a slot is 96 bytes rather than 184 with a separate Box (the
  // per-sample arrays are copied and swept by the solver). Read a box through box().
  Capsule capsule;
  Eigen::Quaterniond box_axes = Eigen::Quaterniond::Identity();

  RobotShape() = default;
  // A capsule is a robot shape as it stands (implicit, so capsule queries read naturally).
  RobotShape(const Capsule& c) : capsule(c) {}  // NOLINT(google-explicit-constructor)
  explicit RobotShape(const Box& b) { set_box(b.center, b.rotation, b.half_extents); }

  void set_box(const Eigen::Vector3d& center, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half) {
    kind = RobotShapeKind::kBox;
    capsule.a = center;
    capsule.b = half;
    capsule.radius = 0.0;
    box_axes = Eigen::Quaterniond(rotation);
  }
  Box box() const {
    Box b;
    b.center = capsule.a;
    b.rotation = box_axes.toRotationMatrix();
    b.half_extents = capsule.b;
    return b;
  }

  // The shape lies within reach() of centre(): for a capsule half its length plus the radius, for a box its
  // half diagonal. Broad phases bound distances with these.
  Eigen::Vector3d centre() const {
    return kind == RobotShapeKind::kBox ? capsule.a : Eigen::Vector3d(0.5 * (capsule.a + capsule.b));
  }
  double reach() const {
    return kind == RobotShapeKind::kBox ? capsule.b.norm() : 0.5 * (capsule.b - capsule.a).norm() + capsule.radius;
  }
};

}  // namespace knotspan
