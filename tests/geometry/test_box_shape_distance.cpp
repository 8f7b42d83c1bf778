// Box-first distances (a robot's box collision shape) against FCL and against their own definitions:
// separated pairs agree with FCL's distance to 1e-6 m, their witnesses lie on the two surfaces at the
// reported distance, every pair outside the touching band agrees with fcl::collide, a penetrating value is
// negative and moving the box along the normal increases it, and the penetration depth is never deeper than
// the overlap along any direction (the depth's definition, sampled independently).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/fcl_distance.hpp"
#include "random_meshes.hpp"
#include "random_shapes.hpp"
#include "random_voxels.hpp"

namespace knotspan {
namespace {

constexpr double kFclTolerance = 1e-6;   // metres
constexpr double kTouchBand = 1e-6;      // pairs this close to contact are ties for a collision test
constexpr double kSurfaceTolerance = 1e-9;
constexpr double kStep = 1e-5;           // the normal check's move

double box_signed(const Box& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (b.rotation.transpose() * (p - b.center)).cwiseAbs() - b.half_extents;
  const double outside = q.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : q.maxCoeff();
}

Box shifted(Box b, const Eigen::Vector3d& by) {
  b.center += by;
  return b;
}

// The occupancy checks hold the map by pointer (a map is heavy to copy per pair); these forward to the
// library's overloads (found for the other shapes by argument-dependent lookup).
double distance_value(const Box& a, const VoxelMap* m) { return knotspan::distance_value(a, *m); }
DistanceResult distance(const Box& a, const VoxelMap* m) { return knotspan::distance(a, *m); }
bool fcl_collide(const Box& a, const VoxelMap* m) { return knotspan::fcl_collide(a, *m); }

struct Stats {
  int separated = 0, overlapping = 0, pushed_out = 0, not_deeper = 0;
  double max_error = 0.0;
};

// `surface_b`: signed distance of a point to the second shape (0 on its surface). `fcl_inside`: whether
// fcl::collide is a valid reference for this pair (a mesh is a surface to FCL: a box wholly inside it does
// not collide there).
template <typename B>
Stats check(const char* name, unsigned seed, int wanted, const std::function<B(test::ShapeSampler&)>& make_b,
            const std::function<double(const B&, const Eigen::Vector3d&)>& surface_b,
            const std::function<Eigen::Vector3d(const B&)>& anchor, bool collide_reference = true,
            double deeper_allowed = 1e-12,
            const std::function<double(const Box&, const B&)>& reference = [](const Box& a, const B& b) {
              return fcl_distance(a, b).distance;
            }) {
  test::ShapeSampler s(seed);
  Stats st;
  int attempts = 0;
  while (st.separated < wanted && attempts < 20 * wanted) {
    ++attempts;
    const B b = make_b(s);
    Box a = s.box(1.0);
    if (s.chance(0.6)) a.center = anchor(b) + s.point(0.4);
    const double d = distance_value(a, b);
    const DistanceResult r = distance(a, b);
    EXPECT_NEAR(r.distance, d, 1e-12) << name << " pair " << attempts;
    if (std::abs(d) < kTouchBand) continue;
    if (collide_reference) {
      EXPECT_EQ(fcl_collide(a, b), d < 0.0) << name << " pair " << attempts << " d " << d;
    }
    // The normal moves the box away: never deeper, and apart to first order by the step.
    const double moved = distance_value(shifted(a, kStep * r.normal), b);
    EXPECT_GT(moved, d - deeper_allowed) << name << " pair " << attempts << " d " << d;
    st.not_deeper += d < 0.0 && moved >= d;
    if (d < 0.0) {
      ++st.overlapping;
      continue;
    }
    ++st.separated;
    st.pushed_out += moved > d + 0.5 * kStep;
    const double ref = reference(a, b);
    st.max_error = std::max(st.max_error, std::abs(d - ref));
    EXPECT_LT(std::abs(d - ref), kFclTolerance) << name << " pair " << attempts << " ours " << d << " fcl " << ref;
    EXPECT_NEAR((r.point_a - r.point_b).norm(), d, 1e-9) << name << " pair " << attempts;
    EXPECT_LT(std::abs(box_signed(a, r.point_a)), kSurfaceTolerance) << name << " pair " << attempts;
    EXPECT_LT(std::abs(surface_b(b, r.point_b)), kSurfaceTolerance) << name << " pair " << attempts;
    EXPECT_LT((r.normal - (r.point_a - r.point_b) / d).norm(), 1e-6) << name << " pair " << attempts;
  }
  std::cout << "[ fcl      ] " << name << ": " << st.separated << " separated, " << st.overlapping
            << " overlapping, max |ours - fcl| = " << st.max_error << " m, separated pairs moved apart by the "
            << "normal " << st.pushed_out << "\n";
  EXPECT_EQ(st.separated, wanted) << name;
  EXPECT_GT(st.overlapping, wanted / 10) << name;
  EXPECT_GT(st.pushed_out, 0.97 * st.separated) << name;
  EXPECT_GT(st.not_deeper, 0.9 * st.overlapping) << name;
  return st;
}

double segment_distance(const Capsule& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = c.b - c.a;
  const double t = d.squaredNorm() > 0.0 ? std::clamp((p - c.a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (c.a + t * d - p).norm();
}

TEST(BoxShapeDistance, BoxSphereAgreesWithFcl) {
  check<Sphere>(
      "box-sphere", 31, 3000, [](test::ShapeSampler& s) { return s.sphere(1.0); },
      [](const Sphere& b, const Eigen::Vector3d& p) { return (p - b.center).norm() - b.radius; },
      [](const Sphere& b) { return b.center; });
}

TEST(BoxShapeDistance, BoxCapsuleAgreesWithFcl) {
  check<Capsule>(
      "box-capsule", 32, 3000, [](test::ShapeSampler& s) { return s.capsule(1.0); },
      [](const Capsule& b, const Eigen::Vector3d& p) { return segment_distance(b, p) - b.radius; },
      [](const Capsule& b) { return Eigen::Vector3d(0.5 * (b.a + b.b)); });
}

TEST(BoxShapeDistance, BoxBoxAgreesWithFcl) {
  check<Box>(
      "box-box", 33, 3000, [](test::ShapeSampler& s) { return s.box(1.0); }, box_signed,
      [](const Box& b) { return b.center; });
}

TEST(BoxShapeDistance, BoxCylinderAgreesWithFcl) {
  check<Cylinder>(
      "box-cylinder", 34, 3000, [](test::ShapeSampler& s) { return s.cylinder(1.0); },
      [](const Cylinder& b, const Eigen::Vector3d& p) { return point_cylinder_distance(p, b); },
      [](const Cylinder& b) { return b.center; });
}

// FCL sees a mesh as its surface only, so fcl::collide is no reference for a box inside a mesh; the sign
// is checked against the box centre's signed distance instead. Penetrating, the value is the deepest of
// several swept depths (box edges in the mesh, mesh edges in the box): the active one's normal pushes out,
// but where two are nearly tied a move along it may deepen the other, by at most the move.
TEST(BoxShapeDistance, BoxMeshAgreesWithFcl) {
  check<Mesh>(
      "box-mesh", 35, 1500,
      [](test::ShapeSampler& s) { return test::random_icosahedron(s, 0.6, s.chance(0.5)); },
      [](const Mesh& m, const Eigen::Vector3d& p) { return point_mesh_distance(p, m); },
      [](const Mesh& m) { return m.bounds.center; }, false, kStep);
  test::ShapeSampler s(36);
  int inside = 0;
  for (int i = 0; i < 500; ++i) {
    const Mesh m = test::random_icosahedron(s, 0.2, false);
    Box a = s.box(0.3);
    a.half_extents *= 0.2;
    a.center = m.bounds.center + s.point(0.05);
    if (point_mesh_distance(a.center, m) < 0.0) {
      ++inside;
      EXPECT_LT(distance_value(a, m), 0.0) << "box " << i << " has its centre inside the mesh";
    }
    if (fcl_collide(a, m)) {
      EXPECT_LT(distance_value(a, m), kTouchBand) << "box " << i;
    }
  }
  EXPECT_GT(inside, 50);
}

TEST(BoxShapeDistance, BoxOccupancyAgreesWithFclOctree) {
  VoxelMap m;
  ASSERT_EQ(make_voxel_map(test::random_voxels(5), 0.05, test::ShapeSampler(1).rotation(),
                           Eigen::Vector3d(0.1, -0.2, 0.3), m),
            "");
  check<const VoxelMap*>(
      "box-occupancy", 37, 1500, [&](test::ShapeSampler&) { return &m; },
      [](const VoxelMap* map, const Eigen::Vector3d& p) {
        Capsule c;
        c.a = c.b = p;
        return distance_value(c, *map);
      },
      [](const VoxelMap* map) { return map->position; }, true, kStep,
      // FCL's octree distance pairs each voxel with the box through its GJK, which over-reports box
      // distances (fcl_distance.cpp); the reference is FCL's triangle path against every merged box that
      // an independent bound (bounding spheres) does not rule out.
      [](const Box& a, const VoxelMap* map) {
        double best = std::numeric_limits<double>::infinity();
        for (const VoxelBox& vb : map->boxes) {
          Box w;
          w.center = map->rotation * vb.center + map->position;
          w.rotation = map->rotation;
          w.half_extents = vb.half;
          if ((w.center - a.center).norm() - box_reach(w) - box_reach(a) >= best) continue;
          best = std::min(best, fcl_distance(a, w).distance);
        }
        return best;
      });
}

// The depth's definition: the smallest overlap of the two projections over all unit directions. No
// direction may show less overlap than the reported depth (box-box: the exact depth; box-cylinder: found
// within a millimetre of the best of 20000 random directions).
template <typename B>
void check_depth(const char* name, unsigned seed, const std::function<B(test::ShapeSampler&)>& make_b,
                 const std::function<double(const B&, const Eigen::Vector3d&)>& support_along,
                 double slack) {
  test::ShapeSampler s(seed);
  int checked = 0;
  double worst_gap = 0.0;
  for (int i = 0; i < 400 && checked < 150; ++i) {
    const B b = make_b(s);
    Box a = s.box(0.3);
    const double d = distance_value(a, b);
    if (!(d < -1e-4)) continue;
    ++checked;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 20000; ++k) {
      const Eigen::Vector3d n = s.rotation().col(0);
      const double o = (a.rotation.transpose() * n).cwiseAbs().dot(a.half_extents) + support_along(b, n) -
                       n.dot(a.center);
      best = std::min(best, o);
    }
    EXPECT_LE(-d, best + 1e-12) << name << " pair " << i;
    EXPECT_LT(best - (-d), slack) << name << " pair " << i;
    worst_gap = std::max(worst_gap, best - (-d));
  }
  EXPECT_GT(checked, 100) << name;
  std::cout << "[ depth    ] " << name << ": " << checked << " penetrating pairs, best sampled overlap exceeds "
            << "the depth by at most " << worst_gap << " m\n";
}

TEST(BoxShapeDistance, PenetrationDepthIsTheSmallestOverlap) {
  check_depth<Box>(
      "box-box", 41, [](test::ShapeSampler& s) { return s.box(0.3); },
      [](const Box& b, const Eigen::Vector3d& n) {
        return (b.rotation.transpose() * n).cwiseAbs().dot(b.half_extents) + n.dot(b.center);
      },
      0.02);
  check_depth<Cylinder>(
      "box-cylinder", 42, [](test::ShapeSampler& s) { return s.cylinder(0.3); },
      [](const Cylinder& c, const Eigen::Vector3d& n) {
        const double along = std::abs(n.dot(c.axis));
        return c.half_length * along + c.radius * std::sqrt(std::max(0.0, 1.0 - along * along)) +
               n.dot(c.center);
      },
      0.02);
}

}  // namespace
}  // namespace knotspan
