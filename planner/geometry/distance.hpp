#pragma once
// Exact signed distances between the collision primitives (closed form / exact segment methods, no sampling).
//
// Sign convention: distance > 0 when apart, < 0 when penetrating. For a capsule the shape is the segment
// swept by a ball, so every query reduces to "segment vs shape" minus the radius:
//   capsule-capsule: |closest points of the two segments| - r1 - r2
//   capsule-sphere:  |closest point of the segment to the centre| - r1 - r2
//   capsule-box:     the segment's distance to the box when apart, minus its least separating translation
//                    (separating axes: the box's face normals, the segment crossed with the box's edges)
//                    when it enters the box; minus r
//   capsule-cylinder: min over the segment of the point-cylinder signed distance, minus r
//   (cylinder_distance.cpp)
//   capsule-mesh: exact segment-triangle minimum when apart; min over the segment of the point-mesh signed
//   distance, minus r, once touching (mesh_distance.cpp)
//   capsule-occupancy map: min over the map's merged voxel boxes of capsule-box (voxel_distance.cpp)
// The capsule-box value is therefore the signed distance in the minimum-translation sense (a ball adds r to
// the support function in every direction, so the capsule's least separating translation is the
// segment's plus r): continuous across contact, and growing as the capsule goes deeper in any direction.
// The depth of the deepest point, used before, is flat for a segment that pierces a thin board (half the
// board wherever it pierces), and the SQP stalled there. Cylinders and meshes keep the deepest-point depth.
//
// A box can also be the first shape (a robot's box collision shape, box_distance.cpp and
// box_convex_distance.cpp):
//   box-sphere: signed point-box distance of the centre, minus the radius (closed form)
//   box-capsule: capsule-box with the roles swapped
//   box-box: apart, the minimum over the 24 edges of either box against the other box (segment-box, exact:
//   some closest pair of two convex polytopes has a point on an edge of one of them); penetrating, minus the
//   separating-axis depth over the 15 axes, which for two boxes is the exact minimum translation distance
//   box-cylinder: GJK apart; penetrating, minus the overlap along the best axis over the directions that can
//   carry the minimum translation (box face normals and the circles of directions normal to a box edge or
//   to the cylinder's axis, the cylinder's axis itself), minimised by sampling and golden-section search
//   box-mesh: the minimum of the box's edges against the mesh (capsule-mesh, zero radius) and the mesh's
//   edges against the box (segment-box): exact apart; penetrating, the deepest of those swept depths
//   box-occupancy map: min over the map's merged voxel boxes of box-box (voxel_distance.cpp)
// Every box-first result keeps the convention above: point_a on the box, normal moving the box away.
#include <Eigen/Core>

#include "planner/geometry/mesh.hpp"
#include "planner/geometry/shapes.hpp"
#include "planner/geometry/voxel_map.hpp"

namespace knotspan {

struct DistanceResult {
  double distance = 0.0;    // signed, metres
  Eigen::Vector3d point_a;  // witness on the surface of the first shape
  Eigen::Vector3d point_b;  // witness on the surface of the second shape
  Eigen::Vector3d normal;   // unit; moving shape a along +normal increases the distance (first-order)
};

// Closest points between segments [p0,p1] and [q0,q1]: parameters s, t in [0,1]. Robust for parallel and
// degenerate (zero-length) segments.
struct SegmentClosest {
  double s = 0.0, t = 0.0;
  double distance_squared = 0.0;
};
SegmentClosest closest_segment_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                       const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

DistanceResult distance(const Capsule& a, const Capsule& b);
DistanceResult distance(const Capsule& a, const Sphere& b);
DistanceResult distance(const Capsule& a, const Box& b);
DistanceResult distance(const Capsule& a, const Cylinder& b);
DistanceResult distance(const Capsule& a, const Mesh& b);  // mesh_distance.cpp
DistanceResult distance(const Capsule& a, const VoxelMap& b);  // voxel_distance.cpp

DistanceResult distance(const Box& a, const Sphere& b);
DistanceResult distance(const Box& a, const Capsule& b);
DistanceResult distance(const Box& a, const Box& b);
DistanceResult distance(const Box& a, const Cylinder& b);  // box_convex_distance.cpp
DistanceResult distance(const Box& a, const Mesh& b);
DistanceResult distance(const Box& a, const VoxelMap& b);  // voxel_distance.cpp

// Distance-only variants for the hot path (same values, no witnesses).
double distance_value(const Capsule& a, const Capsule& b);
double distance_value(const Capsule& a, const Sphere& b);
double distance_value(const Capsule& a, const Box& b);
double distance_value(const Capsule& a, const Cylinder& b);
double distance_value(const Capsule& a, const Mesh& b);
double distance_value(const Capsule& a, const VoxelMap& b);
double distance_value(const Box& a, const Sphere& b);
double distance_value(const Box& a, const Capsule& b);
double distance_value(const Box& a, const Box& b);
double distance_value(const Box& a, const Cylinder& b);
double distance_value(const Box& a, const Mesh& b);
double distance_value(const Box& a, const VoxelMap& b);

// The smallest sphere about the box's centre that holds it: the half diagonal.
inline double box_reach(const Box& b) { return b.half_extents.norm(); }

// Signed distance of a point to a solid cylinder (exact, closed form), with the nearest surface point and the
// outward unit normal there when wanted.
double point_cylinder_distance(const Eigen::Vector3d& p, const Cylinder& c,
                               Eigen::Vector3d* surface = nullptr, Eigen::Vector3d* normal = nullptr);

}  // namespace knotspan
