#pragma once
// Occupancy maps for `type: occupancy` obstacles: an OctoMap binary tree (.bt, its own resolution) or a point
// cloud (.ply, .pcd) binned into an OctoMap at `voxel_size` (every voxel holding a point is occupied), then
// the occupied leaves as a VoxelMap. OctoMap stays out of this header.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "planner/geometry/voxel_map.hpp"

namespace octomap {
class OcTree;
}

namespace knotspan {

// voxel_size: the bin size for a point cloud (required); not given for a .bt, which has its own.
// world = rotation * p + position. Errors are InputErrors naming `file` (the scene) and `field` (where the
// path was given; `voxel_field` for the voxel size) plus the map's path.
VoxelMap load_occupancy(const std::string& path, std::optional<double> voxel_size, const Eigen::Matrix3d& rotation,
                        const Eigen::Vector3d& position, const std::string& file, const std::string& field,
                        const std::string& voxel_field);

// The occupied leaves of an OctoMap (a pruned leaf counts as all the voxels it covers). Returns an empty
// string on success, else what is wrong.
std::string voxel_map_from_octree(const octomap::OcTree& tree, const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& position, VoxelMap& out);

}  // namespace knotspan
