// Capsule- and sphere-cylinder distances (cylinder_distance.cpp) against FCL on random pairs, against a
// brute-force minimum over the segment for penetrating pairs (FCL's EPA depth is not exact), and on cases
// whose answer is known by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/fcl_distance.hpp"
#include "random_shapes.hpp"

namespace knotspan {
namespace {

constexpr int kPairs = 10000;
constexpr double kFclTolerance = 1e-6;  // metres (FCL's GJK at distance_tolerance 1e-12)
constexpr double kTouchBand = 1e-6;

Cylinder unit_cylinder() {  // radius 0.5, length 2, along z through the origin
  return Cylinder{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5, 1.0};
}

TEST(CylinderDistance, KnownCases) {
  const Cylinder c = unit_cylinder();
  // Point beside the mantle, above a cap, off the rim, inside near the mantle and near a cap.
  EXPECT_NEAR(point_cylinder_distance({2, 0, 0}, c), 1.5, 1e-15);
  EXPECT_NEAR(point_cylinder_distance({0, 0, 3}, c), 2.0, 1e-15);
  EXPECT_NEAR(point_cylinder_distance({3.5, 0, 5}, c), 5.0, 1e-14);
  EXPECT_NEAR(point_cylinder_distance({0.4, 0, 0}, c), -0.1, 1e-15);
  EXPECT_NEAR(point_cylinder_distance({0, 0.1, 0.95}, c), -0.05, 1e-15);
  Eigen::Vector3d q, n;
  point_cylinder_distance({3.5, 0, 5}, c, &q, &n);
  EXPECT_LT((q - Eigen::Vector3d(0.5, 0, 1)).norm(), 1e-14);
  EXPECT_LT((n - Eigen::Vector3d(0.6, 0, 0.8)).norm(), 1e-14);
  // A capsule parallel to the axis, 1 m from it; one crossing the cylinder; a sphere (zero-length capsule).
  EXPECT_NEAR(distance_value(Capsule{{1, 0, -3}, {1, 0, 3}, 0.1}, c), 0.4, 1e-12);
  EXPECT_NEAR(distance_value(Capsule{{-2, 0, 0}, {2, 0, 0}, 0.1}, c), -0.6, 1e-12);
  EXPECT_NEAR(distance_value(Capsule{{0, 0, 2}, {0, 0, 2}, 0.25}, c), 0.75, 1e-12);
  // The witness normal points from the cylinder to the capsule.
  const DistanceResult r = distance(Capsule{{1, -1, 0.3}, {1, 1, 0.3}, 0.1}, c);
  EXPECT_LT((r.normal - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_NEAR(r.point_a.x(), 0.9, 1e-12);
  EXPECT_NEAR(r.point_b.x(), 0.5, 1e-12);
}

// Brute force: the smallest point distance over a dense grid of the segment, refined around the best cell.
double brute_force(const Capsule& a, const Cylinder& c) {
  const int n = 4000;
  auto f = [&](double t) { return point_cylinder_distance(a.a + t * (a.b - a.a), c); };
  int best = 0;
  for (int i = 1; i <= n; ++i)
    if (f(double(i) / n) < f(double(best) / n)) best = i;
  double lo = std::max(0.0, (best - 1.0) / n), hi = std::min(1.0, (best + 1.0) / n);
  double t_best = double(best) / n, v = f(t_best);
  for (int k = 0; k < 60; ++k) {  // zoom: the best of 21 points, then its two neighbouring cells
    const double step = (hi - lo) / 20.0;
    for (int i = 0; i <= 20; ++i) {
      const double t = lo + step * i, fi = f(t);
      if (fi < v) v = fi, t_best = t;
    }
    lo = std::max(0.0, t_best - step);
    hi = std::min(1.0, t_best + step);
  }
  return v - a.radius;
}

TEST(CylinderDistance, AgreesWithFclOnRandomPairs) {
  test::ShapeSampler sampler(11);
  int separated = 0, overlapping = 0, attempts = 0;
  double worst_fcl = 0.0, worst_brute = 0.0;
  while (separated < kPairs && attempts < 20 * kPairs) {
    ++attempts;
    const Capsule a = sampler.capsule(1.0);
    Cylinder b = sampler.cylinder(1.0);
    if (sampler.chance(0.5)) sampler.place_near(a, &b, 0.5);
    const double d = distance_value(a, b);
    ASSERT_EQ(d, distance(a, b).distance) << "value and witness variants differ";
    if (std::abs(d) < kTouchBand) continue;
    EXPECT_EQ(fcl_collide(a, b), d < 0.0) << "pair " << attempts << " distance " << d;
    if (d < 0.0) {
      if (++overlapping <= 2000) {
        const double err = std::abs(d - brute_force(a, b));
        worst_brute = std::max(worst_brute, err);
        EXPECT_LT(err, 1e-9) << "pair " << attempts;
      }
      continue;
    }
    const double err = std::abs(d - fcl_distance(a, b).distance);
    worst_fcl = std::max(worst_fcl, err);
    EXPECT_LT(err, kFclTolerance) << "pair " << attempts << " ours " << d;
    ++separated;
  }
  EXPECT_EQ(separated, kPairs);
  EXPECT_GT(overlapping, 500);
  std::cout << "[ cylinder ] " << separated << " separated (max |ours - fcl| " << worst_fcl << " m), "
            << overlapping << " overlapping (max |ours - brute force| " << worst_brute << " m)\n";
}

}  // namespace
}  // namespace knotspan
