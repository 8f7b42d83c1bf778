#include "planner/geometry/distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace knotspan {
namespace {

// Below this gap the direction between witness points is rounding noise, so the normal falls back to a
// geometric choice. Metres; far below any clearance the planner cares about.
constexpr double kDirectionEps = 1e-12;

// Relative sin^2 of the angle under which two segments count as parallel. Below it, taking s = 0 is off by
// at most |d1| sin = 1e-14 |d1|; above it, the cross-product form of the interior parameter stays accurate.
constexpr double kParallelSin2 = 1e-28;

// min/max compile to branch-free minsd/maxsd; random configurations make branches here mispredict.
inline double clamp01(double x) {
  return std::min(std::max(x, 0.0), 1.0);
}

// Any unit vector perpendicular to v, chosen by v's smallest component so the cross product is well
// conditioned. Returns +z for v == 0 so callers always get a finite unit vector.
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& v) {
  const double n = v.norm();
  if (!(n > 0.0)) return Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u = v / n;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  if (std::abs(u.y()) < std::abs(u.x()) && std::abs(u.y()) <= std::abs(u.z())) {
    axis = Eigen::Vector3d::UnitY();
  } else if (std::abs(u.z()) < std::abs(u.x()) && std::abs(u.z()) < std::abs(u.y())) {
    axis = Eigen::Vector3d::UnitZ();
  }
  return u.cross(axis).normalized();
}

// Unit direction of `gap`; when the witnesses coincide, a deterministic vector perpendicular to both
// directions (the contact plane of two crossing segments), else perpendicular to whichever is non-zero.
Eigen::Vector3d contact_normal(const Eigen::Vector3d& gap, const Eigen::Vector3d& d1,
                               const Eigen::Vector3d& d2) {
  const double n = gap.norm();
  if (n > kDirectionEps) return gap / n;
  const Eigen::Vector3d c = d1.cross(d2);
  const double cn = c.norm();
  if (cn > kDirectionEps * std::max(1.0, d1.norm() * d2.norm())) return c / cn;
  return any_perpendicular(d1.squaredNorm() >= d2.squaredNorm() ? d1 : d2);
}

inline double point_segment_param(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& d) {
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) return 0.0;
  return clamp01((p - a).dot(d) / dd);
}

// ---- capsule-box core -------------------------------------------------------------------------------
// Everything is in the box frame: segment p(t) = p0 + t*d, t in [0,1], box [-h, h].

struct SegmentBoxCore {
  double t = 0.0;      // parameter of the closest (separated) or witness (penetrating) segment point
  double value = 0.0;  // distance of the segment to the box (> 0) or minus its least separating translation
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // penetrating only: direction of the least separating
                                                     // translation of the segment (box frame)
};

// Squared Euclidean distance of p(t) to the box. Branch-free: the hot path sees random configurations,
// where data-dependent branches mispredict about half the time.
inline double box_dist2_at(const Eigen::Vector3d& p0, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
                           double t) {
  double f = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max(std::abs(p0[k] + t * d[k]) - h[k], 0.0);
    f += e * e;
  }
  return f;
}

// Half the derivative of box_dist2_at with respect to t.
inline double box_dist2_slope(const Eigen::Vector3d& p0, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
                              double t) {
  double g = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double x = p0[k] + t * d[k];
    g += d[k] * (x - std::min(std::max(x, -h[k]), h[k]));
  }
  return g;
}

// Closed-form minimum of the squared distance on [lo, hi], a piece on which every coordinate stays on one
// side of its slab: the active ones contribute (p_k(t) - s_k)^2 with s_k the violated bound.
inline double min_on_piece(const Eigen::Vector3d& p0, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
                           double lo, double hi, double* t_out) {
  const double mid = 0.5 * (lo + hi);
  double qa = 0.0, qb = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double x = p0[k] + mid * d[k];
    const double s = std::min(std::max(x, -h[k]), h[k]);
    if (x == s) continue;
    qa += d[k] * d[k];
    qb += d[k] * (p0[k] - s);
  }
  // No active coordinate: the piece lies inside the box. Its midpoint is inside robustly, whereas the
  // breakpoints may round to just outside and hide the penetration.
  *t_out = qa > 0.0 ? std::min(hi, std::max(lo, -qb / qa)) : mid;
  // Re-evaluate with the full formula so a misclassified sliver can never report a too-small value.
  return box_dist2_at(p0, d, h, *t_out);
}

