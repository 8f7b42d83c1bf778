#pragma once
// Which control points of a clamped spline the optimiser may move. Each boundary state (q, qd, qdd) fixes
// the first and last kBoundaryControls control points of every joint (a clamped spline's value and first two
// derivatives at an end depend on those alone), so z holds control points kBoundaryControls .. K - 1 -
// kBoundaryControls of each joint.
namespace knotspan {

constexpr int kBoundaryControls = 3;

// Inclusive range of control-point indices, usable in a range-for: `for (int k : mutable_controls(K))`.
struct ControlRange {
  int first = 0, last = -1;
  struct Iterator {
    int k;
    int operator*() const { return k; }
    Iterator& operator++() {
      ++k;
      return *this;
    }
    bool operator!=(const Iterator& o) const { return k != o.k; }
  };
  Iterator begin() const { return {first}; }
  Iterator end() const { return {last + 1}; }
  int size() const { return last - first + 1; }
  bool contains(int k) const { return k >= first && k <= last; }
};

// The mutable control points of a spline with `num_control` control points (empty when there are none).
inline ControlRange mutable_controls(int num_control) {
  return {kBoundaryControls, num_control - 1 - kBoundaryControls};
}

}  // namespace knotspan
