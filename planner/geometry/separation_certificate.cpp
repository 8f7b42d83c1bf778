#include "planner/geometry/separation_certificate.hpp"

#include <cmath>
#include <limits>

namespace knotspan {

bool capsule_box_farther_than(const Capsule& c, const Box& b, double distance) {
  // The segment in the box frame, as midpoint m and half vector e.
  const Eigen::Vector3d m = b.rotation.transpose() * (0.5 * (c.a + c.b) - b.center);
  const Eigen::Vector3d e = b.rotation.transpose() * (0.5 * (c.b - c.a));
  const Eigen::Vector3d h = b.half_extents.array() + (c.radius + distance);
  const Eigen::Vector3d ae = e.cwiseAbs();
  // Face normals: the projections of segment and grown box do not overlap.
  if (std::abs(m.x()) > h.x() + ae.x() || std::abs(m.y()) > h.y() + ae.y() ||
      std::abs(m.z()) > h.z() + ae.z())
    return true;
  // Segment x box axes (the grown box is still a box, so these six axes decide it exactly).
  return std::abs(m.y() * e.z() - m.z() * e.y()) > h.y() * ae.z() + h.z() * ae.y() ||
         std::abs(m.z() * e.x() - m.x() * e.z()) > h.x() * ae.z() + h.z() * ae.x() ||
         std::abs(m.x() * e.y() - m.y() * e.x()) > h.x() * ae.y() + h.y() * ae.x();
}

double capsule_box_lower_bound(const Capsule& c, const Box& b) {
  const Eigen::Vector3d pa = b.rotation.transpose() * (c.a - b.center);
  const Eigen::Vector3d pb = b.rotation.transpose() * (c.b - b.center);
  const Eigen::Vector3d& h = b.half_extents;
  const Eigen::Vector3d gap =
      (pa.cwiseMin(pb) - h).cwiseMax(-h - pa.cwiseMax(pb)).cwiseMax(0.0);  // per axis, 0 where they overlap
  const double g2 = gap.squaredNorm();
  return g2 > 0.0 ? std::sqrt(g2) - c.radius : -std::numeric_limits<double>::infinity();
}

}  // namespace knotspan
