// Capsule- and box-occupancy distances: the minimum over the map's boxes of the exact capsule-box (box-box)
// value (distance.cpp, box_distance.cpp),
// found by branch and bound over the hierarchy. A node's bound is the same capsule-box value against the
// node's own bounds: apart, the distance to a set never exceeds that to a subset; penetrating, the value is
// minus the least separating translation, and a translation that clears a set clears every subset, so the
// bound holds apart and penetrating alike, and a node whose bound is not below the best box so far holds
// nothing nearer. Depth first, nearer child first, so a tight best is found after one descent.
//
// Apart, the minimum over the disjoint boxes is the exact distance to the occupied space. Penetrating, it is
// the deepest of the per-box least separating translations, i.e. exactly the value the same boxes would give
// as box obstacles: negative, continuous through contact, with that box's exit direction, which points out
// of it. Where two merged boxes meet inside the occupied space (a seam) that face is not on the surface
// and the depth there is shallower than the true one; the sign is still right, and the planner's guesses
// and iterates stay outside in practice (scenes/README.md).
#include <array>
#include <limits>

#include "planner/geometry/distance.hpp"
#include "planner/geometry/voxel_map.hpp"

namespace knotspan {
namespace {

// Depth first holds at most one pending sibling per level, and the median split halves every node, so an
// int-indexed tree (depth <= 31) needs at most 32 entries.
constexpr int kMaxStack = 64;

template <typename Shape>
inline double aligned_value(const Shape& local, const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  Box b;
  b.center = center;
  b.half_extents = half;
  return distance_value(local, b);
}

// Where a shape lies: within `reach` of its centre.
inline Eigen::Vector3d shape_centre(const Capsule& c) { return 0.5 * (c.a + c.b); }
inline double shape_reach(const Capsule& c) { return 0.5 * (c.b - c.a).norm() + c.radius; }
inline Eigen::Vector3d shape_centre(const Box& b) { return b.center; }
inline double shape_reach(const Box& b) { return box_reach(b); }

// The capsule within `reach` of its centre: distance from the centre to the box minus the reach is a lower
// bound on the exact value at a tenth of its cost, tried first everywhere.
struct Reach {
  Eigen::Vector3d centre;
  double reach;
  double bound(const Eigen::Vector3d& center, const Eigen::Vector3d& half) const {
    return ((centre - center).cwiseAbs() - half).cwiseMax(0.0).norm() - reach;
  }
};

struct NearestBox {
  double value = std::numeric_limits<double>::infinity();
  int box = -1;
};

// Also for a box shape: its value against a node is box-box, which likewise never exceeds the value against
// a subset (apart the distance shrinks, penetrating the minimum translation distance grows).
template <typename Shape>
NearestBox nearest_box(const Shape& local, const VoxelMap& m) {
  NearestBox best;
  if (m.nodes.empty()) return best;
  struct Entry {
    int node;
    double bound;
  };
  std::array<Entry, kMaxStack> stack;
  int top = 0;
  const Reach quick{shape_centre(local), shape_reach(local)};
  // The exact node bound, or +inf once the quick one shows the node cannot beat the best.
  auto bound = [&](const VoxelNode& n) {
    return quick.bound(n.center, n.half) >= best.value ? std::numeric_limits<double>::infinity()
                                                       : aligned_value(local, n.center, n.half);
  };
  stack[top++] = {0, aligned_value(local, m.nodes[0].center, m.nodes[0].half)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.bound >= best.value) continue;
    const VoxelNode& n = m.nodes[e.node];
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        if (quick.bound(m.boxes[i].center, m.boxes[i].half) >= best.value) continue;
        const double d = aligned_value(local, m.boxes[i].center, m.boxes[i].half);
        if (d < best.value) best = {d, i};
      }
      continue;
    }
    const VoxelNode &l = m.nodes[n.child], &r = m.nodes[n.child + 1];
    Entry near{n.child, bound(l)};
    Entry far{n.child + 1, bound(r)};
    if (far.bound < near.bound) std::swap(near, far);
    if (far.bound < best.value) stack[top++] = far;
    if (near.bound < best.value) stack[top++] = near;
  }
  return best;
}

Capsule to_map(const Capsule& c, const VoxelMap& m) {
  Capsule local;
  local.a = m.rotation.transpose() * (c.a - m.position);
  local.b = m.rotation.transpose() * (c.b - m.position);
  local.radius = c.radius;
  return local;
}

Box to_map(const Box& c, const VoxelMap& m) {
  Box local = c;
  local.center = m.rotation.transpose() * (c.center - m.position);
  local.rotation = m.rotation.transpose() * c.rotation;
  return local;
}

template <typename Shape>
DistanceResult map_distance(const Shape& a, const VoxelMap& b) {
  const Shape local = to_map(a, b);
  const NearestBox k = nearest_box(local, b);
  DistanceResult r;
  if (k.box < 0) {
    r.distance = std::numeric_limits<double>::infinity();
    r.point_a = shape_centre(a);
    r.point_b = shape_centre(a);
    r.normal = Eigen::Vector3d::UnitZ();
    return r;
  }
  Box box;
  box.center = b.boxes[k.box].center;
  box.half_extents = b.boxes[k.box].half;
  r = distance(local, box);
  r.point_a = b.rotation * r.point_a + b.position;
  r.point_b = b.rotation * r.point_b + b.position;
  r.normal = b.rotation * r.normal;
  return r;
}

}  // namespace

DistanceResult distance(const Box& a, const VoxelMap& b) {
  return map_distance(a, b);
}

double distance_value(const Box& a, const VoxelMap& b) {
  return nearest_box(to_map(a, b), b).value;
}

DistanceResult distance(const Capsule& a, const VoxelMap& b) {
  return map_distance(a, b);
}

double distance_value(const Capsule& a, const VoxelMap& b) {
  return nearest_box(to_map(a, b), b).value;
}

}  // namespace knotspan
