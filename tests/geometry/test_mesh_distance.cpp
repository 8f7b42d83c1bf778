// Capsule-mesh distances (mesh_distance.cpp): a 12-triangle box mesh against the exact capsule-box distance
// (separated and penetrating), icosahedra against FCL's BVH distance and against brute force, and the
// penetration sign and outward normal on cases known by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/fcl_distance.hpp"
#include "planner/geometry/mesh.hpp"
#include "random_meshes.hpp"
#include "random_shapes.hpp"

namespace knotspan {
namespace {

constexpr int kPairs = 10000;
constexpr double kFclTolerance = 1e-6;  // metres: the target of issue 14
constexpr double kTouchBand = 1e-6;

// Brute force, independent of the segment-triangle code: point-triangle distances (each triangle
// separately, unsigned) minimised along the segment on a dense grid, then zoomed around the best cell.
double brute_force_unsigned(const Capsule& a, const Mesh& m) {
  auto f = [&](double t) {
    const Eigen::Vector3d p = a.a + t * (a.b - a.a);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& tri : m.triangles) {
      int feature;
      const Eigen::Vector3d q =
          closest_point_triangle(p, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]], &feature);
      best = std::min(best, (p - q).norm());
    }
    return best;
  };
  const int n = 2000;
  int best = 0;
  for (int i = 1; i <= n; ++i)
    if (f(double(i) / n) < f(double(best) / n)) best = i;
  double t_best = double(best) / n, v = f(t_best);
  double lo = std::max(0.0, t_best - 1.0 / n), hi = std::min(1.0, t_best + 1.0 / n);
  for (int k = 0; k < 60; ++k) {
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

TEST(MeshDistance, BoxMeshEqualsTheExactBoxDistanceApartAndPenetrating) {
  test::ShapeSampler sampler(21);
  int separated = 0, overlapping = 0;
  double worst_apart = 0.0, worst_inside = 0.0;
  for (int i = 0; i < kPairs; ++i) {
    const Capsule a = sampler.capsule(1.0);
    Box b = sampler.box(1.0);
    if (sampler.chance(0.6)) sampler.place_near(a, &b, 0.4);
    const Mesh m = box_mesh(b);
    const DistanceResult exact = distance(a, b), ours = distance(a, m);
    ASSERT_EQ(ours.distance, distance_value(a, m));
    const double err = std::abs(ours.distance - exact.distance);
    if (exact.distance > 0.0) {
      ++separated;
      worst_apart = std::max(worst_apart, err);
      EXPECT_LT(err, 1e-12) << "pair " << i;
    } else if (exact.distance > -a.radius) {
      // Only the radius overlaps: the segment is outside, and both are its distance minus the radius.
      ++overlapping;
      worst_inside = std::max(worst_inside, err);
      EXPECT_LT(err, 1e-9) << "pair " << i << " box " << exact.distance << " mesh " << ours.distance;
    } else {
      // The segment inside: a mesh reports its deepest point's depth, a box the least separating
      // translation, which is never less (every point has to leave).
      ++overlapping;
      EXPECT_LE(exact.distance, ours.distance + 1e-9) << "pair " << i;
    }
    // The normal is a unit vector along which the distance does not shrink (it pushes the capsule out when
    // inside; where the deepest point sits on a ridge of the box the distance may stay flat).
    EXPECT_NEAR(ours.normal.norm(), 1.0, 1e-12);
    Capsule moved = a;
    moved.a += 1e-6 * ours.normal;
    moved.b += 1e-6 * ours.normal;
    EXPECT_GE(distance_value(moved, m), ours.distance - 1e-15) << "pair " << i;
    // And, the segment outside, it is the box's own normal (up to the choice between tied faces, hence the
    // distance check).
    if (exact.distance > -a.radius) {
      EXPECT_NEAR(distance_value(moved, b), distance_value(moved, m), 1e-12) << "pair " << i;
    }
  }
  EXPECT_GT(overlapping, 1000);
  std::cout << "[ box mesh ] " << separated << " separated (max |mesh - box| " << worst_apart << " m), "
            << overlapping << " penetrating (max " << worst_inside << " m)\n";
}

TEST(MeshDistance, AgreesWithFclAndBruteForceOnRandomSeparatedPairs) {
  test::ShapeSampler sampler(22);
  int separated = 0, attempts = 0, brute = 0;
  double worst_fcl = 0.0, worst_brute = 0.0;
  while (separated < kPairs && attempts < 20 * kPairs) {
    ++attempts;
    const Capsule a = sampler.capsule(1.0);
    const bool dented = sampler.chance(0.5);
    Mesh m = test::random_icosahedron(sampler, 1.0, dented);
    const double d = distance_value(a, m);
    if (d < kTouchBand) continue;  // FCL has no inside for a surface model: separated pairs only
    const double err = std::abs(d - fcl_distance(a, m).distance);
    worst_fcl = std::max(worst_fcl, err);
    EXPECT_LT(err, kFclTolerance) << "pair " << attempts << " ours " << d;
    if (++separated % 10 == 0) {
      ++brute;
      const double e = std::abs(d - brute_force_unsigned(a, m));
      worst_brute = std::max(worst_brute, e);
      EXPECT_LT(e, 1e-9) << "pair " << attempts;
    }
  }
  EXPECT_EQ(separated, kPairs);
  std::cout << "[ mesh ] " << separated << " separated segments (max |ours - fcl| " << worst_fcl << " m), "
            << brute << " of them by brute force (max " << worst_brute << " m)\n";
}

// Brute force for penetrating pairs: the exact point-mesh signed distance minimised along the segment on a
// dense grid, zoomed around the best cell.
double brute_force_signed(const Capsule& a, const Mesh& m) {
  auto f = [&](double t) { return point_mesh_distance(a.a + t * (a.b - a.a), m); };
  const int n = 2000;
  int best = 0;
  for (int i = 1; i <= n; ++i)
    if (f(double(i) / n) < f(double(best) / n)) best = i;
  double t_best = double(best) / n, v = f(t_best);
  double lo = std::max(0.0, t_best - 1.0 / n), hi = std::min(1.0, t_best + 1.0 / n);
  for (int k = 0; k < 60; ++k) {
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

TEST(MeshDistance, PenetrationDepthAgreesWithBruteForce) {
  test::ShapeSampler sampler(23);
  double worst[2] = {0.0, 0.0};
  int count[2] = {0, 0}, attempts = 0;
  while ((count[0] < 500 || count[1] < 500) && ++attempts < 100000) {
    const bool dented = sampler.chance(0.5);
    Mesh m = test::random_icosahedron(sampler, 0.0, dented);
    Capsule a = sampler.capsule(0.3);
    if (distance_value(Capsule{a.a, a.b, 0.0}, m) > 0.0 || count[dented] >= 500) continue;  // segment inside
    ++count[dented];
    const double ours = distance_value(a, m), brute = brute_force_signed(a, m);
    // Never shallower than the sampled minimum's basin allows, and exact for the convex shape.
    const double err = std::abs(ours - brute);
    worst[dented] = std::max(worst[dented], err);
    EXPECT_LT(err, dented ? (a.b - a.a).norm() / 64.0 + 1e-9 : 1e-9) << "attempt " << attempts;
  }
  EXPECT_EQ(count[0] + count[1], 1000);
  std::cout << "[ mesh inside ] max |ours - brute force|: convex " << worst[0] << " m, dented " << worst[1]
            << " m\n";
}

// A unit cube mesh (half extent 0.5 at the origin).
Mesh cube() {
  return box_mesh(Box{Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), {0.5, 0.5, 0.5}});
}

TEST(MeshDistance, PenetrationIsNegativeWithAnOutwardNormal) {
  const Mesh m = cube();
  // A sphere 0.1 below the top face: depth 0.1 + radius, pushed up.
  DistanceResult r = distance(Capsule{{0.1, 0.2, 0.4}, {0.1, 0.2, 0.4}, 0.05}, m);
  EXPECT_NEAR(r.distance, -0.15, 1e-12);
  EXPECT_LT((r.normal - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_LT((r.point_b - Eigen::Vector3d(0.1, 0.2, 0.5)).norm(), 1e-12);
  // A capsule straight through along x at y = 0.3: its deepest point is 0.2 from the +y face.
  r = distance(Capsule{{-2, 0.3, 0}, {2, 0.3, 0}, 0.01}, m);
  EXPECT_NEAR(r.distance, -0.21, 1e-12);
  EXPECT_LT((r.normal - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  // Sliding a sphere through the +x face: the distance is continuous (1-Lipschitz) through contact.
  double previous = distance_value(Capsule{{0.7, 0, 0}, {0.7, 0, 0}, 0.1}, m);
  for (int i = 1; i <= 400; ++i) {
    const double x = 0.7 - 0.4 * i / 400.0;
    const double d = distance_value(Capsule{{x, 0, 0}, {x, 0, 0}, 0.1}, m);
    EXPECT_NEAR(d, x - 0.5 - 0.1, 1e-12);
    EXPECT_LE(std::abs(d - previous), 0.4 / 400.0 + 1e-12);
    previous = d;
  }
}

TEST(MeshDistance, PointSignFollowsThePseudoNormalAtCornersAndEdges) {
  const Mesh m = cube();
  Eigen::Vector3d q, n;
  EXPECT_NEAR(point_mesh_distance({1, 1, 1}, m, &q, &n), std::sqrt(0.75), 1e-12);  // off a corner
  EXPECT_LT((q - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 1e-15);
  EXPECT_NEAR(point_mesh_distance({1, 1, 0}, m), std::sqrt(0.5), 1e-12);  // off an edge
  EXPECT_NEAR(point_mesh_distance({0.45, 0.45, 0.45}, m), -0.05, 1e-12);  // inside near a corner
  EXPECT_NEAR(point_mesh_distance({0, 0, 0}, m), -0.5, 1e-12);
  // The dented icosahedron: a point in the dent is outside.
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> t;
  test::icosahedron(v, t);
  const Eigen::Vector3d corner = v[0];
  v[0] *= 0.3;
  Mesh dented;
  ASSERT_EQ(
      make_mesh(v, t, Eigen::Vector3d::Ones(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), dented),
      "");
  EXPECT_GT(point_mesh_distance(0.6 * corner, dented), 0.0);
  EXPECT_LT(point_mesh_distance(0.2 * corner, dented), 0.0);
}

TEST(MeshDistance, MakeMeshRejectsOpenSurfacesAndFlipsInsideOut) {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> t;
  test::icosahedron(v, t);
  Mesh m;
  const Eigen::Vector3d one = Eigen::Vector3d::Ones();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  auto open = t;
  open.pop_back();
  EXPECT_NE(make_mesh(v, open, one, I, Eigen::Vector3d::Zero(), m).find("not a closed surface"),
            std::string::npos);
  EXPECT_NE(make_mesh(v, {}, one, I, Eigen::Vector3d::Zero(), m).find("empty"), std::string::npos);
  auto flipped = t;
  for (auto& f : flipped) std::swap(f[1], f[2]);
  ASSERT_EQ(make_mesh(v, flipped, one, I, Eigen::Vector3d::Zero(), m), "");
  EXPECT_LT(point_mesh_distance(Eigen::Vector3d::Zero(), m), 0.0);
  // A mirroring scale turns the winding too; still the inside is inside.
  ASSERT_EQ(make_mesh(v, t, Eigen::Vector3d(-1, 1, 1), I, Eigen::Vector3d::Zero(), m), "");
  EXPECT_LT(point_mesh_distance(Eigen::Vector3d::Zero(), m), 0.0);
  EXPECT_GT(point_mesh_distance(Eigen::Vector3d(0, 0, 3), m), 0.0);
}

}  // namespace
}  // namespace knotspan
