// Capsule- and sphere-mesh distances. Apart, the answer is the exact segment-triangle minimum over the
// triangles (closed form per triangle) minus the radius. Once the segment touches or enters the solid, the
// value is the swept-sphere convention used for cylinders (boxes use the least separating translation, which a
// non-convex mesh does not have in closed form): the smallest signed point-mesh distance
// along the segment, minus the radius, so it is negative, continuous through contact, and its normal points
// out of the mesh. That minimum is found by sampling the segment and then bisecting the slope of the signed
// distance (its gradient is the normal) around the best sample: exact to rounding for a convex mesh (the
// signed distance is then convex along the segment, as for cylinders); for a non-convex mesh it is the
// deepest point of the best sample's basin, at most |b - a| / (2 kSamples) shallower than the true one.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/mesh.hpp"

namespace knotspan {
namespace {

constexpr int kSamples = 32;
constexpr int kBisections = 56;  // 2^-56: below the spacing of doubles in [0.5, 1]

struct Closest {
  double d2 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d on_segment, on_mesh;
  int triangle = -1;
};

// Exact closest points of segment [p, q] and a triangle. If the segment pierces the triangle the distance
// is zero at the piercing point; otherwise the minimum lies on the boundary of one of the two, i.e. at an
// endpoint of the segment against the triangle or on an edge of the triangle against the segment.
void segment_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d* v, int f,
                      Closest& best) {
  const Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
  const double dp = n.dot(p - v[0]), dq = n.dot(q - v[0]);
  if ((dp <= 0.0 && dq >= 0.0) || (dp >= 0.0 && dq <= 0.0)) {
    if (dp != dq) {
      const Eigen::Vector3d x = p + dp / (dp - dq) * (q - p);
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) in = (v[(k + 1) % 3] - v[k]).cross(x - v[k]).dot(n) >= 0.0;
      if (in) {
        best = {0.0, x, x, f};
        return;
      }
    }
  }
  auto consider = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& t) {
    const double d2 = (s - t).squaredNorm();
    if (d2 < best.d2) best = {d2, s, t, f};
  };
  int feature;
  consider(p, closest_point_triangle(p, v[0], v[1], v[2], &feature));
  consider(q, closest_point_triangle(q, v[0], v[1], v[2], &feature));
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d &a = v[k], &b = v[(k + 1) % 3];
    const SegmentClosest c = closest_segment_segment(p, q, a, b);
    consider(p + c.s * (q - p), a + c.t * (b - a));
  }
}

// Each triangle's distance is bounded below by the gap between the two bounding spheres and by the
// segment's distance to the triangle's plane when it stays on one side of it; the triangle with the smallest
// bound goes first, and the rest are skipped once their bound reaches the best distance so far (on a box
// mesh this leaves about one triangle in four, the planner's hot path).
Closest segment_mesh(const Capsule& c, const Mesh& m) {
  const std::size_t n = m.triangles.size();
  std::array<double, 64> small;
  std::vector<double> large;
  double* bound = small.data();
  if (n > small.size()) {
    large.resize(n);
    bound = large.data();
  }
  const Eigen::Vector3d centre = 0.5 * (c.a + c.b);
  const double half = 0.5 * (c.b - c.a).norm();
  std::size_t first = 0;
  for (std::size_t f = 0; f < n; ++f) {
    const Eigen::Vector3d& normal = m.face_normals[f];
    const Eigen::Vector3d& v0 = m.vertices[m.triangles[f][0]];
    const double da = normal.dot(c.a - v0), db = normal.dot(c.b - v0);
    const double plane = (da > 0.0) == (db > 0.0) ? std::min(std::abs(da), std::abs(db)) : 0.0;
    const double sphere = (centre - m.triangle_centers[f]).norm() - m.triangle_radii[f] - half;
    bound[f] = std::max(plane, sphere);
    if (bound[f] < bound[first]) first = f;
  }
  Closest best;
  auto visit = [&](std::size_t f) {
    const auto& t = m.triangles[f];
    const Eigen::Vector3d v[3] = {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    segment_triangle(c.a, c.b, v, static_cast<int>(f), best);
  };
  visit(first);
  for (std::size_t f = 0; f < n; ++f)
    if (f != first && !(bound[f] > 0.0 && bound[f] * bound[f] >= best.d2)) visit(f);
  return best;
}

// Is the segment point nearest to the mesh outside? Its nearest mesh point is on_mesh (the pair is the
// global minimum), so the pseudo-normal of that point's feature on its triangle decides.
bool outside(const Closest& k, const Mesh& m) {
  const auto& t = m.triangles[k.triangle];
  int feature;
  closest_point_triangle(k.on_segment, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], &feature);
  const Eigen::Vector3d pseudo = feature == 0   ? m.face_normals[k.triangle]
                                 : feature <= 3 ? m.vertex_normals[t[feature - 1]]
                                                : m.edge_normals[k.triangle][feature - 4];
  return (k.on_segment - k.on_mesh).dot(pseudo) > 0.0;
}

// Parameter of the deepest segment point: the best of kSamples + 1 samples, then bisection on the sign of
// the slope n(p(t)) . (b - a) between its neighbours.
double deepest_parameter(const Capsule& c, const Mesh& m) {
  const Eigen::Vector3d d = c.b - c.a;
  if (!(d.squaredNorm() > 0.0)) return 0.0;
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSamples; ++i) {
    const double v = point_mesh_distance(c.a + (double(i) / kSamples) * d, m);
    if (v < best_value) best_value = v, best = i;
  }
  auto slope = [&](double t) {
    Eigen::Vector3d n;
    point_mesh_distance(c.a + t * d, m, nullptr, &n);
    return n.dot(d);
  };
  double lo = std::max(0, best - 1) / double(kSamples), hi = std::min(kSamples, best + 1) / double(kSamples);
  if (slope(lo) >= 0.0) return lo == 0.0 ? 0.0 : double(best) / kSamples;
  if (slope(hi) <= 0.0) return hi == 1.0 ? 1.0 : double(best) / kSamples;
  for (int k = 0; k < kBisections; ++k) {
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0.0 ? hi : lo) = mid;
  }
  const double t = 0.5 * (lo + hi);
  // Keep the sample if the bisection wandered off (non-convex kinks): never report a shallower point.
  return point_mesh_distance(c.a + t * d, m) <= best_value ? t : double(best) / kSamples;
}

}  // namespace

DistanceResult distance(const Capsule& a, const Mesh& b) {
  DistanceResult r;
  const Closest k = segment_mesh(a, b);
  if (k.d2 > 0.0 && outside(k, b)) {
    const double d = std::sqrt(k.d2);
    r.distance = d - a.radius;
    r.normal = (k.on_segment - k.on_mesh) / d;
    r.point_b = k.on_mesh;
    r.point_a = k.on_segment - a.radius * r.normal;
    return r;
  }
  const double t = deepest_parameter(a, b);
  const Eigen::Vector3d p = a.a + t * (a.b - a.a);
  r.distance = point_mesh_distance(p, b, &r.point_b, &r.normal) - a.radius;
  r.point_a = p - a.radius * r.normal;
  return r;
}

double distance_value(const Capsule& a, const Mesh& b) {
  return distance(a, b).distance;
}

}  // namespace knotspan
