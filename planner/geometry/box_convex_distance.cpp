// Box-cylinder: no closed form and no finite set of features (the rims are circles), so the two convex
// shapes meet through their support functions. Apart: GJK (Gilbert-Johnson-Keerthi) on the Minkowski
// difference, with the closest point of each simplex found by trying every face of it (at most 15 tiny
// least-squares problems, robust and allocation-free), run to a relative gap of 1e-13. Penetrating: the
// depth is the minimum over unit directions n of the overlap of the two projections on n; the minimum
// translation direction is normal to a face of the Minkowski difference, i.e. a box face normal, the
// cylinder's axis, a direction normal to a box edge (edge against rim) or normal to the cylinder's axis
// (vertex against the mantle). Those are one point and four circles of directions, minimised by sampling
// each circle and a golden-section search around the best sample. Every direction's overlap is a true
// upper bound on the depth and is positive while the shapes intersect, so the value is negative, and it
// tends to 0 at contact along with the exact depth.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planner/geometry/box_features.hpp"
#include "planner/geometry/distance.hpp"

namespace knotspan {
namespace {

constexpr int kMaxIterations = 128;
constexpr double kRelativeGap = 1e-13;
constexpr int kCircleSamples = 72;  // 5 degrees: the face normals sit on the grid exactly
constexpr int kGoldenSteps = 48;

Eigen::Vector3d cylinder_support(const Cylinder& c, const Eigen::Vector3d& dir) {
  const double along = dir.dot(c.axis);
  const Eigen::Vector3d radial = dir - along * c.axis;
  const double rn = radial.norm();
  Eigen::Vector3d p = c.center + (along >= 0.0 ? c.half_length : -c.half_length) * c.axis;
  // Along the axis the whole cap supports dir; below this the radial part is rounding noise (not even
  // normal to the axis) and would put the point off the surface. The cap's centre is a support point.
  if (rn > 1e-12 * dir.norm()) p += (c.radius / rn) * radial;
  return p;
}

struct Vertex {
  Eigen::Vector3d w, a, b;  // w = a - b
};

// Closest point to the origin of the simplex's convex hull: the best over all its faces (subsets) whose
// affine projection of the origin has non-negative weights. Returns false when the origin is inside a full
// tetrahedron. Keeps only the vertices with positive weight.
bool closest_on_simplex(std::array<Vertex, 4>& s, int& n, std::array<double, 4>& weight, Eigen::Vector3d& v) {
  double best = std::numeric_limits<double>::infinity();
  int best_mask = 0;
  std::array<double, 4> best_w{};
  for (int mask = 1; mask < (1 << n); ++mask) {
    int idx[4], m = 0;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) idx[m++] = i;
    std::array<double, 4> w{};
    if (m == 4) {
      // The origin is inside the tetrahedron iff it is on the inner side of all four faces: signed volumes,
      // far more robust than barycentric weights of a nearly flat tetrahedron (which GJK builds as it
      // converges onto a face). A flat one is covered by its faces.
      const Eigen::Vector3d &y0 = s[0].w, &y1 = s[1].w, &y2 = s[2].w, &y3 = s[3].w;
      auto vol = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r,
                    const Eigen::Vector3d& t) { return (q - p).dot((r - p).cross(t - p)); };
      const double total = vol(y0, y1, y2, y3);
      const double size = std::max({(y1 - y0).norm(), (y2 - y0).norm(), (y3 - y0).norm()});
      if (!(std::abs(total) > 1e-9 * size * size * size)) continue;
      const Eigen::Vector3d o = Eigen::Vector3d::Zero();
      const double v0 = vol(o, y1, y2, y3), v1 = vol(y0, o, y2, y3), v2 = vol(y0, y1, o, y3),
                   v3 = vol(y0, y1, y2, o);
      if (v0 * total > 0.0 && v1 * total > 0.0 && v2 * total > 0.0 && v3 * total > 0.0) return false;
      continue;
    }
    if (m == 1) {
      w[0] = 1.0;
    } else {
      // Minimise |y0 + sum mu_i (y_i - y0)|^2 over mu (normal equations, at most 3 x 3).
      Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      const Eigen::Vector3d& y0 = s[idx[0]].w;
      double scale = 0.0;
      for (int i = 1; i < m; ++i) {
        const Eigen::Vector3d ei = s[idx[i]].w - y0;
        scale = std::max(scale, ei.squaredNorm());
        rhs[i - 1] = -ei.dot(y0);
        for (int j = 1; j < m; ++j) G(i - 1, j - 1) = ei.dot(s[idx[j]].w - y0);
      }
      const int k = m - 1;
      const double det = G.topLeftCorner(k, k).determinant();
      // A degenerate face (collinear or coplanar points) is covered by its sub-faces.
      if (!(std::abs(det) > 1e-24 * std::pow(scale, k))) continue;
      Eigen::Vector3d mu = Eigen::Vector3d::Zero();
      mu.head(k) = G.topLeftCorner(k, k).inverse() * rhs.head(k);
      double sum = 0.0;
      for (int i = 0; i < k; ++i) w[i + 1] = mu[i], sum += mu[i];
      w[0] = 1.0 - sum;
    }
    bool ok = true;
    for (int i = 0; i < m; ++i) ok = ok && w[i] >= 0.0;
    if (!ok) continue;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < m; ++i) p += w[i] * s[idx[i]].w;
    const double d2 = p.squaredNorm();
    if (d2 < best) {
      best = d2, best_mask = mask, best_w = w, v = p;
    }
  }
  std::array<Vertex, 4> kept;
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (best_mask & (1 << i)) kept[m] = s[i], weight[m] = best_w[m], ++m;
  s = kept;
  n = m;
  return true;
}

