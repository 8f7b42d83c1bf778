#pragma once
// Certificates and lower bounds that a shape is farther than a given distance from another, far cheaper
// than the distance itself: for queries that only need the exact value when it is small (the SQP's rows far
// inside their limits, see sqp/nlp.hpp's relax_far_rows). A certificate may fail to prove a true separation
// (then the caller measures); it never proves a false one.
#include "planner/geometry/shapes.hpp"

namespace knotspan {

// True only if the capsule's distance to the box is greater than `distance` (>= 0). The separating-axis
// test of the capsule's segment against the box grown by radius + distance along each of its axes (a box
// that holds every point within radius + distance of it), on the box's three face normals and the three
// crosses of the segment with them: ~40 flops against the exact distance's breakpoint search.
bool capsule_box_farther_than(const Capsule& c, const Box& b, double distance);

// A lower bound on the capsule's distance to the box: the distance from the segment's bounding box (in
// the box's frame) to the box, minus the radius; −infinity when the two boxes overlap (the capsule may then
// penetrate to any depth). The exact distance changes by at most the farthest move of an end of the
// segment, so a bound minus that move stays a bound (CoherentBroadPhase).
double capsule_box_lower_bound(const Capsule& c, const Box& b);

}  // namespace knotspan
