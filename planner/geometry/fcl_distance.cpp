#include "planner/geometry/fcl_distance.hpp"

#include "planner/geometry/mesh.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <mutex>
#include <octomap/OcTree.h>
#include <vector>

namespace knotspan {

// FCL's octree of a voxel map, made once per map (copies of the map share it) and then only read.
struct FclOccupancyCache {
  std::once_flag once;
  std::shared_ptr<fcl::OcTreed> tree;
};

std::shared_ptr<FclOccupancyCache> make_fcl_occupancy_cache() {
  return std::make_shared<FclOccupancyCache>();
}

namespace {

struct FclShape {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d pose = fcl::Transform3d::Identity();
};

// Any right-handed rotation whose third column is z (only the axis of a capsule matters).
Eigen::Matrix3d frame_with_z(const Eigen::Vector3d& z) {
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

// FCL's capsule is centred on its origin along local z. A zero-length capsule is handed over as a sphere
// because the direction (and thus the rotation) is undefined and GJK on a zero-height capsule is not
// something FCL promises to handle.
FclShape to_fcl(const Capsule& c) {
  FclShape s;
  const Eigen::Vector3d axis = c.b - c.a;
  const double length = axis.norm();
  s.pose.translation() = 0.5 * (c.a + c.b);
  if (length > 0.0) {
    s.geometry = std::make_shared<fcl::Capsuled>(c.radius, length);
    s.pose.linear() = frame_with_z(axis / length);
  } else {
    s.geometry = std::make_shared<fcl::Sphered>(c.radius);
  }
  return s;
}

FclShape to_fcl(const Sphere& sp) {
  FclShape s;
  s.geometry = std::make_shared<fcl::Sphered>(sp.radius);
  s.pose.translation() = sp.center;
  return s;
}

// fcl::Boxd takes full side lengths.
FclShape to_fcl(const Box& b) {
  FclShape s;
  s.geometry = std::make_shared<fcl::Boxd>(2.0 * b.half_extents);
  s.pose.linear() = b.rotation;
  s.pose.translation() = b.center;
  return s;
}

// fcl::Cylinderd is centred on its origin along local z and takes the full length.
FclShape to_fcl(const Cylinder& c) {
  FclShape s;
  s.geometry = std::make_shared<fcl::Cylinderd>(c.radius, 2.0 * c.half_length);
  s.pose.linear() = frame_with_z(c.axis.normalized());
  s.pose.translation() = c.center;
  return s;
}

// The triangles in world coordinates, so the pose is the identity.
FclShape to_fcl(const Mesh& m) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : m.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(m.vertices, triangles);
  model->endModel();
  FclShape s;
  s.geometry = model;
  return s;
}

// Every voxel of every box as an occupied OctoMap leaf at the map's resolution (voxel index i is OctoMap key
// i + 2^15), in the map frame; the pose places it. The octree is rebuilt from the merged boxes, so a
// reference distance also checks the merge.
FclShape to_fcl(const VoxelMap& m) {
  std::call_once(m.fcl->once, [&m] {
    auto tree = std::make_shared<octomap::OcTree>(m.resolution);
    constexpr int kKeyOffset = 1 << 15;
    for (const VoxelBox& b : m.boxes)
      for (int z = 0; z < b.size.z(); ++z)
        for (int y = 0; y < b.size.y(); ++y)
          for (int x = 0; x < b.size.x(); ++x) {
            const Eigen::Vector3i i = b.lo + Eigen::Vector3i(x, y, z);
            const auto key = [](int v) { return static_cast<octomap::key_type>(v + kKeyOffset); };
            tree->updateNode(octomap::OcTreeKey(key(i.x()), key(i.y()), key(i.z())), true, true);
          }
    tree->updateInnerOccupancy();
    m.fcl->tree = std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree));
  });
  FclShape s;
  s.geometry = m.fcl->tree;
  s.pose.linear() = m.rotation;
  s.pose.translation() = m.position;
  return s;
}

