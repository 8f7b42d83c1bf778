// The capsule-box separation certificate against the exact distance: it must never claim a separation that
// is not there, and it must claim every separation of more than √3 × the grown margin (the grown box's
// corners reach that far, nothing beyond them).
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/separation_certificate.hpp"
#include "random_shapes.hpp"

namespace knotspan {
namespace {

// A random capsule and box, half of them placed near each other (touching and penetrating pairs are rare
// otherwise).
std::pair<Capsule, Box> random_pair(test::ShapeSampler& rng) {
  const Capsule c = rng.capsule(1.0);
  Box b = rng.box(1.0);
  if (rng.chance(0.5)) rng.place_near(c, &b, 0.6);
  return {c, b};
}

TEST(SeparationCertificate, CapsuleBoxCertificateIsSoundAndCatchesClearSeparations) {
  test::ShapeSampler rng(29);
  int certified = 0, far = 0;
  for (int i = 0; i < 200000; ++i) {
    const auto [c, b] = random_pair(rng);
    const double within = rng.chance(0.2) ? 0.0 : rng.uniform(0.0, 0.05);
    const double d = distance_value(c, b);
    const bool claim = capsule_box_farther_than(c, b, within);
    if (claim) {
      ++certified;
      ASSERT_GT(d, within) << "case " << i << ": certified beyond " << within << " at distance " << d;
    }
    // Segment distance beyond √3 (radius + within) is outside the grown box: certain separation.
    if (d + c.radius > std::sqrt(3.0) * (c.radius + within) + 1e-9) {
      ++far;
      ASSERT_TRUE(claim) << "case " << i << ": distance " << d << " not certified beyond " << within;
    }
  }
  EXPECT_GT(far, 20000);
  EXPECT_GT(certified, far);
}

TEST(SeparationCertificate, CapsuleBoxLowerBoundNeverExceedsTheDistance) {
  test::ShapeSampler rng(31);
  int finite = 0, tight = 0;
  for (int i = 0; i < 200000; ++i) {
    const auto [c, b] = random_pair(rng);
    const double d = distance_value(c, b);
    const double lb = capsule_box_lower_bound(c, b);
    ASSERT_LE(lb, d + 1e-12) << "case " << i;
    if (std::isfinite(lb)) {
      ++finite;
      tight += lb > 0.5 * d;
    } else {
      ASSERT_LT(lb, 0.0);
    }
  }
  EXPECT_GT(finite, 50000);
  EXPECT_GT(tight, finite / 2);  // a bound worth keeping: mostly within a factor two
}

TEST(SeparationCertificate, TouchingAndPenetratingCapsulesAreNeverCertified) {
  Box b;
  b.half_extents = Eigen::Vector3d(0.2, 0.1, 0.05);
  Capsule c{Eigen::Vector3d(-0.5, 0.0, 0.1), Eigen::Vector3d(0.5, 0.0, 0.1), 0.05};  // touches the top face
  EXPECT_FALSE(capsule_box_farther_than(c, b, 0.0));
  c.a.z() = c.b.z() = 0.0;  // through the box
  EXPECT_FALSE(capsule_box_farther_than(c, b, 0.0));
  c.a.z() = c.b.z() = 0.2;  // 0.1 above the top face
  EXPECT_TRUE(capsule_box_farther_than(c, b, 0.099));
  EXPECT_FALSE(capsule_box_farther_than(c, b, 0.1));
}

}  // namespace
}  // namespace knotspan
