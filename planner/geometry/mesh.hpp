#pragma once
// A closed triangle mesh in the world frame (scale and pose applied when it is built), with what the signed
// distance needs precomputed: angle-weighted pseudo-normals of faces, edges and vertices (their sign test
// tells inside from outside at the nearest feature, Baerentzen & Aanaes 2005), per-triangle bounding spheres
// for pruning, and an oriented bounding box for the broad phase. Plain data: no FCL or assimp types here.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "planner/geometry/shapes.hpp"

namespace knotspan {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;      // world frame
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  // Derived by make_mesh:
  std::vector<Eigen::Vector3d> face_normals;                 // unit
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals;  // edge k runs from corner k to corner k+1
  std::vector<Eigen::Vector3d> vertex_normals;               // angle-weighted sums
  std::vector<Eigen::Vector3d> triangle_centers;
  std::vector<double> triangle_radii;
  Box bounds;  // holds every vertex; axes are the mesh's own (rotated) axes
};

// Builds a mesh from vertices in its own frame: world = rotation * (scale .* v) + center. Every directed
// edge must appear exactly once and its reverse once (a closed, consistently oriented surface); a mesh
// wound inside-out is flipped. Returns an empty string on success, else what is wrong (for the caller's
// InputError).
std::string make_mesh(const std::vector<Eigen::Vector3d>& local_vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& scale,
                      const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center, Mesh& out);

// Closest point of a triangle to p. feature: 0 the interior, 1..3 corner k-1, 4..6 edge k-4 (corner k-4 to
// k-3).
Eigen::Vector3d closest_point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& v0,
                                       const Eigen::Vector3d& v1, const Eigen::Vector3d& v2, int* feature);

// Signed distance of a point to the solid bounded by the mesh (exact: nearest triangle, sign by the
// pseudo-normal of its nearest feature), with the nearest surface point and the outward unit normal.
double point_mesh_distance(const Eigen::Vector3d& p, const Mesh& m, Eigen::Vector3d* surface = nullptr,
                           Eigen::Vector3d* normal = nullptr);

// A 12-triangle closed mesh of a box (tests and benchmarks).
Mesh box_mesh(const Box& b);

}  // namespace knotspan
