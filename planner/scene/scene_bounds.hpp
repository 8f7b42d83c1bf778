#pragma once
// Upper bounds on a scene's size (docs/cli.md, "Bounds"), checked as its files are read and before what they
// hold is kept, far above the shipped scenes (at most 14 obstacles, 60 mesh triangles, a cloud of 61,383
// points in 19,708 voxels). What each bounds:
// - obstacles: the broad phase tests each against every robot shape at every sample.
// - mesh triangles, over all meshes of a scene: a shape near a mesh scans all its triangles (pruned by their
//   bounding spheres) at every sample, ~1.6 ms a sample at the bound (an evaluation stops at the deadline
//   part-way, but a plan near such a mesh needs many); loading costs ~0.8 kB a triangle at its peak
//   (assimp, the weld, the pseudo-normals), ~50 MB at the bound, and MuJoCo holds them once more.
// - mesh file bytes: assimp reads a file whole before its triangles can be counted; 64 MB holds the bound's
//   triangles even as ASCII STL (~250 bytes each).
// - point-cloud points, per file: the header's count, checked before the data is read; a point is 24 bytes
//   and one OctoMap insertion (~1 us), so ~100 MB and a few seconds at the bound.
// - occupied voxels, over all maps of a scene: the voxel map, its hierarchy and MuJoCo's merged boxes grow
//   with them (the FCL reference backend builds an octree of them too).
// - OctoMap file bytes: OctoMap reads a .bt whole before its voxels can be counted (a .bt stores ~2 bits a
//   node: the bound's voxels take a few MB).
#include <cstddef>
#include <cstdint>

namespace knotspan {

inline constexpr int kMaxObstacles = 256;
inline constexpr std::size_t kMaxMeshTriangles = std::size_t{1} << 16;
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{64} << 20;
inline constexpr long long kMaxCloudPoints = 1LL << 22;
inline constexpr std::size_t kMaxVoxels = std::size_t{1} << 22;
inline constexpr std::uintmax_t kMaxOccupancyFileBytes = std::uintmax_t{64} << 20;

}  // namespace knotspan