// Minimum of the squared distance along the segment. It is convex and piecewise quadratic between the
// parameters where a coordinate crosses a slab boundary, so only the piece where its slope changes sign
// needs the closed-form solve.
inline double min_box_dist2(const Eigen::Vector3d& p0, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
                            double* t_best) {
  double bp[8];
  int n = 0;
  bp[n++] = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) continue;
    const double inv = 1.0 / d[k];
    const double t1 = (h[k] - p0[k]) * inv;
    const double t2 = (-h[k] - p0[k]) * inv;
    if (t1 > 0.0 && t1 < 1.0) bp[n++] = t1;
    if (t2 > 0.0 && t2 < 1.0) bp[n++] = t2;
  }
  bp[n++] = 1.0;
  for (int i = 2; i < n - 1; ++i) {  // insertion sort of the interior ones: at most 6, no allocation
    const double v = bp[i];
    int j = i - 1;
    while (j >= 1 && bp[j] > v) {
      bp[j + 1] = bp[j];
      --j;
    }
    bp[j + 1] = v;
  }
  int i = 0;  // first piece whose upper end is not still descending
  while (i + 2 < n && box_dist2_slope(p0, d, h, bp[i + 1]) < 0.0) ++i;
  double best = min_on_piece(p0, d, h, bp[i], bp[i + 1], t_best);
  // A slope that rounds to >= 0 at a breakpoint where it is really ~0 stops the scan one piece early. At
  // the segment's entry into the box that would report a tiny positive distance for a penetrating
  // segment, so the next piece (the inside one in that case) is always solved too.
  if (i + 2 < n) {
    double t;
    const double f = min_on_piece(p0, d, h, bp[i + 1], bp[i + 2], &t);
    if (f < best) {
      best = f;
      *t_best = t;
    }
  }
  return best;
}

// Penetrating: minus the least translation that separates the segment from the box. For two convex
// polytopes that translation is along one of the separating-axis candidates, here the box's three face
// normals and the three crosses of the segment with the box's edge directions; along each, the overlap of
// the projections is the translation needed to leave on either side. Why not the depth of the deepest
// point: a segment that pierces a thin board keeps the same deepest depth (half the board) wherever it
// pierces, so that value is flat and its witness gradient promises progress the value never shows (random
// guesses stalled with a wrist capsule through a 6 cm shelf).
inline void segment_box_depth(const Eigen::Vector3d& p0, const Eigen::Vector3d& d, const Eigen::Vector3d& h,
                              bool witness, SegmentBoxCore& r) {
  double best = INFINITY;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  int kind = 0;
  auto consider = [&](const Eigen::Vector3d& a, int k) {
    const double rb = std::abs(a[0]) * h[0] + std::abs(a[1]) * h[1] + std::abs(a[2]) * h[2];
    const double s0 = p0.dot(a), s1 = s0 + d.dot(a);
    const double up = rb - std::min(s0, s1);  // translation along +a
    const double dn = std::max(s0, s1) + rb;  // along -a
    if (up < best) {
      best = up;
      axis = a;
      kind = k;
    }
    if (dn < best) {
      best = dn;
      axis = -a;
      kind = k;
    }
  };
  for (int k = 0; k < 3; ++k) consider(Eigen::Vector3d::Unit(k), k);
  const double dd = d.squaredNorm();
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d c = Eigen::Vector3d::Unit(k).cross(d);
    const double cc = c.squaredNorm();
    if (cc > 1e-20 * dd) consider(c / std::sqrt(cc), 3 + k);  // never for a point (dd = 0)
  }
  r.value = std::min(0.0, -best);
  r.axis = axis;
  if (!witness) return;
  if (kind < 3) {
    // The end that must travel the farthest (the middle when the segment lies parallel to the face).
    const double da = d.dot(axis);
    r.t = da > 0.0 ? 0.0 : (da < 0.0 ? 1.0 : 0.5);
  } else {
    // The segment's point nearest the box edge that supports the box in this direction.
    const int k = kind - 3;
    Eigen::Vector3d e0, e1;
    for (int i = 0; i < 3; ++i) e0[i] = e1[i] = axis[i] >= 0.0 ? h[i] : -h[i];
    e0[k] = -h[k];
    e1[k] = h[k];
    r.t = closest_segment_segment(p0, p0 + d, e0, e1).s;
  }
}

// The value never depends on `witness`, so distance() and distance_value() agree bit for bit.
inline SegmentBoxCore segment_box(const Capsule& c, const Box& box, bool witness, Eigen::Vector3d* p0_out,
                                  Eigen::Vector3d* d_out) {
  const Eigen::Vector3d p0 = box.rotation.transpose() * (c.a - box.center);
  const Eigen::Vector3d d = box.rotation.transpose() * (c.b - c.a);
  const Eigen::Vector3d& h = box.half_extents;
  *p0_out = p0;
  *d_out = d;
  SegmentBoxCore r;
  const double f = min_box_dist2(p0, d, h, &r.t);
  if (f > 0.0) {
    r.value = std::sqrt(f);
    return r;
  }
  segment_box_depth(p0, d, h, witness, r);
  return r;
}