fcl::DistanceResultd fcl_query(const FclShape& a, const FclShape& b, bool signed_distance) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = signed_distance;
  if (signed_distance) {
    // Only libccd computes penetration with surface witnesses (DistanceRequest docs, "SD_1, NP").
    request.gjk_solver_type = fcl::GST_LIBCCD;
  } else {
    // The signed path would route even capsule-capsule and capsule-sphere through GJK; the plain path
    // uses FCL's closed forms for those. Capsule-box still needs GJK: measured against the exact
    // solution on random pairs, GST_INDEP at 1e-12 is within ~1e-10 m while GST_LIBCCD stalls near
    // 3e-8 m and is off by ~2e-3 m at the default tolerance of 1e-6.
    request.gjk_solver_type = fcl::GST_INDEP;
    request.distance_tolerance = 1e-12;
  }
  fcl::DistanceResultd result;
  fcl::distance(a.geometry.get(), a.pose, b.geometry.get(), b.pose, request, result);
  return result;
}

// A mesh is a surface to FCL, with no inside to be signed against, so it skips the signed retry.
DistanceResult run_distance(const FclShape& a, const FclShape& b, bool signed_retry = true) {
  fcl::DistanceResultd result = fcl_query(a, b, false);
  // Without the signed flag FCL reports overlap as an implementation-defined value <= 0.
  if (signed_retry && !(result.min_distance > 0.0)) result = fcl_query(a, b, true);
  DistanceResult out;
  out.distance = result.min_distance;
  out.point_a = result.nearest_points[0];
  out.point_b = result.nearest_points[1];
  const Eigen::Vector3d gap = out.point_a - out.point_b;
  const double n = gap.norm();
  out.normal = n > 0.0 ? Eigen::Vector3d(gap / n) : Eigen::Vector3d::UnitZ();
  // Overlapping witnesses lie inside the other shape, so the gap points from a into b.
  if (out.distance < 0.0) out.normal = -out.normal;
  return out;
}

bool run_collide(const FclShape& a, const FclShape& b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.geometry.get(), a.pose, b.geometry.get(), b.pose, request, result);
  return result.isCollision();
}

}  // namespace

DistanceResult fcl_distance(const Capsule& a, const Capsule& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}
DistanceResult fcl_distance(const Capsule& a, const Sphere& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}
DistanceResult fcl_distance(const Capsule& a, const Box& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}
DistanceResult fcl_distance(const Capsule& a, const Cylinder& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}

DistanceResult fcl_distance(const Capsule& a, const Mesh& b) {
  return run_distance(to_fcl(a), to_fcl(b), false);
}

DistanceResult fcl_distance(const Capsule& a, const VoxelMap& b) {
  return run_distance(to_fcl(a), to_fcl(b), false);
}

bool fcl_collide(const Capsule& a, const Capsule& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Capsule& a, const Sphere& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Capsule& a, const Box& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Capsule& a, const Cylinder& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Capsule& a, const Mesh& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Capsule& a, const VoxelMap& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}

DistanceResult fcl_distance(const Box& a, const Sphere& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}
DistanceResult fcl_distance(const Box& a, const Capsule& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}
// FCL's GJK on box primitives over-reports separated distances (measured: up to 1e-2 m on random box
// pairs, 3e-4 m with one box as triangles), so apart both boxes go in as their 12 triangles each (FCL's
// closed-form triangle-triangle distance); overlapping, the primitives give FCL's signed estimate.
DistanceResult fcl_distance(const Box& a, const Box& b) {
  const DistanceResult apart = run_distance(to_fcl(box_mesh(a)), to_fcl(box_mesh(b)), false);
  return apart.distance > 0.0 ? apart : run_distance(to_fcl(a), to_fcl(b));
}
DistanceResult fcl_distance(const Box& a, const Cylinder& b) {
  return run_distance(to_fcl(a), to_fcl(b));
}
// Both apart-only, with the box as triangles for the reason given for box-box. The octree still pairs each
// voxel with the triangles through GJK and was measured up to 2e-3 m over the exact value apart (the tests
// use FCL's triangle path per merged box instead).
DistanceResult fcl_distance(const Box& a, const Mesh& b) {
  return run_distance(to_fcl(box_mesh(a)), to_fcl(b), false);
}
DistanceResult fcl_distance(const Box& a, const VoxelMap& b) {
  return run_distance(to_fcl(box_mesh(a)), to_fcl(b), false);
}
bool fcl_collide(const Box& a, const Sphere& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Box& a, const Capsule& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Box& a, const Box& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Box& a, const Cylinder& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Box& a, const Mesh& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}
bool fcl_collide(const Box& a, const VoxelMap& b) {
  return run_collide(to_fcl(a), to_fcl(b));
}

}  // namespace knotspan