struct GjkResult {
  bool intersecting = false;
  double distance = 0.0;
  Eigen::Vector3d point_a, point_b;
};

GjkResult gjk(const Box& a, const Cylinder& b) {
  auto support = [&](const Eigen::Vector3d& d) {
    Vertex x;
    x.a = box_support(a, -d);
    x.b = cylinder_support(b, d);
    x.w = x.a - x.b;
    return x;
  };
  std::array<Vertex, 4> s;
  std::array<double, 4> weight{1.0, 0.0, 0.0, 0.0};
  int n = 1;
  s[0] = support(b.center - a.center);
  Eigen::Vector3d v = s[0].w;
  GjkResult r;
  const double scale = box_reach(a) + std::hypot(b.radius, b.half_length);
  for (int it = 0; it < kMaxIterations; ++it) {
    const double vv = v.squaredNorm();
    if (vv <= 1e-28 * scale * scale) {
      r.intersecting = true;
      return r;
    }
    const Vertex x = support(v);
    // v.w is a lower bound on |v| times the distance: stop once the gap to |v|^2 is rounding-sized.
    if (vv - v.dot(x.w) <= kRelativeGap * vv) break;
    bool repeat = false;
    for (int i = 0; i < n; ++i) repeat = repeat || (s[i].w - x.w).squaredNorm() <= 1e-30 * scale * scale;
    if (repeat) break;
    s[n++] = x;
    Eigen::Vector3d next;
    if (!closest_on_simplex(s, n, weight, next)) {
      r.intersecting = true;
      return r;
    }
    const bool progress = next.squaredNorm() < vv;
    v = next;
    if (!progress) break;  // v is as close as rounding allows
  }
  r.point_a = Eigen::Vector3d::Zero();
  r.point_b = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) r.point_a += weight[i] * s[i].a, r.point_b += weight[i] * s[i].b;
  r.distance = (r.point_a - r.point_b).norm();
  return r;
}

// Overlap of the two projections on the unit direction n, which points from the cylinder towards the box.
double overlap(const Box& a, const Cylinder& b, const Eigen::Vector3d& n) {
  const double ra = (a.rotation.transpose() * n).cwiseAbs().dot(a.half_extents);
  const double along = std::abs(n.dot(b.axis));
  const double rb = b.half_length * along + b.radius * std::sqrt(std::max(0.0, 1.0 - along * along));
  return ra + rb - n.dot(a.center - b.center);
}

DistanceResult penetrating(const Box& a, const Cylinder& b) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_n = b.axis;
  auto consider = [&](const Eigen::Vector3d& n) {
    const double o = overlap(a, b, n);
    if (o < best) best = o, best_n = n;
    return o;
  };
  consider(b.axis);
  consider(-b.axis);
  // Circles of directions normal to each box axis (starting on the other two axes, so the face normals are
  // samples) and normal to the cylinder's axis.
  Eigen::Vector3d helper = std::abs(b.axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d cu = b.axis.cross(helper).normalized();
  const std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 4> circles = {
      std::pair<Eigen::Vector3d, Eigen::Vector3d>{a.rotation.col(1), a.rotation.col(2)},
      {a.rotation.col(2), a.rotation.col(0)},
      {a.rotation.col(0), a.rotation.col(1)},
      {cu, b.axis.cross(cu)}};
  constexpr double kStep = 2.0 * M_PI / kCircleSamples;
  for (const auto& circle : circles) {
    // Named references, not a structured binding: C++17 lambdas cannot capture bindings (clang refuses).
    const Eigen::Vector3d& u = circle.first;
    const Eigen::Vector3d& w = circle.second;
    auto at = [&](double th) { return Eigen::Vector3d(std::cos(th) * u + std::sin(th) * w); };
    int k_best = 0;
    double o_best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kCircleSamples; ++k) {
      const double o = consider(at(k * kStep));
      if (o < o_best) o_best = o, k_best = k;
    }
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double lo = (k_best - 1) * kStep, hi = (k_best + 1) * kStep;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = consider(at(x1)), f2 = consider(at(x2));
    for (int i = 0; i < kGoldenSteps; ++i) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = consider(at(x1));
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = consider(at(x2));
      }
    }
  }
  const double depth = std::max(best, 0.0);
  const Eigen::Vector3d& n = best_n;
  DistanceResult r;
  r.distance = -depth;
  r.normal = n;
  // Witnesses as for box-box: the support point of whichever shape meets the axis at a single point, and
  // its translate by the depth onto the other's supporting plane (point_a - point_b = distance * normal).
  const Eigen::Vector3d local = a.rotation.transpose() * n;
  const bool box_flat = local.cwiseAbs().minCoeff() < 1e-9;  // a face or an edge of the box supports n
  const double along = std::abs(n.dot(b.axis));
  const bool cylinder_flat = along < 1e-9 || along > 1.0 - 1e-12;  // the mantle or a cap supports n
  if (box_flat && !cylinder_flat) {
    r.point_b = cylinder_support(b, n);
    r.point_a = r.point_b - depth * n;
  } else {
    r.point_a = box_support(a, -n);
    r.point_b = r.point_a + depth * n;
  }
  return r;
}

}  // namespace

DistanceResult distance(const Box& a, const Cylinder& b) {
  const GjkResult g = gjk(a, b);
  if (!g.intersecting && g.distance > 0.0) {
    DistanceResult r;
    r.distance = g.distance;
    r.point_a = g.point_a;
    r.point_b = g.point_b;
    r.normal = (g.point_a - g.point_b) / g.distance;
    return r;
  }
  return penetrating(a, b);
}

double distance_value(const Box& a, const Cylinder& b) {
  return distance(a, b).distance;
}

}  // namespace knotspan
