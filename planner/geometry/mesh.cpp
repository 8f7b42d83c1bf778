// Mesh construction (closedness check, pseudo-normals, bounds) and the exact point-mesh signed distance.
#include "planner/geometry/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace knotspan {
namespace {

Eigen::Vector3d unit_or_zero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

double angle_between(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

std::string make_mesh(const std::vector<Eigen::Vector3d>& local_vertices,
                      const std::vector<std::array<int, 3>>& triangles, const Eigen::Vector3d& scale,
                      const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center, Mesh& m) {
  if (local_vertices.empty() || triangles.empty()) return "is empty (no triangles)";
  const int nv = static_cast<int>(local_vertices.size());
  for (const auto& t : triangles)
    for (int i : t)
      if (i < 0 || i >= nv) return "has a triangle index out of range";
  m = Mesh{};
  m.triangles = triangles;
  // A closed, consistently wound surface uses every directed edge once, and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = triangles[f][k], j = triangles[f][(k + 1) % 3];
      if (++directed[{i, j}] > 1)
        return "is not a closed, consistently oriented surface (an edge is used twice)";
    }
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first}))
      return "is not a closed surface (an edge has only one triangle)";

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<Eigen::Vector3d> scaled(nv);
  for (int i = 0; i < nv; ++i) {
    scaled[i] = scale.cwiseProduct(local_vertices[i]);
    lo = lo.cwiseMin(scaled[i]);
    hi = hi.cwiseMax(scaled[i]);
  }
  m.vertices.resize(nv);
  for (int i = 0; i < nv; ++i) m.vertices[i] = rotation * scaled[i] + center;
  // Negative scale factors and inside-out files both show as a negative enclosed volume: flip the winding so
  // the pseudo-normals point out.
  double volume6 = 0.0;
  for (const auto& t : m.triangles) volume6 += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  if (volume6 < 0.0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);

  const std::size_t nf = m.triangles.size();
  m.face_normals.resize(nf);
  m.edge_normals.resize(nf);
  m.triangle_centers.resize(nf);
  m.triangle_radii.resize(nf);
  m.vertex_normals.assign(nv, Eigen::Vector3d::Zero());
  std::map<std::pair<int, int>, Eigen::Vector3d> edge_sum;  // keyed by (low, high) vertex index
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& t = m.triangles[f];
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Eigen::Vector3d n = unit_or_zero((b - a).cross(c - a));
    m.face_normals[f] = n;
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
      // Eigen vectors default-construct uninitialised, so the first face sets the sum.
      const auto [it, first] = edge_sum.try_emplace({std::min(i, j), std::max(i, j)}, n);
      if (!first) it->second += n;
      m.vertex_normals[i] += angle_between(m.vertices[j] - m.vertices[i], m.vertices[l] - m.vertices[i]) * n;
    }
    m.triangle_centers[f] = (a + b + c) / 3.0;
    m.triangle_radii[f] = std::max({(a - m.triangle_centers[f]).norm(), (b - m.triangle_centers[f]).norm(),
                                    (c - m.triangle_centers[f]).norm()});
  }
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = m.triangles[f][k], j = m.triangles[f][(k + 1) % 3];
      m.edge_normals[f][k] = edge_sum[{std::min(i, j), std::max(i, j)}];
    }
  m.bounds.rotation = rotation;
  m.bounds.center = rotation * (0.5 * (lo + hi)) + center;
  m.bounds.half_extents = 0.5 * (hi - lo);
  return "";
}

Eigen::Vector3d closest_point_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c, int* feature) {
  // Voronoi regions of the corners, then of the edges, else the interior (barycentric coordinates).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return *feature = 1, a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return *feature = 2, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return *feature = 4, Eigen::Vector3d(a + d1 / (d1 - d3) * ab);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return *feature = 3, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return *feature = 6, Eigen::Vector3d(a + d2 / (d2 - d6) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return *feature = 5, Eigen::Vector3d(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  const double denom = va + vb + vc;
  if (!(denom > 0.0)) {  // zero-area triangle: only its edges are left, take the nearest
    const Eigen::Vector3d* corner[3] = {&a, &b, &c};
    Eigen::Vector3d best_point = a;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d &u = *corner[k], e = *corner[(k + 1) % 3] - u;
      const double s = e.squaredNorm() > 0.0 ? std::clamp((p - u).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
      const Eigen::Vector3d x = u + s * e;
      if ((p - x).squaredNorm() < best) best = (p - x).squaredNorm(), best_point = x, *feature = 4 + k;
    }
    return best_point;
  }
  *feature = 0;
  return a + (vb / denom) * ab + (vc / denom) * ac;
}

double point_mesh_distance(const Eigen::Vector3d& p, const Mesh& m, Eigen::Vector3d* surface,
                           Eigen::Vector3d* normal) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d q = Eigen::Vector3d::Zero(), pseudo = Eigen::Vector3d::UnitZ();
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    // Lower bounds on this triangle's distance: the gap to its bounding sphere and to its plane.
    const auto& t = m.triangles[f];
    const double gap = std::max((p - m.triangle_centers[f]).norm() - m.triangle_radii[f],
                                std::abs(m.face_normals[f].dot(p - m.vertices[t[0]])));
    if (gap > 0.0 && gap * gap >= best) continue;
    int feature;
    const Eigen::Vector3d x =
        closest_point_triangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], &feature);
    const double d2 = (p - x).squaredNorm();
    if (d2 < best) {
      best = d2;
      q = x;
      pseudo = feature == 0   ? m.face_normals[f]
               : feature <= 3 ? m.vertex_normals[t[feature - 1]]
                              : m.edge_normals[f][feature - 4];
    }
  }
  const double d = std::sqrt(best);
  const bool inside = (p - q).dot(pseudo) < 0.0;
  if (surface) *surface = q;
  if (normal) *normal = d > 0.0 ? Eigen::Vector3d((inside ? q - p : p - q) / d) : unit_or_zero(pseudo);
  return inside ? -d : d;
}

Mesh box_mesh(const Box& b) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
  // Two counter-clockwise triangles per face (seen from outside).
  const std::vector<std::array<int, 3>> t = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                             {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                             {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  Mesh m;
  make_mesh(v, t, b.half_extents, b.rotation, b.center, m);
  return m;
}

}  // namespace knotspan
