// The exact distance routines on shapes built from the input bytes. Coordinates stay within a few metres (the
// planner's world) and are often snapped to a coarse grid or tied to the other shape, because coincident
// endpoints, parallel axes and zero lengths are where closed forms break and random doubles never hit them.
// Any violated property aborts, so libFuzzer keeps the input.
#include <fuzzer/FuzzedDataProvider.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "planner/geometry/distance.hpp"

namespace knotspan {
namespace {

constexpr double kRange = 4.0;          // metres, half-width of the coordinate range
constexpr double kSymmetryTol = 1e-12;  // metres, |d(a,b) - d(b,a)| for capsule pairs
constexpr double kBoundTol = 1e-10;     // metres, slack on the bounding-sphere lower bound

class ShapeReader {
 public:
  explicit ShapeReader(FuzzedDataProvider& in) : in_(in), snap_(in.ConsumeBool()) {}

  double coord() { return snapped(in_.ConsumeFloatingPointInRange<double>(-kRange, kRange)); }
  double length(double hi) { return snapped(in_.ConsumeFloatingPointInRange<double>(0.0, hi)); }
  Eigen::Vector3d point() {
    return vec([this] { return coord(); });
  }
  Eigen::Vector3d small_offset() {
    return vec([this] { return tiny(); });
  }
  double unit() { return in_.ConsumeFloatingPointInRange<double>(-1.0, 1.0); }
  int choice(int n) { return in_.ConsumeIntegralInRange<int>(0, n - 1); }
  double tiny() { return std::ldexp(unit(), -in_.ConsumeIntegralInRange<int>(10, 50)); }

  Capsule capsule() {
    Capsule c;
    c.a = point();
    c.b = choice(8) == 0 ? c.a : point();
    c.radius = length(0.5);
    return c;
  }

  // A second capsule related to `a` in one of the ways that stress the segment-segment solver.
  Capsule capsule_near(const Capsule& a) {
    Capsule b = capsule();
    const Eigen::Vector3d d = a.b - a.a;
    switch (choice(7)) {
      case 0:  // independent
        break;
      case 1:  // exactly parallel
        b.b = b.a + unit() * 2.0 * d;
        break;
      case 2:  // collinear
        b.a = a.a + unit() * d;
        b.b = a.a + unit() * d;
        break;
      case 3:  // shared endpoint
        b.a = choice(2) ? a.a : a.b;
        break;
      case 4:  // nearly parallel
        b.b = b.a + d + small_offset();
        break;
      case 5: {  // touching a's axis
        const double along = unit();
        b.a = a.a + along * d + small_offset();
        break;
      }
      case 6: {  // nearly collinear: crossing a at a tiny angle
        const double from = unit(), to = unit();
        b.a = a.a + from * d + small_offset();
        b.b = a.a + to * d + small_offset();
        break;
      }
    }
    return b;
  }

  Sphere sphere_near(const Capsule& a) {
    Sphere s{point(), length(0.5)};
    if (choice(3) == 0) s.center = a.a + unit() * (a.b - a.a);
    return s;
  }

  Box box() {
    Box b;
    b.center = point();
    const double w = unit();
    const Eigen::Vector3d v = vec([this] { return unit(); });
    const Eigen::Quaterniond q(w, v.x(), v.y(), v.z());
    if (choice(3) != 0 && q.norm() > 1e-3) b.rotation = q.normalized().toRotationMatrix();
    b.half_extents = Eigen::Vector3d(length(1.0), length(1.0), length(1.0));
    if (choice(4) == 0) b.half_extents[choice(3)] = 0.0;  // a plate
    return b;
  }

 private:
  // Components read in a fixed order (argument evaluation order is unspecified), so inputs replay exactly.
  template <typename F>
  static Eigen::Vector3d vec(F next) {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = next();
    return v;
  }

  // Eighths of a metre are exact in binary, so snapped shapes touch, overlap and align exactly.
  double snapped(double x) const { return snap_ ? std::round(x * 8.0) / 8.0 : x; }

  FuzzedDataProvider& in_;
  bool snap_;
};

[[noreturn]] void fail(const char* what, double got, double want) {
  std::fprintf(stderr, "fuzz_distance: %s: got %.17g, expected %.17g\n", what, got, want);
  std::abort();
}

void check_result(const char* what, const DistanceResult& r, double value_only) {
  if (!std::isfinite(r.distance)) fail(what, r.distance, 0.0);
  if (!r.point_a.allFinite() || !r.point_b.allFinite() || !r.normal.allFinite()) fail(what, NAN, 0.0);
  if (std::abs(r.normal.norm() - 1.0) > 1e-9) fail(what, r.normal.norm(), 1.0);
  // The hot-path variant must give the very same number, or gradients and verdicts would disagree.
  if (value_only != r.distance) fail(what, value_only, r.distance);
}

// Shapes inside disjoint bounding spheres cannot come closer than the spheres do.
void check_bound(const char* what, double d, const Eigen::Vector3d& c1, double r1, const Eigen::Vector3d& c2,
                 double r2) {
  const double gap = (c1 - c2).norm() - r1 - r2;
  if (gap > 0.0 && d < gap - kBoundTol) fail(what, d, gap);
}

void bound_of(const Capsule& c, Eigen::Vector3d* center, double* radius) {
  *center = 0.5 * (c.a + c.b);
  *radius = 0.5 * (c.b - c.a).norm() + c.radius;
}

}  // namespace
}  // namespace knotspan

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace knotspan;
  FuzzedDataProvider in(data, size);
  ShapeReader read(in);
  const Capsule a = read.capsule();
  const Capsule b = read.capsule_near(a);
  const Sphere s = read.sphere_near(a);
  const Box box = read.box();
  Eigen::Vector3d ca, cb;
  double ra, rb;
  bound_of(a, &ca, &ra);
  bound_of(b, &cb, &rb);

  const DistanceResult ab = distance(a, b);
  check_result("capsule-capsule", ab, distance_value(a, b));
  const DistanceResult ba = distance(b, a);
  check_result("capsule-capsule (swapped)", ba, distance_value(b, a));
  if (std::abs(ab.distance - ba.distance) > kSymmetryTol)
    fail("capsule-capsule symmetry", ba.distance, ab.distance);
  check_bound("capsule-capsule bound", ab.distance, ca, ra, cb, rb);

  const DistanceResult as = distance(a, s);
  check_result("capsule-sphere", as, distance_value(a, s));
  check_bound("capsule-sphere bound", as.distance, ca, ra, s.center, s.radius);
  // A sphere is a zero-length capsule; the two routines must agree on it.
  const double as_capsule = distance_value(a, Capsule{s.center, s.center, s.radius});
  if (std::abs(as_capsule - as.distance) > kSymmetryTol)
    fail("capsule-sphere vs capsule-capsule", as_capsule, as.distance);

  const DistanceResult ax = distance(a, box);
  check_result("capsule-box", ax, distance_value(a, box));
  check_bound("capsule-box bound", ax.distance, ca, ra, box.center, box.half_extents.norm());
  return 0;
}
