// Voxel merging and the hierarchy over the merged boxes.
#include "planner/geometry/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <unordered_map>

#include "planner/geometry/fcl_distance.hpp"

namespace knotspan {
namespace {

constexpr int kIndexBits = 21;  // per axis in a packed key; OctoMap's own grid needs 16
constexpr std::int64_t kIndexOffset = std::int64_t{1} << (kIndexBits - 1);
constexpr int kLeafBoxes = 4;
constexpr int kGridHalf = 1 << 15;  // OctoMap's keys are 16 bits: indices in [-2^15, 2^15)

std::uint64_t pack(const Eigen::Vector3i& v) {
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k) key = (key << kIndexBits) | static_cast<std::uint64_t>(v[k] + kIndexOffset);
  return key;
}

// Greedy merge: visit the voxels in (z, y, x) order; from each one not yet taken grow a box along x while
// the next voxel is free to take, then along y while the whole next row is, then along z while the whole next
// layer is. Every voxel lands in exactly one box.
std::vector<VoxelBox> merge(const std::vector<Eigen::Vector3i>& voxels) {
  enum : char { kOccupied = 1, kTaken = 2 };
  std::unordered_map<std::uint64_t, char> state;
  state.reserve(voxels.size() * 2);
  for (const Eigen::Vector3i& v : voxels) state.emplace(pack(v), kOccupied);
  auto free_to_take = [&](const Eigen::Vector3i& v) {
    const auto it = state.find(pack(v));
    return it != state.end() && it->second == kOccupied;
  };
  std::vector<VoxelBox> boxes;
  for (const Eigen::Vector3i& v : voxels) {
    if (!free_to_take(v)) continue;
    Eigen::Vector3i n = Eigen::Vector3i::Ones();
    while (free_to_take(v + Eigen::Vector3i(n.x(), 0, 0))) ++n.x();
    auto row_free = [&](int y, int z) {
      for (int x = 0; x < n.x(); ++x)
        if (!free_to_take(v + Eigen::Vector3i(x, y, z))) return false;
      return true;
    };
    while (row_free(n.y(), 0)) ++n.y();
    auto layer_free = [&](int z) {
      for (int y = 0; y < n.y(); ++y)
        if (!row_free(y, z)) return false;
      return true;
    };
    while (layer_free(n.z())) ++n.z();
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) state[pack(v + Eigen::Vector3i(x, y, z))] = kTaken;
    VoxelBox b;
    b.lo = v;
    b.size = n;
    boxes.push_back(b);
  }
  return boxes;
}

void fit(VoxelNode& node, const std::vector<VoxelBox>& boxes, int first, int count) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = first; i < first + count; ++i) {
    lo = lo.cwiseMin(boxes[i].center - boxes[i].half);
    hi = hi.cwiseMax(boxes[i].center + boxes[i].half);
  }
  node.center = 0.5 * (lo + hi);
  node.half = 0.5 * (hi - lo);
}

// Median split along the longest extent of the box centres; leaves of up to kLeafBoxes boxes.
void build(std::vector<VoxelNode>& nodes, std::vector<VoxelBox>& boxes, int index, int first, int count) {
  fit(nodes[index], boxes, first, count);
  if (count <= kLeafBoxes) {
    nodes[index].first = first;
    nodes[index].count = count;
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = first; i < first + count; ++i) {
    lo = lo.cwiseMin(boxes[i].center);
    hi = hi.cwiseMax(boxes[i].center);
  }
  int axis;
  (hi - lo).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(boxes.begin() + first, boxes.begin() + first + half, boxes.begin() + first + count,
                   [axis](const VoxelBox& a, const VoxelBox& b) { return a.center[axis] < b.center[axis]; });
  const int child = static_cast<int>(nodes.size());
  nodes[index].child = child;
  nodes.emplace_back();
  nodes.emplace_back();
  build(nodes, boxes, child, first, half);
  build(nodes, boxes, child + 1, first + half, count - half);
}

}  // namespace

std::string make_voxel_map(std::vector<Eigen::Vector3i> voxels, double resolution,
                           const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position, VoxelMap& out) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) return "has a voxel size that is not positive";
  if (voxels.empty()) return "holds no occupied voxel";
  for (const Eigen::Vector3i& v : voxels)
    if ((v.array() < -kGridHalf).any() || (v.array() >= kGridHalf).any())
      return "has a voxel outside OctoMap's grid (+-2^15 voxels from the origin)";
  std::sort(voxels.begin(), voxels.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::make_tuple(a.z(), a.y(), a.x()) < std::make_tuple(b.z(), b.y(), b.x());
  });
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  out = VoxelMap{};
  out.resolution = resolution;
  out.rotation = rotation;
  out.position = position;
  out.voxel_count = voxels.size();
  out.boxes = merge(voxels);
  for (VoxelBox& b : out.boxes) {
    b.half = 0.5 * resolution * b.size.cast<double>();
    b.center = resolution * b.lo.cast<double>() + b.half;
  }
  out.nodes.reserve(2 * out.boxes.size() / kLeafBoxes + 2);
  out.nodes.emplace_back();
  build(out.nodes, out.boxes, 0, 0, static_cast<int>(out.boxes.size()));
  out.bounds.center = rotation * out.nodes[0].center + position;
  out.bounds.rotation = rotation;
  out.bounds.half_extents = out.nodes[0].half;
  out.fcl = make_fcl_occupancy_cache();
  return "";
}

}  // namespace knotspan
