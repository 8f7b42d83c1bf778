#pragma once
// sign(x) in {-1, 0, 1}: the derivative of |x| with the paper's convention sign(0) = 0 at the kink.
namespace knotspan {

inline double sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

}  // namespace knotspan
