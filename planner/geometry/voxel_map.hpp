#pragma once
// The occupied voxels of an occupancy map (an OctoMap, or a point cloud binned at a voxel size) as disjoint
// axis-aligned boxes in the map's own frame, with a bounding-volume hierarchy over them. Adjacent voxels are
// merged greedily into larger boxes first: a scanned table top is a few slabs rather than thousands of cubes,
// which the distance query, MuJoCo's collision check and the renderer all pay for per box. The union of the
// boxes is exactly the union of the voxels, so every distance from outside is unchanged by the merge.
// Plain data: no OctoMap or FCL types here (scene/occupancy_loader.hpp reads the files).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "planner/geometry/shapes.hpp"

namespace knotspan {

// Voxel index i spans [i, i + 1) * resolution along each axis of the map frame (OctoMap's grid: key - 2^15).
struct VoxelBox {
  Eigen::Vector3i lo = Eigen::Vector3i::Zero();    // first voxel index
  Eigen::Vector3i size = Eigen::Vector3i::Ones();  // voxels along each axis
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // map frame, metres
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

// A node of the hierarchy: the axis-aligned bounds of its boxes. A leaf (count > 0) holds boxes
// [first, first + count); an inner node's children are nodes[child] and nodes[child + 1].
struct VoxelNode {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  int first = 0, count = 0, child = -1;
};

struct FclOccupancyCache;  // FCL's octree of the same voxels for the reference backend (fcl_distance.cpp)

struct VoxelMap {
  double resolution = 0.0;                                  // voxel edge, metres
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // map frame -> world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // world = rotation * p + position
  std::size_t voxel_count = 0;
  std::vector<VoxelBox> boxes;   // in hierarchy order
  std::vector<VoxelNode> nodes;  // nodes[0] is the root
  Box bounds;                    // world frame, oriented like the map; holds every box
  std::shared_ptr<FclOccupancyCache> fcl;  // built on first use; shared by copies
};

// Builds the map from occupied voxel indices (duplicates allowed). Returns an empty string on success, else
// what is wrong (for the caller's InputError).
std::string make_voxel_map(std::vector<Eigen::Vector3i> voxels, double resolution,
                           const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position, VoxelMap& out);

}  // namespace knotspan
