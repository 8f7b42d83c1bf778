// Capsule-occupancy distances (voxel_map.cpp, voxel_distance.cpp): the merged boxes cover exactly the voxels;
// the hierarchy's answer equals the brute-force minimum over the voxels (apart) and over the merged boxes
// (always); it agrees with FCL's octree distance, on an octree built here straight from the voxel list, to
// 1e-6 m on random capsules (the target of issue 14); witnesses, normal and pose are consistent.
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <iostream>
#include <set>
#include <tuple>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/fcl_distance.hpp"
#include "planner/geometry/voxel_map.hpp"
#include "random_shapes.hpp"
#include "random_voxels.hpp"

namespace knotspan {
namespace {

constexpr double kResolution = 0.05;
constexpr double kFclTolerance = 1e-6;  // metres: the target of issue 14
constexpr double kTouchBand = 1e-6;

VoxelMap map_of(const std::vector<Eigen::Vector3i>& voxels, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity(),
                const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  VoxelMap m;
  EXPECT_EQ(make_voxel_map(voxels, kResolution, r, t, m), "");
  return m;
}

Box voxel_box(const Eigen::Vector3i& v) {
  Box b;
  b.half_extents = Eigen::Vector3d::Constant(0.5 * kResolution);
  b.center = kResolution * v.cast<double>() + b.half_extents;
  return b;
}

// FCL's reference, independent of the merge and the hierarchy: the voxel list as OctoMap leaves, FCL's
// octree traversal, its GJK (GST_INDEP at 1e-12, as fcl_distance.cpp) per leaf box.
class FclOctree {
 public:
  explicit FclOctree(const std::vector<Eigen::Vector3i>& voxels) {
    auto tree = std::make_shared<octomap::OcTree>(kResolution);
    for (const Eigen::Vector3i& v : voxels)
      tree->updateNode(octomap::OcTreeKey(v.x() + 32768, v.y() + 32768, v.z() + 32768), true);
    tree_ = std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
  }
  double distance(const Capsule& c) const {
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;
    request.distance_tolerance = 1e-12;
    fcl::DistanceResultd result;
    const auto [shape, pose] = capsule(c);
    fcl::distance(tree_.get(), fcl::Transform3d::Identity(), shape.get(), pose, request, result);
    return result.min_distance;
  }
  bool collide(const Capsule& c) const {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    const auto [shape, pose] = capsule(c);
    fcl::collide(tree_.get(), fcl::Transform3d::Identity(), shape.get(), pose, request, result);
    return result.isCollision();
  }

 private:
  static std::pair<std::shared_ptr<fcl::CollisionGeometryd>, fcl::Transform3d> capsule(const Capsule& c) {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = 0.5 * (c.a + c.b);
    const double length = (c.b - c.a).norm();
    if (!(length > 0.0)) return {std::make_shared<fcl::Sphered>(c.radius), pose};
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (c.b - c.a) / length)
                        .toRotationMatrix();
    return {std::make_shared<fcl::Capsuled>(c.radius, length), pose};
  }
  std::shared_ptr<fcl::OcTreed> tree_;
};

// Capsules around the voxels (within ~0.8 m of the origin), many of them close to the occupied space.
Capsule random_capsule(test::ShapeSampler& s) {
  Capsule c;
  c.a = s.point(0.8);
  c.b = s.chance(0.05) ? c.a : Eigen::Vector3d(c.a + s.point(0.3));
  c.radius = s.uniform(0.005, 0.1);
  return c;
}

TEST(VoxelMap, MergedBoxesCoverExactlyTheVoxelsOnce) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<Eigen::Vector3i> voxels = test::random_voxels(seed);
    const std::set<std::tuple<int, int, int>> unique = [&] {
      std::set<std::tuple<int, int, int>> u;
      for (const auto& v : voxels) u.emplace(v.x(), v.y(), v.z());
      return u;
    }();
    const VoxelMap m = map_of(voxels);
    EXPECT_EQ(m.voxel_count, unique.size());
    std::set<std::tuple<int, int, int>> covered;
    for (const VoxelBox& b : m.boxes)
      for (int z = 0; z < b.size.z(); ++z)
        for (int y = 0; y < b.size.y(); ++y)
          for (int x = 0; x < b.size.x(); ++x) {
            const Eigen::Vector3i v = b.lo + Eigen::Vector3i(x, y, z);
            EXPECT_TRUE(unique.count({v.x(), v.y(), v.z()})) << "box covers a free voxel";
            EXPECT_TRUE(covered.emplace(v.x(), v.y(), v.z()).second) << "voxel in two boxes";
          }
    EXPECT_EQ(covered.size(), unique.size());
    EXPECT_LT(m.boxes.size(), unique.size());
    std::cout << "[ voxels   ] seed " << seed << ": " << unique.size() << " voxels -> " << m.boxes.size()
              << " boxes, " << m.nodes.size() << " nodes\n";
  }
}

