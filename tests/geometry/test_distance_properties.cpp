// Properties that hold for every pair: the normal is the gradient, the fast variants are the same
// numbers, witnesses sit on the surfaces, and capsule-box penetration matches a brute-force minimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

#include "planner/geometry/distance.hpp"
#include "random_shapes.hpp"

namespace knotspan {
namespace {

// Central difference of distance_value when shape a is translated by +-h along each axis.
template <typename B>
Eigen::Vector3d translation_gradient(const Capsule& a, const B& b, double h) {
  Eigen::Vector3d g;
  for (int k = 0; k < 3; ++k) {
    Capsule plus = a, minus = a;
    plus.a[k] += h;
    plus.b[k] += h;
    minus.a[k] -= h;
    minus.b[k] -= h;
    g[k] = (distance_value(plus, b) - distance_value(minus, b)) / (2.0 * h);
  }
  return g;
}

// Separated by at least 1 cm so the O(h^2 / d^2) truncation error of the difference is ~1e-8.
template <typename B, typename MakeB>
void check_normal(unsigned seed, MakeB make_b) {
  test::ShapeSampler sampler(seed);
  int checked = 0;
  while (checked < 3000) {
    const Capsule a = sampler.capsule(1.0);
    const B b = make_b(sampler);
    const DistanceResult r = distance(a, b);
    if (r.distance < 1e-2) continue;
    const Eigen::Vector3d g = translation_gradient(a, b, 1e-6);
    EXPECT_LT((g - r.normal).norm(), 1e-6)
        << "pair " << checked << " normal " << r.normal.transpose() << " fd " << g.transpose();
    ++checked;
  }
}

TEST(Normal, CapsuleCapsuleIsGradient) {
  check_normal<Capsule>(21, [](test::ShapeSampler& s) { return s.capsule(1.0); });
}
TEST(Normal, CapsuleSphereIsGradient) {
  check_normal<Sphere>(22, [](test::ShapeSampler& s) { return s.sphere(1.0); });
}
TEST(Normal, CapsuleBoxIsGradient) {
  check_normal<Box>(23, [](test::ShapeSampler& s) { return s.box(1.2); });
}

// Distance from a point to a capsule's axis segment.
double point_segment_distance(const Eigen::Vector3d& p, const Capsule& c) {
  const Eigen::Vector3d d = c.b - c.a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - c.a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (c.a + t * d)).norm();
}

// Signed distance of a world point to a box (exact, inside and outside).
double point_box_sd(const Eigen::Vector3d& p, const Box& b) {
  const Eigen::Vector3d q = b.rotation.transpose() * (p - b.center);
  const Eigen::Vector3d e = q.cwiseAbs() - b.half_extents;
  const double outside = e.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : e.maxCoeff();
}

template <typename B, typename MakeB>
void check_fast_and_witnesses(unsigned seed, MakeB make_b,
                              double (*surface_b)(const Eigen::Vector3d&, const B&)) {
  test::ShapeSampler sampler(seed);
  for (int i = 0; i < 20000; ++i) {
    const Capsule a = sampler.capsule(1.0);
    const B b = make_b(sampler);
    const DistanceResult r = distance(a, b);
    ASSERT_TRUE(std::isfinite(r.distance));
    EXPECT_NEAR(distance_value(a, b), r.distance, 1e-15);
    EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12);
    // Penetrating capsule-box reports the witness segment point's sphere pushed against the exit
    // direction, which may lie inside the capsule, never outside it.
    if (std::is_same_v<B, Box> && r.distance < 0.0) {
      EXPECT_LE(point_segment_distance(r.point_a, a), a.radius + 1e-12) << i;
    } else {
      EXPECT_NEAR(point_segment_distance(r.point_a, a), a.radius, 1e-12) << i;
    }
    EXPECT_NEAR(surface_b(r.point_b, b), 0.0, 1e-12) << i;
    EXPECT_NEAR((r.point_a - r.point_b).dot(r.normal), r.distance, 1e-12) << i;
  }
}

TEST(FastVariant, CapsuleCapsuleSameValueAndSurfaceWitnesses) {
  check_fast_and_witnesses<Capsule>(
      31, [](test::ShapeSampler& s) { return s.capsule(1.0); },
      [](const Eigen::Vector3d& p, const Capsule& c) { return point_segment_distance(p, c) - c.radius; });
}
TEST(FastVariant, CapsuleSphereSameValueAndSurfaceWitnesses) {
  check_fast_and_witnesses<Sphere>(
      32, [](test::ShapeSampler& s) { return s.sphere(1.0); },
      [](const Eigen::Vector3d& p, const Sphere& sp) { return (p - sp.center).norm() - sp.radius; });
}
TEST(FastVariant, CapsuleBoxSameValueAndSurfaceWitnesses) {
  check_fast_and_witnesses<Box>(
      33, [](test::ShapeSampler& s) { return s.box(1.2); },
      [](const Eigen::Vector3d& p, const Box& b) { return point_box_sd(p, b); });
}

// min over t of sd(p(t)) is convex in t; golden-section search to 1e-13 in t is an independent check of
// the separated piecewise-quadratic minimum (and, inside, of the deepest point's depth).
double brute_force_capsule_box(const Capsule& c, const Box& b) {
  auto f = [&](double t) { return point_box_sd(c.a + t * (c.b - c.a), b); };
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 1.0;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > 1e-13) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = f(x2);
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))}) - c.radius;
}

// The translation along unit u that takes the segment out of the box: the box's support minus the
// segment's lowest projection (support functions; no separating-axis candidates assumed).
double exit_translation(const Capsule& c, const Box& b, const Eigen::Vector3d& u) {
  const Eigen::Vector3d ul = b.rotation.transpose() * u;
  const double support = ul.cwiseAbs().dot(b.half_extents) + u.dot(b.center);
  return support - std::min(u.dot(c.a), u.dot(c.b));
}

TEST(CapsuleBoxBruteForce, PenetratingAndSeparated) {
  test::ShapeSampler sampler(41);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  int penetrating = 0;
  for (int i = 0; i < 20000; ++i) {
    const Capsule a = sampler.capsule(0.8);
    Box b = sampler.box(0.5);
    if (sampler.chance(0.5)) sampler.place_near(a, &b, 0.2);
    const double fast = distance_value(a, b);
    const double deepest = brute_force_capsule_box(a, b);
    if (deepest + a.radius > 0.0) {
      // Apart: segment length ~1, so a 1e-13 bracket in t bounds the value error well below 1e-10.
      EXPECT_NEAR(fast, deepest, 1e-10) << i;
      continue;
    }
    ++penetrating;
    const double depth = -(fast + a.radius);
    // Never shallower than the deepest point (every point must leave), and zero on contact only.
    EXPECT_LE(fast, deepest + 1e-12) << i;
    // Achieved: the reported normal carries the segment out by that translation...
    const DistanceResult r = distance(a, b);
    Capsule moved = a;
    moved.a += (depth + 1e-9) * r.normal;
    moved.b += (depth + 1e-9) * r.normal;
    moved.radius = 0.0;
    EXPECT_GT(distance_value(moved, b), 0.0) << i;
    EXPECT_NEAR(exit_translation(a, b, r.normal), depth, 1e-12) << i;
    // ...and least: no direction needs less (random directions, independent of the axis candidates).
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      EXPECT_GE(exit_translation(a, b, u), depth - 1e-12) << i;
    }
  }
  EXPECT_GT(penetrating, 2000);  // the segment itself enters the box often enough
}

}  // namespace
}  // namespace knotspan
