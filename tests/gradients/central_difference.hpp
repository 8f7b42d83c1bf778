#pragma once
// A reference Jacobian of the per-sample rows g(z) (all N_pt * rows_per_sample of them, sample-major like the
// pointwise strategies) by Richardson-extrapolated central differences, and a flag for every entry where the
// row is not differentiable at z, so that the reference is not trusted there.
//
// Step per column: h_c = cbrt(eps) max(1, |z_c|), the step that balances truncation (h^2 |g'''| / 6) against
// rounding (eps |g| / h) for a central difference. With D(h) = (g(z + h) - g(z - h)) / 2h the reference is
// (4 D(h/2) - D(h)) / 3, whose truncation error is O(h^4), i.e. ~1e-21 |g^(5)|.
//
// Every row is differentiated as the function evaluate() returns: at a row whose value is a min or max over a
// discrete choice (nearest obstacle, worst self pair) the reference follows the choice made at z as long as
// it does not switch within +-h; entries where it does switch are flagged. The per-span strategies (spdup3,
// analytic) hand the solver a max over the samples of a knot span; their row is compared with this
// reference's row of the sample they selected, i.e. the selected sample is held fixed. Differencing the
// per-span max itself would switch sample within +-h whenever two samples of a span are close in value, and
// the strategies' Jacobian is by design the gradient of the selected sample's row (an element of the max's
// subdifferential), not a difference of the max.
#include <cmath>
#include <limits>
#include <vector>

#include "planner/problem/evaluation.hpp"

namespace knotspan::test {

// Why an entry is excluded from the comparison (bit mask).
enum Kink : unsigned char {
  kSmooth = 0,
  kSignSwitch = 1,    // |q - m|, |qd|, |qdd| or |tau| changes sign within +-h (re-evaluated)
  kChoiceSwitch = 2,  // nearest obstacle or worst self pair changes within +-h (re-evaluated)
  kUnresolved = 4,    // the differences show a kink (e.g. a box's penetration depth switching faces) or
                      // more curvature / rounding than a 1e-6 comparison allows (smoothness_residual)
};

struct ReferenceJacobian {
  int rows = 0, cols = 0;
  std::vector<double> jac;       // rows x cols, row-major
  std::vector<double> residual;  // per entry: smoothness residual (an upper estimate of jac's error)
  std::vector<unsigned char> kink;
  std::vector<double> row_scale;  // per row: see `kRowScaleFraction`
  std::vector<double> curvature;  // per entry: |d2g/dz_c^2| estimated from the second difference at h/2
  Evaluation at;                  // the evaluation at z itself
  std::size_t index(int r, int c) const { return static_cast<std::size_t>(r) * cols + c; }
};

// The error of an entry is |J - J_ref| / max(|J_ref|, row_scale) with
//   row_scale = max(kRowScaleFraction * max_c |J_ref(row, c)|, kRowScaleFloor).
// Entries far smaller than the row's largest one hardly change the solver's linearisation, so they are judged
// against 1 % of the row's size rather than against themselves. The floor is in the rows' own units (rows are
// normalised to their limit, z is radians and seconds of order 1): a derivative below 1e-2 moves the row by
// less than 1 % of its range per radian, and is judged absolutely (1e-8 at the 1e-6 threshold). Without the
// floor the rows of the samples next to the clamped ends, whose whole gradient is ~1e-5 (B_3(u) ~ u^3 there)
// while |g| ~ 1, are beyond what any difference of g can resolve: eps |g| / h is already ~4e-11.
constexpr double kRowScaleFraction = 1e-2;
constexpr double kRowScaleFloor = 1e-2;

// An entry whose smoothness residual exceeds this fraction of max(|J_ref|, row_scale) is not resolved well
// enough to judge a 1e-6 error: a tenth of the tightest threshold.
constexpr double kResolution = 1e-7;

// Rounding of the Richardson value: 3 delta / h for values g known to delta; delta is taken as 2 ulps of
// max(1, |g|), i.e. 6 eps max(1, |g|) / h is added to the residual.
constexpr double kRoundingUlps = 6.0;

inline double central_step(double z) {
  const double h = std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(z));
  // Make z + h and z - h exact, so the divisor is the step actually taken.
  volatile double up = z + h;
  return up - z;
}

