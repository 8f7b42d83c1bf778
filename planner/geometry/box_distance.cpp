// Distances with a box as the first shape (a robot's box collision shape): box-sphere in closed form,
// box-capsule by the capsule-box routine with the roles swapped, box-box and box-mesh by reduction to
// segment-box and segment-mesh (see distance.hpp for why those reductions are exact apart). Every result
// keeps distance.hpp's convention: point_a on the box, normal the direction that moves the box away.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planner/geometry/box_features.hpp"
#include "planner/geometry/distance.hpp"

namespace knotspan {
namespace {

// The same pair seen from the other shape: witnesses swap, the normal flips.
DistanceResult swapped(const DistanceResult& r) {
  DistanceResult out;
  out.distance = r.distance;
  out.point_a = r.point_b;
  out.point_b = r.point_a;
  out.normal = -r.normal;
  return out;
}

// Signed distance of a point (box frame) to the box, with the nearest surface point and the outward normal
// there (box frame). Inside: the nearest face.
double point_box_local(const Eigen::Vector3d& p, const Eigen::Vector3d& h, Eigen::Vector3d* on_box,
                       Eigen::Vector3d* outward) {
  const Eigen::Vector3d q = p.cwiseMax(-h).cwiseMin(h);
  const double outside = (p - q).norm();
  if (outside > 0.0) {
    *on_box = q;
    *outward = (p - q) / outside;
    return outside;
  }
  int k = 0;
  double m = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
    if (std::abs(p[i]) - h[i] > m) m = std::abs(p[i]) - h[i], k = i;
  const double sign = p[k] >= 0.0 ? 1.0 : -1.0;
  *on_box = p;
  (*on_box)[k] = sign * h[k];
  *outward = Eigen::Vector3d::Zero();
  (*outward)[k] = sign;
  return m;
}

// Penetrating boxes: the separating-axis test over the 3 + 3 face normals and the 9 edge-edge cross
// products. For two boxes the smallest overlap over these axes is the exact minimum translation distance
// (the faces of their Minkowski difference have exactly these normals), so it is continuous and 0 at
// contact. Witnesses: the support point of the box whose feature on that axis is a vertex, and its
// projection by the overlap along the normal onto the other box's face plane (for an edge-edge axis, the
// closest points of the two support edges) - so point_a - point_b = distance * normal, which is what makes
// the analytic gradient (n^T J_a(p_a) - n^T J_b(p_b)) right to first order.
DistanceResult penetrating_box_box(const Box& a, const Box& b) {
  const Eigen::Vector3d t = a.center - b.center;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_n = Eigen::Vector3d::UnitZ();
  int kind = 0, ia = 0, ib = 0;  // 0: face of a (ia), 1: face of b (ib), 2: edge ia of a x edge ib of b
  auto consider = [&](const Eigen::Vector3d& axis, int k, int i, int j) {
    const double len = axis.norm();
    // Nearly parallel edges: their cross product's direction is rounding noise, and the face axes already
    // cover that configuration.
    if (!(len > 1e-9)) return;
    const Eigen::Vector3d u = axis / len;
    const double ra = (a.rotation.transpose() * u).cwiseAbs().dot(a.half_extents);
    const double rb = (b.rotation.transpose() * u).cwiseAbs().dot(b.half_extents);
    const double c = u.dot(t);
    const double overlap = ra + rb - std::abs(c);
    if (overlap < best) {
      best = overlap;
      best_n = c >= 0.0 ? u : Eigen::Vector3d(-u);  // from b towards a
      kind = k, ia = i, ib = j;
    }
  };
  for (int i = 0; i < 3; ++i) consider(a.rotation.col(i), 0, i, 0);
  for (int j = 0; j < 3; ++j) consider(b.rotation.col(j), 1, 0, j);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) consider(a.rotation.col(i).cross(b.rotation.col(j)), 2, i, j);
  const double overlap = std::max(best, 0.0);
  const Eigen::Vector3d& n = best_n;
  DistanceResult r;
  r.distance = -overlap;
  r.normal = n;
  if (kind == 0) {  // a's face: b's deepest vertex along +n is the contact
    r.point_b = box_support(b, n);
    r.point_a = r.point_b - overlap * n;
  } else if (kind == 1) {  // b's face: a's deepest vertex along -n
    r.point_a = box_support(a, -n);
    r.point_b = r.point_a + overlap * n;
  } else {
    const Capsule ea = box_support_edge(a, -n, ia), eb = box_support_edge(b, n, ib);
    const SegmentClosest sc = closest_segment_segment(ea.a, ea.b, eb.a, eb.b);
    r.point_a = ea.a + sc.s * (ea.b - ea.a);
    r.point_b = r.point_a + overlap * n;
  }
  return r;
}

// The nearest of the 24 edge-vs-box distances; positive exactly when the boxes are apart (two intersecting
// polytopes always have an edge of one meeting the other).
DistanceResult edges_box_box(const Box& a, const Box& b, bool witness) {
  DistanceResult best;
  best.point_a = best.point_b = a.center;
  best.normal = Eigen::Vector3d::UnitZ();
  best.distance = std::numeric_limits<double>::infinity();
  const std::array<Capsule, 12> ea = box_edges(a), eb = box_edges(b);
  int which = -1;
  for (int k = 0; k < 24; ++k) {
    const double d = k < 12 ? distance_value(ea[k], b) : distance_value(eb[k - 12], a);
    if (d < best.distance) best.distance = d, which = k;
  }
  if (!witness || !(best.distance > 0.0)) return best;
  return which < 12 ? distance(ea[which], b) : swapped(distance(eb[which - 12], a));
}

}  // namespace

