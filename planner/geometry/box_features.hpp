#pragma once
// A box's vertices, edges and support points (the pieces the box-first distances are built from).
#include <array>

#include "planner/geometry/shapes.hpp"

namespace knotspan {

// The vertex farthest along `dir` (ties towards +).
inline Eigen::Vector3d box_support(const Box& b, const Eigen::Vector3d& dir) {
  Eigen::Vector3d p = b.center;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = b.rotation.col(k);
    p += (axis.dot(dir) >= 0.0 ? b.half_extents[k] : -b.half_extents[k]) * axis;
  }
  return p;
}

// The edge along axis `k` farthest along `dir` (a zero-radius capsule).
inline Capsule box_support_edge(const Box& b, const Eigen::Vector3d& dir, int k) {
  Eigen::Vector3d mid = b.center;
  for (int i = 0; i < 3; ++i) {
    if (i == k) continue;
    const Eigen::Vector3d axis = b.rotation.col(i);
    mid += (axis.dot(dir) >= 0.0 ? b.half_extents[i] : -b.half_extents[i]) * axis;
  }
  const Eigen::Vector3d half = b.half_extents[k] * b.rotation.col(k);
  Capsule e;
  e.a = mid - half;
  e.b = mid + half;
  return e;
}

// The 12 edges as zero-radius capsules: four along each axis.
inline std::array<Capsule, 12> box_edges(const Box& b) {
  std::array<Capsule, 12> out;
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const Eigen::Vector3d half = b.half_extents[k] * b.rotation.col(k);
    for (int si = -1; si <= 1; si += 2)
      for (int sj = -1; sj <= 1; sj += 2) {
        const Eigen::Vector3d mid = b.center + si * b.half_extents[i] * b.rotation.col(i) +
                                    sj * b.half_extents[j] * b.rotation.col(j);
        out[n].a = mid - half;
        out[n].b = mid + half;
        out[n].radius = 0.0;
        ++n;
      }
  }
  return out;
}

}  // namespace knotspan
