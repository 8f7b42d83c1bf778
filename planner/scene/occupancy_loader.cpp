// OctoMap files and point clouds to voxel maps. A point cloud goes through an OctoMap too, so a cloud and the
// .bt written from it have the same voxels (OctoMap's grid and binning: key = floor(x / resolution) + 2^15).
#include "planner/scene/occupancy_loader.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "planner/scene/point_cloud_reader.hpp"
#include "planner/util/captured_output.hpp"
#include "planner/scene/scene_bounds.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"

namespace knotspan {
namespace {

constexpr int kTreeDepth = 16;  // OctoMap's fixed depth: 2^16 voxels along each axis

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

std::string voxel_map_from_octree(const octomap::OcTree& tree, const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& position, VoxelMap& out) {
  const double res = tree.getResolution();
  std::vector<Eigen::Vector3i> voxels;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;  // free and unknown space are not obstacles
    // A pruned leaf at depth d stands for 2^(16 - d) voxels along each axis, from its lower corner.
    const int n = 1 << (kTreeDepth - static_cast<int>(it.getDepth()));
    if (voxels.size() + static_cast<std::size_t>(n) * n * n > kMaxVoxels)
      return "has more than " + std::to_string(kMaxVoxels) +
             " occupied voxels, the largest supported (kMaxVoxels; coarsen it)";
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector3d corner =
        Eigen::Vector3d(c.x(), c.y(), c.z()) / res - Eigen::Vector3d::Constant(0.5 * n);
    const Eigen::Vector3i lo(static_cast<int>(std::lround(corner.x())),
                             static_cast<int>(std::lround(corner.y())),
                             static_cast<int>(std::lround(corner.z())));
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) voxels.push_back(lo + Eigen::Vector3i(x, y, z));
  }
  return make_voxel_map(std::move(voxels), res, rotation, position, out);
}

VoxelMap load_occupancy(const std::string& path, std::optional<double> voxel_size,
                        const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position,
                        const std::string& file, const std::string& field, const std::string& voxel_field) {
  auto fail = [&](const std::string& what) {
    throw_input_error(file, field, "occupancy map '" + path + "' " + what);
  };
  const std::string ext = lower_extension(path);
  if (ext != ".bt" && ext != ".ply" && ext != ".pcd") fail("has an unknown extension (.bt, .ply or .pcd)");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail("does not exist or is not a file");
  std::unique_ptr<octomap::OcTree> tree;
  if (ext == ".bt") {
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxOccupancyFileBytes)
      fail("is " + std::to_string(bytes) + " bytes, above the largest supported " +
           std::to_string(kMaxOccupancyFileBytes) + " (kMaxOccupancyFileBytes; OctoMap reads it whole)");
    if (voxel_size)
      throw_input_error(file, voxel_field, "must not be given for an OctoMap (.bt has its own resolution)");
    std::ifstream in(path, std::ios::binary);
    std::string first;
    std::getline(in, first);
    // OctoMap's own reader says why on stderr only: check the header line first for a clear message, and
    // catch what it prints to say it in ours.
    if (first.rfind("# Octomap OcTree binary file", 0) != 0)
      fail("is not an OctoMap binary tree (its first line is not '# Octomap OcTree binary file')");
    in.seekg(0);
    tree = std::make_unique<octomap::OcTree>(0.1);
    bool read = false;
    std::string said = capture_stderr([&] { read = tree->readBinary(in); });
    if (!read) {
      // Its lines: "Reading binary octree type OcTree", "ERROR: Tree size mismatch: ...".
      std::string why;
      for (std::size_t at = said.find("ERROR: "); at != std::string::npos; at = said.find("ERROR: ", at + 1))
        why += (why.empty() ? "" : "; ") + said.substr(at + 7, said.find('\n', at) - at - 7);
      fail("cannot be read as an OctoMap binary tree" + (why.empty() ? "" : " (OctoMap: " + why + ")"));
    }
    if (!(tree->getResolution() > 0.0)) fail("has a resolution that is not positive");
  } else {
    if (!voxel_size) throw_input_error(file, voxel_field, "is required for a point cloud (metres)");
    if (!(*voxel_size > 0.0) || !std::isfinite(*voxel_size))
      throw_input_error(file, voxel_field,
                        "must be a positive number of metres (got " + number_text(*voxel_size) + ")");
    const std::vector<Eigen::Vector3d> points = read_point_cloud(path, file, field);
    if (points.empty()) fail("holds no point");
    tree = std::make_unique<octomap::OcTree>(*voxel_size);
    for (std::size_t i = 0; i < points.size(); ++i) {
      octomap::OcTreeKey key;
      for (int k = 0; k < 3; ++k)
        if (!tree->coordToKeyChecked(points[i][k], key[k]))
          fail("has point " + std::to_string(i) + " outside OctoMap's grid (+-2^15 voxels from the origin)");
      tree->updateNode(key, true, true);
    }
    tree->updateInnerOccupancy();
  }
  VoxelMap map;
  const std::string problem = voxel_map_from_octree(*tree, rotation, position, map);
  if (!problem.empty()) fail(problem);
  return map;
}

}  // namespace knotspan
