#pragma once
// FCL-backed reference for the exact queries in distance.hpp. Slow (allocates collision objects, runs
// GJK/EPA); meant for tests and debugging only, never the planning hot path. FCL stays out of this header
// so users do not inherit its include paths.
#include "planner/geometry/distance.hpp"
#include "planner/geometry/shapes.hpp"
#include "planner/geometry/voxel_map.hpp"

namespace knotspan {

// Distance as FCL computes it: exact positive distance for separated shapes, FCL's signed-distance
// estimate (negated penetration depth) for overlapping ones. Witness points in the world frame; normal
// from point_b toward point_a when they differ, else +z.
DistanceResult fcl_distance(const Capsule& a, const Capsule& b);
DistanceResult fcl_distance(const Capsule& a, const Sphere& b);
DistanceResult fcl_distance(const Capsule& a, const Box& b);
DistanceResult fcl_distance(const Capsule& a, const Cylinder& b);
// The mesh as a BVHModel<OBBRSSd> of its triangles (built per call): a surface, so only the separated
// distance is meaningful; FCL reports touching or crossing the surface as <= 0.
DistanceResult fcl_distance(const Capsule& a, const Mesh& b);
// The map's voxels as an fcl::OcTree (built from the voxels on first use, kept in the map's cache): exact
// when apart; FCL's octree query reports overlap as a value <= 0 without a depth.
DistanceResult fcl_distance(const Capsule& a, const VoxelMap& b);

// Box first (a robot's box shape): the same conventions.
DistanceResult fcl_distance(const Box& a, const Sphere& b);
DistanceResult fcl_distance(const Box& a, const Capsule& b);
DistanceResult fcl_distance(const Box& a, const Box& b);
DistanceResult fcl_distance(const Box& a, const Cylinder& b);
DistanceResult fcl_distance(const Box& a, const Mesh& b);
DistanceResult fcl_distance(const Box& a, const VoxelMap& b);

// fcl::collide: true when the shapes overlap (touching counts as FCL decides).
bool fcl_collide(const Capsule& a, const Capsule& b);
bool fcl_collide(const Capsule& a, const Sphere& b);
bool fcl_collide(const Capsule& a, const Box& b);
bool fcl_collide(const Capsule& a, const Cylinder& b);
bool fcl_collide(const Capsule& a, const Mesh& b);
bool fcl_collide(const Capsule& a, const VoxelMap& b);
bool fcl_collide(const Box& a, const Sphere& b);
bool fcl_collide(const Box& a, const Capsule& b);
bool fcl_collide(const Box& a, const Box& b);
bool fcl_collide(const Box& a, const Cylinder& b);
bool fcl_collide(const Box& a, const Mesh& b);
bool fcl_collide(const Box& a, const VoxelMap& b);

// An empty cache for VoxelMap::fcl (make_voxel_map).
std::shared_ptr<FclOccupancyCache> make_fcl_occupancy_cache();

}  // namespace knotspan
