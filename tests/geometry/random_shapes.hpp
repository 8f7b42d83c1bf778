#pragma once
// Random primitives for the geometry tests. Fixed seeds only, so every failure reproduces.
#include <Eigen/Geometry>
#include <random>

#include "planner/geometry/shapes.hpp"

namespace knotspan::test {

class ShapeSampler {
 public:
  explicit ShapeSampler(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

  Eigen::Vector3d point(double half_range) {
    return Eigen::Vector3d(uniform(-half_range, half_range), uniform(-half_range, half_range),
                           uniform(-half_range, half_range));
  }

  // Uniform rotation from a normalised Gaussian quaternion.
  Eigen::Matrix3d rotation() {
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::Quaterniond q(g(rng_), g(rng_), g(rng_), g(rng_));
    return q.normalized().toRotationMatrix();
  }

  // A few percent of zero-length capsules so the degenerate branch is exercised against FCL too.
  Capsule capsule(double half_range) {
    Capsule c;
    c.a = point(half_range);
    c.b = chance(0.05) ? c.a : Eigen::Vector3d(c.a + point(0.6));
    c.radius = uniform(0.01, 0.3);
    return c;
  }

  Sphere sphere(double half_range) { return Sphere{point(half_range), uniform(0.01, 0.4)}; }

  // Includes flat boxes (one tiny extent) so thin plates are covered.
  Box box(double half_range) {
    Box b;
    b.center = point(half_range);
    b.rotation = rotation();
    b.half_extents = Eigen::Vector3d(uniform(0.01, 0.5), uniform(0.01, 0.5), uniform(0.01, 0.5));
    if (chance(0.1)) b.half_extents[std::uniform_int_distribution<int>(0, 2)(rng_)] = 0.002;
    return b;
  }

  // Includes flat discs and long rods.
  Cylinder cylinder(double half_range) {
    Cylinder c;
    c.center = point(half_range);
    c.axis = rotation().col(2);
    c.radius = chance(0.1) ? 0.005 : uniform(0.01, 0.4);
    c.half_length = chance(0.1) ? 0.002 : uniform(0.01, 0.5);
    return c;
  }

  // Moves b so its reference point lands within `spread` of a random point on a's axis: near-contact
  // and overlapping pairs are rare under independent sampling.
  Eigen::Vector3d near(const Capsule& a, double spread) {
    return a.a + uniform(0.0, 1.0) * (a.b - a.a) + point(spread);
  }
  void place_near(const Capsule& a, Capsule* b, double spread) {
    const Eigen::Vector3d shift = near(a, spread) - 0.5 * (b->a + b->b);
    b->a += shift;
    b->b += shift;
  }
  void place_near(const Capsule& a, Sphere* b, double spread) { b->center = near(a, spread); }
  void place_near(const Capsule& a, Box* b, double spread) { b->center = near(a, spread); }
  void place_near(const Capsule& a, Cylinder* b, double spread) { b->center = near(a, spread); }

 private:
  std::mt19937 rng_;
};

}  // namespace knotspan::test