TEST(VoxelMap, ASolidBlockAndAFullSlabAreOneBoxEach) {
  std::vector<Eigen::Vector3i> voxels;
  for (int x = 0; x < 7; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 0; z < 3; ++z) voxels.emplace_back(x, y, z);  // block [0,7)x[0,5)x[0,3)
  for (int x = -20; x < 30; ++x)
    for (int y = -20; y < 30; ++y) voxels.emplace_back(x, y, 10);  // slab, one voxel thick
  const VoxelMap m = map_of(voxels);
  ASSERT_EQ(m.boxes.size(), 2u);
  EXPECT_EQ(m.voxel_count, 7u * 5 * 3 + 50 * 50);
  const Eigen::Vector3d lo = m.nodes[0].center - m.nodes[0].half, hi = m.nodes[0].center + m.nodes[0].half;
  EXPECT_NEAR((lo - kResolution * Eigen::Vector3d(-20, -20, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((hi - kResolution * Eigen::Vector3d(30, 30, 11)).norm(), 0.0, 1e-12);
}

TEST(VoxelMap, BadInputIsNamed) {
  VoxelMap m;
  EXPECT_NE(make_voxel_map({}, kResolution, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), m), "");
  EXPECT_NE(make_voxel_map({Eigen::Vector3i::Zero()}, 0.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), m),
            "");
  EXPECT_NE(make_voxel_map({Eigen::Vector3i(40000, 0, 0)}, kResolution, Eigen::Matrix3d::Identity(),
                           Eigen::Vector3d::Zero(), m),
            "");
}

TEST(VoxelDistance, EqualsBruteForceOverVoxelsApartAndOverBoxesAlways) {
  test::ShapeSampler s(7);
  int apart = 0, inside = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const std::vector<Eigen::Vector3i> voxels = test::random_voxels(seed);
    const VoxelMap m = map_of(voxels);
    for (int i = 0; i < 1500; ++i) {
      const Capsule c = random_capsule(s);
      const double d = distance_value(c, m);
      double over_boxes = INFINITY, over_voxels = INFINITY;
      for (const VoxelBox& b : m.boxes) {
        Box box;
        box.center = b.center;
        box.half_extents = b.half;
        over_boxes = std::min(over_boxes, distance_value(c, box));
      }
      for (const Eigen::Vector3i& v : voxels) over_voxels = std::min(over_voxels, distance_value(c, voxel_box(v)));
      ASSERT_EQ(d, over_boxes) << "pair " << i;  // the same boxes: the pruning never changes the answer
      EXPECT_EQ(d < 0.0, over_voxels < 0.0) << "pair " << i;
      if (d > 0.0) {
        EXPECT_NEAR(d, over_voxels, 1e-12) << "pair " << i;
        ++apart;
      } else {
        EXPECT_LE(d, over_voxels + 1e-12) << "merged boxes are at least as deep as any voxel";
        ++inside;
      }
      const DistanceResult r = distance(c, m);
      EXPECT_EQ(r.distance, d);
    }
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(inside, 300);
}

TEST(VoxelDistance, AgreesWithFclOctreeToAMicrometre) {
  test::ShapeSampler s(11);
  double worst = 0.0, worst_rebuilt = 0.0;
  int separated = 0, overlapping = 0;
  for (unsigned seed = 4; seed <= 6; ++seed) {
    const std::vector<Eigen::Vector3i> voxels = test::random_voxels(seed);
    const VoxelMap m = map_of(voxels);
    const FclOctree reference(voxels);
    for (int i = 0; i < 700; ++i) {
      const Capsule c = random_capsule(s);
      const double d = distance_value(c, m);
      if (std::abs(d) < kTouchBand) continue;
      EXPECT_EQ(reference.collide(c), d < 0.0) << "pair " << i << " distance " << d;
      EXPECT_EQ(fcl_collide(c, m), d < 0.0) << "pair " << i << " distance " << d;
      if (d < 0.0) {
        ++overlapping;
        continue;
      }
      ++separated;
      const double err = std::abs(d - reference.distance(c));
      worst = std::max(worst, err);
      EXPECT_LT(err, kFclTolerance) << "pair " << i << " ours " << d;
      // The backend's octree (rebuilt from the merged boxes) must agree too.
      worst_rebuilt = std::max(worst_rebuilt, std::abs(d - fcl_distance(c, m).distance));
    }
  }
  EXPECT_GT(separated, 1200);
  EXPECT_GT(overlapping, 100);
  EXPECT_LT(worst_rebuilt, kFclTolerance);
  std::cout << "[ fcl      ] occupancy: " << separated << " separated, " << overlapping
            << " overlapping, max |ours - fcl octree| = " << worst << " m (backend's octree " << worst_rebuilt
            << " m)\n";
}

TEST(VoxelDistance, WitnessesNormalAndPose) {
  test::ShapeSampler s(5);
  const std::vector<Eigen::Vector3i> voxels = test::random_voxels(2);
  const VoxelMap plain = map_of(voxels);
  const Eigen::Matrix3d r = s.rotation();
  const Eigen::Vector3d t(0.3, -1.2, 0.7);
  const VoxelMap posed = map_of(voxels, r, t);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Capsule c = random_capsule(s);
    const DistanceResult a = distance(c, plain);
    // The same capsule carried by the pose sees the posed map identically.
    Capsule moved = c;
    moved.a = r * c.a + t;
    moved.b = r * c.b + t;
    const DistanceResult b = distance(moved, posed);
    EXPECT_NEAR(a.distance, b.distance, 1e-12);
    // The witness on the map is on the surface of an occupied voxel (posed: after undoing the pose); nearest
    // points need not be unique on a grid (faces of neighbouring boxes tie), so they are not compared.
    auto on_voxel = [&](const Eigen::Vector3d& p) {
      for (const Eigen::Vector3i& v : voxels) {
        const Box vb = voxel_box(v);
        if (((p - vb.center).cwiseAbs() - vb.half_extents).maxCoeff() <= 1e-12) return true;
      }
      return false;
    };
    EXPECT_TRUE(on_voxel(a.point_b)) << "pair " << i;
    EXPECT_TRUE(on_voxel(r.transpose() * (b.point_b - t))) << "pair " << i;
    // Apart, the gap is the distance along the normal, and moving the capsule along the normal opens it at
    // unit rate.
    if (a.distance > 1e-3) {
      EXPECT_NEAR((a.point_a - a.point_b).norm(), a.distance, 1e-12);
      EXPECT_NEAR((b.point_a - b.point_b).norm(), b.distance, 1e-12);
      EXPECT_NEAR((a.point_a - a.point_b).normalized().dot(a.normal), 1.0, 1e-12);
      Capsule step = c;
      const double h = 1e-7;
      step.a += h * a.normal;
      step.b += h * a.normal;
      EXPECT_NEAR((distance_value(step, plain) - a.distance) / h, 1.0, 1e-4) << "pair " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

}  // namespace
}  // namespace knotspan