namespace detail {

inline int sign_of(double x) {
  return (x > 0.0) - (x < 0.0);
}

// The argument of the |.| in row r of sample i (NaN for rows without one).
inline double abs_argument(const TrajectoryProblem& p, const LimitSet& lim, const Evaluation& e, int i,
                           int r) {
  const RowLayout& L = p.layout();
  const SampleState& s = e.states[i];
  switch (row_family(L, r)) {
    case RowFamily::kPosition:
      return s.q[r] - 0.5 * (lim.q_lower[r] + lim.q_upper[r]);
    case RowFamily::kVelocity:
      return s.qd[r - L.dof];
    case RowFamily::kAcceleration:
      return s.qdd[r - 2 * L.dof];
    case RowFamily::kJerk:
      return s.qddd[r - L.jerk(0)];
    case RowFamily::kTorque:
      return e.values[i].tau[r - L.tau(0)];
    case RowFamily::kTorqueRate:
      return e.values[i].tau_rate[r - L.torque_rate(0)];
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

// The discrete choice behind row r of sample i (-1 for rows without one).
inline int choice(const RowLayout& L, const Evaluation& e, int i, int r) {
  if (r == L.self()) return e.values[i].self.pair;
  if (L.is_collision(r)) return e.values[i].external[r - L.self() - 1].obstacle;
  return -1;
}

}  // namespace detail

// Smoothness residual of one entry from the five values g(z + k h/2), k = -2..2:
//   |D(h) - D(h/2)|: ~h^2 |g'''| / 8 for a smooth row, ~|slope jump| for a kink between h/2 and h;
//   |c(h) - 2 c(h/2)| with c(s) = (g(z + s) - 2 g(z) + g(z - s)) / s the gap between the one-sided
//   differences: ~h^3 |g''''| / 16 for a smooth row, ~|slope jump| for a kink within +-h/2 (where
//   |D(h) - D(h/2)| can vanish, e.g. a kink at z itself).
// Together they are small only if the row is smooth on [z - h, z + h]; for smooth rows both are many orders
// above the Richardson value's own error, so the residual is a safe upper estimate of it.
inline double smoothness_residual(double gm2, double gm1, double g0, double gp1, double gp2, double h) {
  const double d_h = (gp2 - gm2) / (2.0 * h), d_half = (gp1 - gm1) / h;
  const double c_h = (gp2 - 2.0 * g0 + gm2) / h, c_half = (gp1 - 2.0 * g0 + gm1) / (0.5 * h);
  return std::max(std::abs(d_h - d_half), std::abs(c_h - 2.0 * c_half));
}

inline ReferenceJacobian central_reference(const TrajectoryProblem& p, const LimitSet& lim,
                                           const std::vector<double>& z) {
  ReferenceJacobian out;
  const int R = p.rows_per_sample(), n_pt = p.num_samples(), nz = p.num_z();
  out.rows = R * n_pt;
  out.cols = nz;
  out.jac.assign(static_cast<std::size_t>(out.rows) * nz, 0.0);
  out.residual.assign(out.jac.size(), 0.0);
  out.kink.assign(out.jac.size(), kSmooth);
  out.curvature.assign(out.jac.size(), 0.0);
  out.at.resize(p);
  evaluate(p, lim, z.data(), out.at);
  // e[0..3] at z - h, z - h/2, z + h/2, z + h.
  Evaluation e[4];
  std::vector<double> x = z;
  for (int c = 0; c < nz; ++c) {
    const double h = central_step(z[c]);
    const double offsets[4] = {-h, -0.5 * h, 0.5 * h, h};
    for (int k = 0; k < 4; ++k) {
      x[c] = z[c] + offsets[k];
      e[k].resize(p);
      evaluate(p, lim, x.data(), e[k]);
    }
    x[c] = z[c];
    for (int i = 0; i < n_pt; ++i)
      for (int r = 0; r < R; ++r) {
        const std::size_t at = out.index(i * R + r, c);
        const double g0 = out.at.g(r, i), gm2 = e[0].g(r, i), gm1 = e[1].g(r, i), gp1 = e[2].g(r, i),
                     gp2 = e[3].g(r, i);
        const double d_h = (gp2 - gm2) / (2.0 * h), d_half = (gp1 - gm1) / h;
        out.jac[at] = (4.0 * d_half - d_h) / 3.0;
        // Plus the rounding of the Richardson combination (~3 eps |g| / h for values known to a few ulps).
        out.residual[at] =
            smoothness_residual(gm2, gm1, g0, gp1, gp2, h) +
            kRoundingUlps * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(g0)) / h;
        out.curvature[at] = std::abs(gp1 - 2.0 * g0 + gm1) / (0.25 * h * h);
        const double a0 = detail::abs_argument(p, lim, out.at, i, r);
        const int c0 = detail::choice(p.layout(), out.at, i, r);
        for (int k = 0; k < 4; ++k) {
          if (!std::isnan(a0) &&
              detail::sign_of(detail::abs_argument(p, lim, e[k], i, r)) != detail::sign_of(a0))
            out.kink[at] |= kSignSwitch;
          if (detail::choice(p.layout(), e[k], i, r) != c0) out.kink[at] |= kChoiceSwitch;
        }
      }
  }
  out.row_scale.assign(out.rows, 0.0);
  for (int r = 0; r < out.rows; ++r) {
    double m = 0.0;
    for (int c = 0; c < nz; ++c) m = std::max(m, std::abs(out.jac[out.index(r, c)]));
    out.row_scale[r] = std::max(kRowScaleFraction * m, kRowScaleFloor);
  }
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < nz; ++c) {
      const std::size_t at = out.index(r, c);
      if (out.residual[at] > kResolution * std::max(std::abs(out.jac[at]), out.row_scale[r]))
        out.kink[at] |= kUnresolved;
    }
  return out;
}

// |J - J_ref| / max(|J_ref|, row scale) of one entry of the reference.
inline double relative_error(const ReferenceJacobian& ref, int ref_row, int col, double value) {
  const double r = ref.jac[ref.index(ref_row, col)];
  return std::abs(value - r) / std::max(std::abs(r), ref.row_scale[ref_row]);
}

}  // namespace knotspan::test
