// Hand-made configurations whose distances are known in closed form.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "planner/geometry/distance.hpp"

namespace knotspan {
namespace {

constexpr double kExact = 1e-12;
using V = Eigen::Vector3d;

Capsule capsule(const V& a, const V& b, double r) {
  return Capsule{a, b, r};
}
Box axis_box(const V& half) {
  return Box{V::Zero(), Eigen::Matrix3d::Identity(), half};
}

void expect_unit(const V& n) {
  ASSERT_TRUE(n.allFinite());
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
}

// Witnesses must lie on the respective surfaces and be `distance` apart along the normal.
void expect_consistent(const DistanceResult& r) {
  expect_unit(r.normal);
  EXPECT_TRUE(r.point_a.allFinite());
  EXPECT_TRUE(r.point_b.allFinite());
  EXPECT_NEAR((r.point_a - r.point_b).dot(r.normal), r.distance, 1e-12);
}

TEST(SegmentSegment, ParallelOverlapping) {
  const V p0(0, 0, 0), p1(1, 0, 0), q0(0.5, 1, 0), q1(2, 1, 0);
  const SegmentClosest c = closest_segment_segment(p0, p1, q0, q1);
  EXPECT_NEAR(c.distance_squared, 1.0, kExact);
  const V pa = p0 + c.s * (p1 - p0), pb = q0 + c.t * (q1 - q0);
  EXPECT_NEAR((pa - pb).squaredNorm(), 1.0, kExact);
  EXPECT_GE(pa.x(), 0.5 - kExact);
  EXPECT_LE(pa.x(), 1.0 + kExact);
}

TEST(SegmentSegment, ParallelDisjointAndAntiparallel) {
  const V p0(0, 0, 0), p1(1, 0, 0);
  SegmentClosest c = closest_segment_segment(p0, p1, V(2, 1, 0), V(3, 1, 0));
  EXPECT_NEAR(c.distance_squared, 2.0, kExact);
  EXPECT_NEAR(c.s, 1.0, kExact);
  EXPECT_NEAR(c.t, 0.0, kExact);
  c = closest_segment_segment(p0, p1, V(3, 1, 0), V(2, 1, 0));
  EXPECT_NEAR(c.distance_squared, 2.0, kExact);
  EXPECT_NEAR(c.s, 1.0, kExact);
  EXPECT_NEAR(c.t, 1.0, kExact);
}

TEST(SegmentSegment, NearlyParallel) {
  // Angle ~1e-9 rad: the interior formula is ill-conditioned here; the answer must still be exact.
  const SegmentClosest c = closest_segment_segment(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(1, 1 + 1e-9, 0));
  EXPECT_NEAR(c.distance_squared, 1.0, kExact);
  EXPECT_NEAR(c.s, 0.0, 1e-9);
  EXPECT_NEAR(c.t, 0.0, 1e-9);
}

TEST(SegmentSegment, SkewAndIntersecting) {
  SegmentClosest c = closest_segment_segment(V(-1, 0, 0), V(1, 0, 0), V(0, -1, 2), V(0, 1, 2));
  EXPECT_NEAR(c.distance_squared, 4.0, kExact);
  EXPECT_NEAR(c.s, 0.5, kExact);
  EXPECT_NEAR(c.t, 0.5, kExact);
  c = closest_segment_segment(V(-1, -1, 0), V(1, 1, 0), V(-1, 1, 0), V(1, -1, 0));
  EXPECT_NEAR(c.distance_squared, 0.0, kExact);
  EXPECT_NEAR(c.s, 0.5, kExact);
  EXPECT_NEAR(c.t, 0.5, kExact);
  // Closest points at an end of one segment and the interior of the other.
  c = closest_segment_segment(V(0, 0, 0), V(1, 0, 0), V(3, -1, 1), V(3, 1, 1));
  EXPECT_NEAR(c.distance_squared, 5.0, kExact);
  EXPECT_NEAR(c.s, 1.0, kExact);
  EXPECT_NEAR(c.t, 0.5, kExact);
}

TEST(SegmentSegment, ZeroLength) {
  SegmentClosest c = closest_segment_segment(V(1, 2, 3), V(1, 2, 3), V(1, 2, 5), V(1, 2, 5));
  EXPECT_NEAR(c.distance_squared, 4.0, kExact);
  c = closest_segment_segment(V(0.25, 3, 0), V(0.25, 3, 0), V(0, 0, 0), V(1, 0, 0));
  EXPECT_NEAR(c.distance_squared, 9.0, kExact);
  EXPECT_NEAR(c.t, 0.25, kExact);
  c = closest_segment_segment(V(0, 0, 0), V(1, 0, 0), V(-2, 0, 1), V(-2, 0, 1));
  EXPECT_NEAR(c.distance_squared, 5.0, kExact);
  EXPECT_NEAR(c.s, 0.0, kExact);
}

TEST(CapsuleCapsule, ParallelTouching) {
  const Capsule a = capsule(V(0, 0, 0), V(1, 0, 0), 0.5);
  const Capsule b = capsule(V(0.5, 1, 0), V(3, 1, 0), 0.5);
  const DistanceResult r = distance(a, b);
  EXPECT_NEAR(r.distance, 0.0, kExact);
  EXPECT_NEAR((r.normal - V(0, -1, 0)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_a - r.point_b).norm(), 0.0, kExact);
  expect_consistent(r);
}

TEST(CapsuleCapsule, SkewSeparatedWitnesses) {
  const Capsule a = capsule(V(-1, 0, 0), V(1, 0, 0), 0.25);
  const Capsule b = capsule(V(0, -1, 2), V(0, 1, 2), 0.5);
  const DistanceResult r = distance(a, b);
  EXPECT_NEAR(r.distance, 1.25, kExact);
  EXPECT_NEAR((r.normal - V(0, 0, -1)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_a - V(0, 0, 0.25)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_b - V(0, 0, 1.5)).norm(), 0.0, kExact);
  expect_consistent(r);
}

TEST(CapsuleCapsule, CrossingSegmentsNormalPerpendicularToBoth) {
  const Capsule a = capsule(V(-1, -1, 0), V(1, 1, 0), 0.1);
  const Capsule b = capsule(V(-1, 1, 0), V(1, -1, 0), 0.2);
  const DistanceResult r = distance(a, b);
  EXPECT_NEAR(r.distance, -0.3, kExact);
  expect_unit(r.normal);
  EXPECT_NEAR(std::abs(r.normal.z()), 1.0, kExact);
  EXPECT_NEAR(distance_value(a, b), r.distance, 1e-15);
  expect_consistent(r);
}

TEST(CapsuleCapsule, CoincidentSegments) {
  const Capsule a = capsule(V(0, 0, 0), V(1, 2, 3), 0.1);
  const Capsule b = capsule(V(0, 0, 0), V(1, 2, 3), 0.3);
  const DistanceResult r = distance(a, b);
  EXPECT_NEAR(r.distance, -0.4, kExact);
  expect_unit(r.normal);
  EXPECT_NEAR(r.normal.dot(V(1, 2, 3)), 0.0, kExact);
  // Reversed direction: same overlap.
  EXPECT_NEAR(distance_value(a, capsule(V(1, 2, 3), V(0, 0, 0), 0.3)), -0.4, kExact);
  // Both zero-length and coincident: two concentric spheres.
  const DistanceResult z =
      distance(capsule(V(1, 1, 1), V(1, 1, 1), 0.1), capsule(V(1, 1, 1), V(1, 1, 1), 0.2));
  EXPECT_NEAR(z.distance, -0.3, kExact);
  expect_unit(z.normal);
}

TEST(CapsuleSphere, SeparatedAndCentreOnAxis) {
  const Capsule a = capsule(V(0, 0, 0), V(1, 0, 0), 0.25);
  DistanceResult r = distance(a, Sphere{V(0.5, 2, 0), 0.5});
  EXPECT_NEAR(r.distance, 1.25, kExact);
  EXPECT_NEAR((r.normal - V(0, -1, 0)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_a - V(0.5, 0.25, 0)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_b - V(0.5, 1.5, 0)).norm(), 0.0, kExact);
  expect_consistent(r);
  // Beyond the end cap.
  EXPECT_NEAR(distance_value(a, Sphere{V(4, 4, 0), 1.0}), 5.0 - 1.25, kExact);
  r = distance(a, Sphere{V(0.3, 0, 0), 0.5});
  EXPECT_NEAR(r.distance, -0.75, kExact);
  expect_unit(r.normal);
  EXPECT_NEAR(r.normal.x(), 0.0, kExact);
  // Touching.
  EXPECT_NEAR(distance_value(a, Sphere{V(0.5, 0, 1.0), 0.75}), 0.0, kExact);
}

TEST(CapsuleBox, SegmentAtCentre) {
  const Box box = axis_box(V(1, 2, 3));
  DistanceResult r = distance(capsule(V::Zero(), V::Zero(), 0.1), box);
  EXPECT_NEAR(r.distance, -1.1, kExact);
  EXPECT_NEAR(std::abs(r.normal.x()), 1.0, kExact);
  // A segment along the long axis that stays inside: deepest depth is still set by the x faces.
  r = distance(capsule(V(0, 0, -1), V(0, 0, 1), 0.1), box);
  EXPECT_NEAR(r.distance, -1.1, kExact);
  expect_consistent(r);
  // Shifted off-centre: x faces at 0.7 and 1.3, y faces at 1.5 -> depth 0.7.
  r = distance(capsule(V(0.3, 0.5, -1), V(0.3, 0.5, 1), 0.1), box);
  EXPECT_NEAR(r.distance, -0.8, kExact);
  EXPECT_NEAR((r.normal - V(1, 0, 0)).norm(), 0.0, kExact);
  EXPECT_NEAR(r.point_b.x(), 1.0, kExact);
}

TEST(CapsuleBox, SegmentCrossingFace) {
  const Box box = axis_box(V(1, 2, 3));
  DistanceResult r = distance(capsule(V(0, 0, 2.5), V(0, 0, 4), 0.2), box);
  EXPECT_NEAR(r.distance, -0.7, kExact);
  EXPECT_NEAR((r.normal - V(0, 0, 1)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_b - V(0, 0, 3)).norm(), 0.0, kExact);
  expect_consistent(r);
  // All the way through: the deepest points sit on the axis, depth 1 (x faces).
  r = distance(capsule(V(0, 0, -5), V(0, 0, 5), 0.2), box);
  EXPECT_NEAR(r.distance, -1.2, kExact);
  EXPECT_NEAR(std::abs(r.normal.x()), 1.0, kExact);
  // Oblique through the face z = 3: deepest point is the inner end (0.4, 0.2, 2.0), x face at 0.6.
  r = distance(capsule(V(0.4, 0.2, 2.0), V(0.8, 0.6, 3.5), 0.05), box);
  EXPECT_NEAR(r.distance, -0.6 - 0.05, kExact);
}

// The reason for the minimum-translation depth: a segment through a thin board. The deepest point's depth
// is half the board wherever it pierces (flat: no gradient leads out); the least translation shrinks as the
// segment moves towards an edge, and the witness normal says which way.
TEST(CapsuleBox, PiercingAThinBoardIsNotFlat) {
  const Box board = axis_box(V(1, 0.8, 0.03));
  double last = -INFINITY;
  for (double x : {0.3, 0.45, 0.6, 0.75, 0.9}) {
    // Long enough that pulling it out along itself (2.03) is never the least translation.
    const DistanceResult r = distance(capsule(V(x, 0.0, -2.0), V(x, 0.0, 2.0), 0.04), board);
    const double expected = -std::min(1.0 - x, 0.8) - 0.04;
    EXPECT_NEAR(r.distance, expected, kExact) << x;
    EXPECT_GT(r.distance, last) << x;
    last = r.distance;
    expect_consistent(r);
  }
  // Tilted through the board: it leaves sideways across the edge x = 1, z = -0.03, along the normal
  // (1, 0, -0.1)/√1.01 of the edge and the segment (x = 0.55 + 0.1 z), by (1.003 - 0.55)/√1.01; the face
  // normal x alone would need 0.5, the z faces 0.53.
  const DistanceResult r = distance(capsule(V(0.5, 0.0, -0.5), V(0.6, 0.0, 0.5), 0.04), board);
  EXPECT_NEAR(r.distance, -(1.003 - 0.55) / std::sqrt(1.01) - 0.04, kExact);
  EXPECT_NEAR((r.normal - V(1, 0, -0.1).normalized()).norm(), 0.0, kExact);
  expect_consistent(r);
}

TEST(CapsuleBox, SegmentCrossingEdge) {
  const Box box = axis_box(V(1, 1, 1));
  // Cuts the corner region near the edge x = y = 1 along the line x + y = 1.8: the least translation is
  // across the edge, along (1, 1, 0)/√2, by (2 - 1.8)/√2 (the face normals need 0.6).
  DistanceResult r = distance(capsule(V(0.4, 1.4, 0), V(1.4, 0.4, 0), 0.1), box);
  EXPECT_NEAR(r.distance, -0.2 / std::sqrt(2.0) - 0.1, kExact);
  EXPECT_NEAR((r.normal - V(1, 1, 0).normalized()).norm(), 0.0, kExact);
  EXPECT_NEAR((r.point_b - V(0.9, 0.9, 0) - V(0.1, 0.1, 0)).norm(), 0.0, kExact);
  expect_consistent(r);
  // Just outside the edge: line x + y = 2.2, closest box point is on the edge (1, 1, 0).
  r = distance(capsule(V(0.6, 1.6, 0), V(1.6, 0.6, 0), 0.1), box);
  EXPECT_NEAR(r.distance, std::sqrt(0.02) - 0.1, kExact);
  EXPECT_NEAR((r.point_b - V(1, 1, 0)).norm(), 0.0, kExact);
  EXPECT_NEAR((r.normal - V(1, 1, 0).normalized()).norm(), 0.0, kExact);
  expect_consistent(r);
  // Exactly through the edge: touching.
  EXPECT_NEAR(distance_value(capsule(V(0.5, 1.5, 0.3), V(1.5, 0.5, 0.3), 0.1), box), -0.1, kExact);
}

TEST(CapsuleBox, SegmentParallelToFaceAbove) {
  const Box box = axis_box(V(1, 2, 3));
  DistanceResult r = distance(capsule(V(-0.5, -1, 4), V(0.5, 1, 4), 0.25), box);
  EXPECT_NEAR(r.distance, 0.75, kExact);
  EXPECT_NEAR((r.normal - V(0, 0, 1)).norm(), 0.0, kExact);
  expect_consistent(r);
  // Overhanging both ends of the face.
  EXPECT_NEAR(distance_value(capsule(V(-3, 0, 4), V(3, 0, 4), 0.25), box), 0.75, kExact);
  // Beyond the edge x = 1, z = 3.
  EXPECT_NEAR(distance_value(capsule(V(2, -5, 4), V(2, 5, 4), 0.25), box), std::sqrt(2.0) - 0.25, kExact);
  // Touching at exactly the radius, and lying on the face.
  EXPECT_NEAR(distance_value(capsule(V(-0.5, 0, 3.25), V(0.5, 0, 3.25), 0.25), box), 0.0, kExact);
  r = distance(capsule(V(1, -5, 0), V(1, 5, 0), 0.25), box);
  EXPECT_NEAR(r.distance, -0.25, kExact);
  EXPECT_NEAR((r.normal - V(1, 0, 0)).norm(), 0.0, kExact);
}

TEST(CapsuleBox, RotatedBoxMatchesAxisAligned) {
  // Same configuration as the edge case above, expressed after a rigid motion of the whole scene.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, V(1, 2, -0.5).normalized()).toRotationMatrix();
  const V shift(0.3, -2, 5);
  const Box box{shift, rot, V(1, 1, 1)};
  const Capsule c = capsule(shift + rot * V(0.6, 1.6, 0), shift + rot * V(1.6, 0.6, 0), 0.1);
  const DistanceResult r = distance(c, box);
  EXPECT_NEAR(r.distance, std::sqrt(0.02) - 0.1, kExact);
  EXPECT_NEAR((r.point_b - (shift + rot * V(1, 1, 0))).norm(), 0.0, kExact);
  EXPECT_NEAR((r.normal - rot * V(1, 1, 0).normalized()).norm(), 0.0, kExact);
  expect_consistent(r);
}

TEST(CapsuleBox, ZeroLengthCapsuleEqualsSphereBox) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(-1.1, V(0.2, 1, 0.4).normalized()).toRotationMatrix();
  const Box box{V(1, 1, 1), rot, V(1, 2, 3)};
  const V local(2, 3, 4);  // closest box point is the corner (1, 2, 3)
  const V p = box.center + rot * local;
  const DistanceResult r = distance(capsule(p, p, 0.2), box);
  EXPECT_NEAR(r.distance, std::sqrt(3.0) - 0.2, kExact);
  EXPECT_NEAR((r.point_b - (box.center + rot * V(1, 2, 3))).norm(), 0.0, kExact);
  expect_consistent(r);
  // Point over a face.
  const V q = box.center + rot * V(0.5, -2.5, 1);
  EXPECT_NEAR(distance_value(capsule(q, q, 0.2), box), 0.5 - 0.2, kExact);
}

TEST(CapsuleBox, ZeroSizeBoxEqualsCapsulePoint) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.4, V(1, 1, 1).normalized()).toRotationMatrix();
  const V centre(0.5, -0.2, 0.1);
  const Box point_box{centre, rot, V::Zero()};
  const Capsule cases[] = {
      capsule(V(-1, 0, 0), V(1, 0.5, 0.3), 0.1),           // closest in the interior of the segment
      capsule(V(1, 1, 1), V(2, 2, 3), 0.2),                // closest at an end
      capsule(V(0.5, -1, 0.1), V(0.5, 1, 0.1), 0.3),       // passes exactly through the point
      capsule(V(0.5, -0.2, 0.1), V(0.5, -0.2, 0.1), 0.3),  // zero length on the point
  };
  for (const Capsule& c : cases) {
    const DistanceResult r = distance(c, point_box);
    EXPECT_NEAR(r.distance, distance(c, Sphere{centre, 0.0}).distance, kExact);
    EXPECT_NEAR(distance_value(c, point_box), r.distance, 1e-15);
    EXPECT_NEAR((r.point_b - centre).norm(), 0.0, kExact);
    expect_unit(r.normal);
  }
  EXPECT_NEAR(distance_value(cases[2], point_box), -0.3, kExact);
}

TEST(CapsuleBox, FlatBoxAndDegenerateEverything) {
  // A box flat in z (a rectangle) against a segment piercing it: it leaves fastest sideways, across the
  // nearer edge x = 1.
  const Box plate = axis_box(V(1, 1, 0));
  DistanceResult r = distance(capsule(V(0.2, 0.1, -1), V(0.2, 0.1, 1), 0.05), plate);
  EXPECT_NEAR(r.distance, -0.8 - 0.05, kExact);
  EXPECT_NEAR((r.normal - V(1, 0, 0)).norm(), 0.0, kExact);
  expect_unit(r.normal);
  r = distance(capsule(V(0.2, 0.1, 0.5), V(0.2, 0.1, 1), 0.05), plate);
  EXPECT_NEAR(r.distance, 0.45, kExact);
  // Everything zero: a point on a point.
  r = distance(capsule(V::Zero(), V::Zero(), 0.0), axis_box(V::Zero()));
  EXPECT_EQ(r.distance, 0.0);
  expect_unit(r.normal);
  EXPECT_TRUE(r.point_a.allFinite() && r.point_b.allFinite());
}

}  // namespace
}  // namespace knotspan
