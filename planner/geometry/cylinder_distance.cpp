// Capsule- and sphere-cylinder distances. A cylinder has no closed form against a segment, but the signed
// distance to a convex set is a convex function of the point, so along the segment p(t) = a + t (b - a) it is
// convex in t and its minimum is found by bisection to the last representable t; the capsule (or sphere) then
// subtracts its radius. The point-cylinder distance itself is closed form.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "planner/geometry/distance.hpp"

namespace knotspan {
namespace {

// Bisection steps: 2^-56 < 1.4e-17, below the spacing of doubles in [0.5, 1].
constexpr int kBisections = 56;

// Any unit vector perpendicular to the unit vector u.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& u) {
  const Eigen::Vector3d helper = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return u.cross(helper).normalized();
}

// Parameter in [0, 1] of the segment point with the smallest signed distance to the cylinder: bisection on
// the sign of the slope n(p(t)) . d (the normal is the gradient of the signed distance, a subgradient on a
// ridge), which is non-decreasing because the function is convex. Bisecting the slope rather than comparing
// values pins t to rounding (values alone are flat to 1e-16 over a 1e-8 band of t at a smooth minimum).
double deepest_parameter(const Capsule& s, const Cylinder& c) {
  const Eigen::Vector3d d = s.b - s.a;
  if (!(d.squaredNorm() > 0.0)) return 0.0;
  auto slope = [&](double t) {
    Eigen::Vector3d n;
    point_cylinder_distance(s.a + t * d, c, nullptr, &n);
    return n.dot(d);
  };
  if (slope(0.0) >= 0.0) return 0.0;
  if (slope(1.0) <= 0.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < kBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double point_cylinder_distance(const Eigen::Vector3d& p, const Cylinder& c, Eigen::Vector3d* surface,
                               Eigen::Vector3d* normal) {
  const Eigen::Vector3d v = p - c.center;
  const double z = v.dot(c.axis);
  const Eigen::Vector3d w = v - z * c.axis;  // radial part
  const double rho = w.norm();
  const Eigen::Vector3d radial = rho > 0.0 ? Eigen::Vector3d(w / rho) : perpendicular(c.axis);
  const double dr = rho - c.radius, dz = std::abs(z) - c.half_length;
  const double side = z >= 0.0 ? 1.0 : -1.0;
  double value;
  Eigen::Vector3d q, n;
  if (dr <= 0.0 && dz <= 0.0) {  // inside: the nearest face
    value = std::max(dr, dz);
    if (dr >= dz) {
      q = c.center + z * c.axis + c.radius * radial;
      n = radial;
    } else {
      q = c.center + side * c.half_length * c.axis + w;
      n = side * c.axis;
    }
  } else {  // outside: the nearest point of the rim, the mantle or a cap
    const double er = std::max(dr, 0.0), ez = std::max(dz, 0.0);
    value = std::sqrt(er * er + ez * ez);
    q = c.center + std::clamp(z, -c.half_length, c.half_length) * c.axis + std::min(rho, c.radius) * radial;
    n = (p - q) / value;
  }
  if (surface) *surface = q;
  if (normal) *normal = n;
  return value;
}

DistanceResult distance(const Capsule& a, const Cylinder& b) {
  const double t = deepest_parameter(a, b);
  const Eigen::Vector3d p = a.a + t * (a.b - a.a);
  DistanceResult r;
  r.distance = point_cylinder_distance(p, b, &r.point_b, &r.normal) - a.radius;
  r.point_a = p - a.radius * r.normal;
  return r;
}

double distance_value(const Capsule& a, const Cylinder& b) {
  const double t = deepest_parameter(a, b);
  return point_cylinder_distance(a.a + t * (a.b - a.a), b) - a.radius;
}

}  // namespace knotspan
