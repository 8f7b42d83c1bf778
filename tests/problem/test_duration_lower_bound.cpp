// T_lb (planner/problem/duration_lower_bound.hpp) is a bound: no motion within the limits beats it, and it
// is the time of a real profile (so it is not trivially small). Checked against random time-scaled profiles,
// a simulated bang-bang / S-curve profile, and every successful kitchen plan of the committed benchmarks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "planner/problem/duration_lower_bound.hpp"
#include "support/kitchen.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

// A random rest-to-rest shape q(s) = D h(s), s in [0, 1], h(0) = 0, h(1) = 1, with zero velocity,
// acceleration and jerk at both ends: h' is a positive sum of sin^4 bumps (some velocity reversals too),
// sampled finely. Returns the least T for which it stays within v, a, j (0: no jerk limit).
double least_feasible_time(double D, double v, double a, double j, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 8000, bumps = 1 + static_cast<int>(u(rng) * 4);
  std::vector<double> c(bumps), w(bumps), h(bumps);
  for (int k = 0; k < bumps; ++k) {
    w[k] = 0.2 + 0.8 * u(rng);
    c[k] = w[k] / 2 + (1.0 - w[k]) * u(rng);
    h[k] = (k > 0 && u(rng) < 0.2 ? -0.3 : 1.0) * (0.2 + u(rng));
  }
  const double ds = 1.0 / n;
  std::vector<double> qd(n + 1, 0.0);
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k < bumps; ++k) {
      const double x = (i * ds - (c[k] - w[k] / 2)) / w[k];
      if (x > 0.0 && x < 1.0) qd[i] += h[k] * std::pow(std::sin(M_PI * x), 4);
    }
  double area = 0.0;
  for (int i = 0; i < n; ++i) area += 0.5 * (qd[i] + qd[i + 1]) * ds;
  if (!(area > 1e-3)) return HUGE_VAL;
  double vmax = 0, amax = 0, jmax = 0;
  for (int i = 1; i < n; ++i) {
    const double s1 = D / area;
    vmax = std::max(vmax, std::abs(qd[i]) * s1);
    amax = std::max(amax, std::abs(qd[i + 1] - qd[i - 1]) / (2 * ds) * s1);
    jmax = std::max(jmax, std::abs(qd[i + 1] - 2 * qd[i] + qd[i - 1]) / (ds * ds) * s1);
  }
  double T = std::max(vmax / v, std::sqrt(amax / a));
  if (j > 0) T = std::max(T, std::cbrt(jmax / j));
  return T;
}

TEST(DurationLowerBound, NoRandomRestToRestProfileBeatsIt) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double closest = HUGE_VAL;
  for (int trial = 0; trial < 300; ++trial) {
    const double D = 0.01 + 3.0 * u(rng), v = 0.5 + 3 * u(rng), a = 1.0 + 10 * u(rng);
    const double j = trial % 2 ? 5.0 + 200 * u(rng) : 0.0;
    const double lb = rest_to_rest_min_time_s(D, v, a, j);
    const double T = least_feasible_time(D, v, a, j, rng);
    EXPECT_GE(T, lb * (1.0 - 1e-4)) << "D " << D << " v " << v << " a " << a << " j " << j;
    closest = std::min(closest, T / lb);
  }
  EXPECT_LT(closest, 2.5);  // the random profiles come near it: the bound is not vacuous
}

// The time-optimal profile (ramps of jerk +-j or acceleration +-a to a peak speed, cruise, the mirror ramp)
// found by bisection on the peak speed, independently of the closed form's case split: same duration.
TEST(DurationLowerBound, IsTheDurationOfAFeasibleProfile) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double D = 0.001 + 3.0 * u(rng), v = 0.3 + 3 * u(rng), a = 0.5 + 10 * u(rng);
    const double j = trial % 2 ? 2.0 + 200 * u(rng) : 0.0;
    const double T = rest_to_rest_min_time_s(D, v, a, j);
    // The fastest motion that reaches peak speed vp and brakes: find vp by bisection on covered distance.
    auto ramp = [&](double vp, double& t, double& d) {  // rest -> vp
      if (j <= 0) {
        t = vp / a;
      } else {
        t = vp >= a * a / j ? vp / a + a / j : 2 * std::sqrt(vp / j);
      }
      d = 0.5 * vp * t;
    };
    double lo = 0, hi = v;
    double t, d;
    ramp(v, t, d);
    double total;
    if (2 * d <= D) {
      total = 2 * t + (D - 2 * d) / v;
    } else {
      for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        ramp(mid, t, d);
        (2 * d < D ? lo : hi) = mid;
      }
      ramp(lo, t, d);
      total = 2 * t;
    }
    EXPECT_NEAR(total, T, 1e-9 * (1 + T)) << "D " << D << " v " << v << " a " << a << " j " << j;
  }
}

TEST(DurationLowerBound, ZeroDisplacementNeedsNoTime) {
  EXPECT_EQ(rest_to_rest_min_time_s(0.0, 1.0, 1.0, 1.0), 0.0);
  EXPECT_NEAR(rest_to_rest_min_time_s(1.0, 1.0, 1.0, 0.0), 2.0, 1e-12);  // trapezoid: 1/1 + 1/1
  EXPECT_NEAR(rest_to_rest_min_time_s(0.25, 1.0, 1.0, 0.0), 1.0, 1e-12);  // bang-bang: 2 sqrt(0.25)
}

// Reads a committed runs.csv: task -> durations of its successful runs.
std::map<int, std::vector<double>> successes(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> col;
  {
    std::stringstream ss(line);
    int k = 0;
    for (std::string c; std::getline(ss, c, ',');) col[c] = k++;
  }
  std::map<int, std::vector<double>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (c[col.at("success")] == "1") out[std::stoi(c[col.at("task")])].push_back(std::stod(c[col.at("duration_s")]));
  }
  return out;
}

TEST(DurationLowerBound, NoCommittedKitchenPlanIsShorter) {
  const auto& tasks = test::kitchen().tasks.tasks;
  std::vector<double> lb;
  for (std::size_t t = 0; t < tasks.size(); ++t) lb.push_back(duration_lower_bound(test::kitchen_problem(t)).lower_s);
  int checked = 0;
  double closest = HUGE_VAL;
  for (const char* folder : {"docs/bench/sqp/default", "docs/bench/sqp/paper", "docs/bench/sqp/paper_runs18"}) {
    for (const auto& [task, durations] : successes(test::source_path(std::string(folder) + "/runs.csv"))) {
      ASSERT_LT(task, static_cast<int>(lb.size()));
      EXPECT_GT(lb[task], 0.0);
      for (double T : durations) {
        EXPECT_GE(T, lb[task]) << folder << " task " << task;
        closest = std::min(closest, T / lb[task]);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_LT(closest, 3.0);  // some plans come near it
}

}  // namespace
}  // namespace knotspan
