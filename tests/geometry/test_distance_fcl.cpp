// Cross-check of the exact distances against FCL on random pairs.
//
// Reference solver: FCL 0.7 with GST_LIBCCD (surface-accurate nearest points for primitives). Capsule-
// capsule and capsule-sphere use FCL's closed-form routines (agreement ~1e-15); capsule-box goes through
// FCL's own GJK (GST_INDEP, distance_tolerance 1e-12), measured within ~1e-10 m. The bound checked is
// the required 1e-5 m; the printed maximum is what was actually reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/fcl_distance.hpp"
#include "random_shapes.hpp"

namespace knotspan {
namespace {

constexpr int kSeparatedPairs = 10000;
constexpr double kFclTolerance = 1e-5;  // metres
constexpr double kTouchBand = 1e-6;     // pairs this close to contact are ties for a collision test

struct AgreementStats {
  int separated = 0, overlapping = 0, skipped = 0;
  double max_error = 0.0;
};

// Samples pairs until kSeparatedPairs separated ones were compared against FCL's distance; every pair
// outside the touching band (overlapping ones included) must also agree with fcl::collide.
template <typename B, typename MakeB>
AgreementStats check_against_fcl(unsigned seed, MakeB make_b, const char* name) {
  test::ShapeSampler sampler(seed);
  AgreementStats st;
  int attempts = 0;
  while (st.separated < kSeparatedPairs) {
    EXPECT_LT(++attempts, 20 * kSeparatedPairs) << "sampler produces too few separated pairs";
    if (attempts >= 20 * kSeparatedPairs) break;
    const Capsule a = sampler.capsule(1.0);
    B b = make_b(sampler);
    if (sampler.chance(0.4)) sampler.place_near(a, &b, 0.5);
    const double d = distance_value(a, b);
    if (std::abs(d) < kTouchBand) {
      ++st.skipped;
      continue;
    }
    const bool collide = fcl_collide(a, b);
    EXPECT_EQ(collide, d < 0.0) << name << " pair " << attempts << " distance " << d;
    if (d < 0.0) {
      ++st.overlapping;
      continue;
    }
    const double ref = fcl_distance(a, b).distance;
    const double err = std::abs(d - ref);
    st.max_error = std::max(st.max_error, err);
    EXPECT_LT(err, kFclTolerance) << name << " pair " << attempts << " fast " << d << " fcl " << ref;
    ++st.separated;
  }
  std::cout << "[ fcl      ] " << name << ": " << st.separated << " separated, " << st.overlapping
            << " overlapping, " << st.skipped << " skipped, max |fast - fcl| = " << st.max_error << " m\n";
  ::testing::Test::RecordProperty("max_error", std::to_string(st.max_error));
  // Both sides of the collision test must really be exercised.
  EXPECT_GT(st.overlapping, kSeparatedPairs / 5) << name;
  return st;
}

TEST(FclAgreement, CapsuleCapsule) {
  check_against_fcl<Capsule>(
      11, [](test::ShapeSampler& s) { return s.capsule(1.0); }, "capsule-capsule");
}

TEST(FclAgreement, CapsuleSphere) {
  check_against_fcl<Sphere>(
      12, [](test::ShapeSampler& s) { return s.sphere(1.0); }, "capsule-sphere");
}

TEST(FclAgreement, CapsuleBox) {
  check_against_fcl<Box>(
      13, [](test::ShapeSampler& s) { return s.box(1.2); }, "capsule-box");
}

// Compare the gap vector point_a - point_b, which is unique for separated convex shapes even when the
// witnesses are not (parallel faces). GJK witnesses converge like the square root of its tolerance, so
// FCL's are only good to ~1e-6 m here; 1e-5 still catches any wrong witness.
TEST(FclAgreement, CapsuleBoxGapVector) {
  test::ShapeSampler sampler(14);
  int checked = 0;
  double max_err = 0.0;
  while (checked < 2000) {
    const Capsule a = sampler.capsule(1.0);
    const Box b = sampler.box(1.2);
    const DistanceResult r = distance(a, b);
    if (r.distance < 1e-3) continue;
    const DistanceResult ref = fcl_distance(a, b);
    const double err = ((r.point_a - r.point_b) - (ref.point_a - ref.point_b)).norm();
    max_err = std::max(max_err, err);
    EXPECT_LT(err, 1e-5) << "pair " << checked;
    ++checked;
  }
  std::cout << "[ fcl      ] capsule-box gap vector: max error " << max_err << " m\n";
}

// For a sphere against a capsule the swept-sphere depth is also the minimum translation distance, so
// FCL's EPA-based signed distance must match it (EPA tolerance ~1e-6 m).
TEST(FclAgreement, CapsuleSpherePenetrationDepth) {
  test::ShapeSampler sampler(15);
  int checked = 0;
  double max_err = 0.0;
  while (checked < 2000) {
    const Capsule a = sampler.capsule(1.0);
    Sphere b = sampler.sphere(1.0);
    sampler.place_near(a, &b, 0.3);
    const DistanceResult r = distance(a, b);
    if (r.distance > -1e-3) continue;
    const DistanceResult ref = fcl_distance(a, b);
    max_err = std::max(max_err, std::abs(r.distance - ref.distance));
    EXPECT_NEAR(r.distance, ref.distance, 1e-5) << "pair " << checked;
    EXPECT_GT(r.normal.dot(ref.normal), 0.999) << "pair " << checked;
    ++checked;
  }
  std::cout << "[ fcl      ] capsule-sphere penetration depth: max error " << max_err << " m\n";
}

}  // namespace
}  // namespace knotspan