inline double capsule_capsule_value(const SegmentClosest& sc, const Capsule& a, const Capsule& b) {
  return std::sqrt(sc.distance_squared) - a.radius - b.radius;
}

}  // namespace

SegmentClosest closest_segment_segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                       const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0;
  const Eigen::Vector3d d2 = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  SegmentClosest out;
  if (!(a > 0.0) && !(e > 0.0)) {
    out.s = out.t = 0.0;
  } else if (!(a > 0.0)) {
    out.s = 0.0;
    out.t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (!(e > 0.0)) {
      out.t = 0.0;
      out.s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      // a*e - b*b and b*f - c*e by Lagrange's identity: the dot-product form cancels for nearly parallel
      // segments, and near contact sqrt() turned that into ~1e-9 m of distance error (and asymmetry).
      const Eigen::Vector3d n = d1.cross(d2);
      const double denom = n.squaredNorm();
      const double numer = n.dot(d2.cross(r));
      // Parallel: every s gives the same distance up to the clamp, s = 0 is as good as any and the
      // t-clamp fix-up below finds the overlap.
      double s = denom > kParallelSin2 * a * e ? clamp01(numer / denom) : 0.0;
      double t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
      out.s = s;
      out.t = t;
    }
  }
  out.distance_squared = ((p0 + out.s * d1) - (q0 + out.t * d2)).squaredNorm();
  return out;
}

DistanceResult distance(const Capsule& a, const Capsule& b) {
  const SegmentClosest sc = closest_segment_segment(a.a, a.b, b.a, b.b);
  const Eigen::Vector3d ca = a.a + sc.s * (a.b - a.a);
  const Eigen::Vector3d cb = b.a + sc.t * (b.b - b.a);
  DistanceResult out;
  out.distance = capsule_capsule_value(sc, a, b);
  out.normal = contact_normal(ca - cb, a.b - a.a, b.b - b.a);
  out.point_a = ca - a.radius * out.normal;
  out.point_b = cb + b.radius * out.normal;
  return out;
}

DistanceResult distance(const Capsule& a, const Sphere& b) {
  const Eigen::Vector3d d = a.b - a.a;
  const Eigen::Vector3d ca = a.a + point_segment_param(b.center, a.a, d) * d;
  const Eigen::Vector3d gap = ca - b.center;
  DistanceResult out;
  out.distance = gap.norm() - a.radius - b.radius;
  out.normal = contact_normal(gap, d, Eigen::Vector3d::Zero());
  out.point_a = ca - a.radius * out.normal;
  out.point_b = b.center + b.radius * out.normal;
  return out;
}

DistanceResult distance(const Capsule& a, const Box& b) {
  Eigen::Vector3d p0, d;
  const SegmentBoxCore core = segment_box(a, b, true, &p0, &d);
  const Eigen::Vector3d q = p0 + core.t * d;  // box frame
  Eigen::Vector3d on_box, n_local;
  if (core.value > 0.0) {
    on_box = q.cwiseMax(-b.half_extents).cwiseMin(b.half_extents);
    n_local = (q - on_box) / core.value;
  } else {
    // Where the witness leaves the box (on its surface for a face or edge axis; clamped for rounding).
    on_box = (q - core.value * core.axis).cwiseMax(-b.half_extents).cwiseMin(b.half_extents);
    n_local = core.axis;
  }
  DistanceResult out;
  out.distance = core.value - a.radius;
  out.normal = b.rotation * n_local;
  out.point_b = b.center + b.rotation * on_box;
  out.point_a = b.center + b.rotation * q - a.radius * out.normal;
  return out;
}

double distance_value(const Capsule& a, const Capsule& b) {
  return capsule_capsule_value(closest_segment_segment(a.a, a.b, b.a, b.b), a, b);
}

double distance_value(const Capsule& a, const Sphere& b) {
  const Eigen::Vector3d d = a.b - a.a;
  const Eigen::Vector3d ca = a.a + point_segment_param(b.center, a.a, d) * d;
  return (ca - b.center).norm() - a.radius - b.radius;
}

double distance_value(const Capsule& a, const Box& b) {
  Eigen::Vector3d p0, d;
  return segment_box(a, b, false, &p0, &d).value - a.radius;
}

}  // namespace knotspan