DistanceResult distance(const Box& a, const Sphere& b) {
  const Eigen::Vector3d p = a.rotation.transpose() * (b.center - a.center);
  Eigen::Vector3d on_box, outward;
  const double d = point_box_local(p, a.half_extents, &on_box, &outward);
  const Eigen::Vector3d n = a.rotation * outward;  // out of the box, towards the centre
  DistanceResult r;
  r.distance = d - b.radius;
  r.normal = -n;
  r.point_a = a.center + a.rotation * on_box;
  r.point_b = b.center - b.radius * n;
  return r;
}

double distance_value(const Box& a, const Sphere& b) {
  const Eigen::Vector3d p = (a.rotation.transpose() * (b.center - a.center)).cwiseAbs() - a.half_extents;
  const double outside = p.cwiseMax(0.0).norm();
  return (outside > 0.0 ? outside : p.maxCoeff()) - b.radius;
}

DistanceResult distance(const Box& a, const Capsule& b) {
  return swapped(distance(b, a));
}

double distance_value(const Box& a, const Capsule& b) {
  return distance_value(b, a);
}

DistanceResult distance(const Box& a, const Box& b) {
  const DistanceResult apart = edges_box_box(a, b, true);
  return apart.distance > 0.0 ? apart : penetrating_box_box(a, b);
}

double distance_value(const Box& a, const Box& b) {
  const double apart = edges_box_box(a, b, false).distance;
  return apart > 0.0 ? apart : penetrating_box_box(a, b).distance;
}

// Box-mesh: the box's 12 edges against the mesh (exact segment-triangle apart, the swept depth inside) and
// every mesh edge against the box (segment-box, signed). Reducing to these existing exact pieces rather than
// FCL's BVH keeps the signed value: FCL treats a mesh as a surface with no inside. Apart the minimum is
// exact (some closest pair has a point on an edge of the box or of the mesh); whenever the solids intersect
// some edge of one meets the other, so a term is <= 0, and each term is continuous, so the value is too.
// Mesh edges are pruned per triangle by its bounding sphere against the box's.
DistanceResult distance(const Box& a, const Mesh& b) {
  DistanceResult best;
  best.point_a = best.point_b = a.center;
  best.normal = Eigen::Vector3d::UnitZ();
  best.distance = std::numeric_limits<double>::infinity();
  for (const Capsule& e : box_edges(a)) {
    const DistanceResult r = distance(e, b);
    if (r.distance < best.distance) best = r;
  }
  const double reach = box_reach(a);
  for (std::size_t f = 0; f < b.triangles.size(); ++f) {
    const double gap = (b.triangle_centers[f] - a.center).norm() - b.triangle_radii[f] - reach;
    if (gap >= best.distance) continue;
    const auto& t = b.triangles[f];
    for (int k = 0; k < 3; ++k) {
      // Every edge of a closed mesh is shared by two triangles, once in each direction: take it once.
      if (t[k] > t[(k + 1) % 3]) continue;
      Capsule e;
      e.a = b.vertices[t[k]];
      e.b = b.vertices[t[(k + 1) % 3]];
      if (distance_value(e, a) >= best.distance) continue;
      best = swapped(distance(e, a));
    }
  }
  return best;
}

double distance_value(const Box& a, const Mesh& b) {
  return distance(a, b).distance;
}

}  // namespace knotspan
