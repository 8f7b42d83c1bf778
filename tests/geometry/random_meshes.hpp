#pragma once
// Closed test meshes for the mesh-distance tests: an icosahedron (convex) and the same with one corner
// pushed towards the centre (non-convex but star-shaped, so still a simple closed surface).
#include <Eigen/Geometry>
#include <vector>

#include "planner/geometry/mesh.hpp"
#include "random_shapes.hpp"

namespace knotspan::test {

// Icosahedron of edge length 2 (vertices are the cyclic permutations of (0, +-1, +-phi)); the faces are the
// vertex triples at mutual distance 2, wound counter-clockwise seen from outside.
inline void icosahedron(std::vector<Eigen::Vector3d>& v, std::vector<std::array<int, 3>>& t) {
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  v.clear();
  t.clear();
  for (double s1 : {-1.0, 1.0})
    for (double s2 : {-phi, phi}) {
      v.emplace_back(0.0, s1, s2);
      v.emplace_back(s1, s2, 0.0);
      v.emplace_back(s2, 0.0, s1);
    }
  auto edge = [&](int i, int j) { return std::abs((v[i] - v[j]).norm() - 2.0) < 1e-9; };
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j)
      for (int k = j + 1; k < 12; ++k)
        if (edge(i, j) && edge(j, k) && edge(i, k)) {
          const bool outward = (v[j] - v[i]).cross(v[k] - v[i]).dot(v[i]) > 0.0;
          t.push_back(outward ? std::array<int, 3>{i, j, k} : std::array<int, 3>{i, k, j});
        }
}

// A randomly scaled, rotated and placed icosahedron; dented: corner 0 pulled to 30 % of its radius.
inline Mesh random_icosahedron(ShapeSampler& s, double half_range, bool dented) {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> t;
  icosahedron(v, t);
  if (dented) v[0] *= 0.3;
  const Eigen::Vector3d scale(s.uniform(0.02, 0.3), s.uniform(0.02, 0.3), s.uniform(0.02, 0.3));
  Mesh m;
  make_mesh(v, t, scale, s.rotation(), s.point(half_range), m);
  return m;
}

}  // namespace knotspan::test
