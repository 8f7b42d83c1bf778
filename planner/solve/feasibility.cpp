#include "planner/solve/feasibility.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "planner/problem/grid_basis.hpp"
#include "planner/problem/row_layout.hpp"

namespace knotspan {

namespace {

// What the verdict reads of one sample: its time, rows and the nearest obstacle / worst self pair.
struct Evaluated {
  double t = 0.0;
  std::array<double, kMaxRowsPerSample> g;
  SelfDistance self;
  std::array<NearestObstacle, kMaxShapes> external;
};

// A row's family and, for a clearance row, whose clearance it is and the clearance required (per check,
// not per row and sample).
struct RowInfo {
  int family = 0;
  bool clearance = false;
  int member = -1;  // clearance rows: external shape, -1 for the self-collision row
  double required = 0.0;
};

struct Check {
  const TrajectoryProblem& problem;
  const LimitSet& limits;
  FeasibilityReport& report;
  double worst_excess = -std::numeric_limits<double>::infinity();
  bool true_ok = true;
  bool loose_ok = true;
  CoherentBroadPhase broad{};  // one track per shape across every sample of this check
  // Worst value per family (max row, or min clearance), indexed by RowFamily; copied into the report's map
  // at the end (a map insertion per row and sample cost a sixth of the whole check).
  static constexpr int kFamilies = static_cast<int>(RowFamily::kCollision) + 1;
  std::array<double, kFamilies> family_worst{};
  std::array<bool, kFamilies> family_seen{};
  std::array<RowInfo, kMaxRowsPerSample> rows{};
  SampleValues values{};  // scratch, every field the verdict reads is rewritten per sample

  void describe_rows() {
    const RowLayout& L = problem.layout();
    for (int r = 0; r < L.rows(); ++r) {
      RowInfo& i = rows[r];
      i.family = static_cast<int>(row_family(L, r));
      i.clearance = L.is_collision(r);
      if (!i.clearance) continue;
      i.member = family_member(L, r);
      i.required = i.member < 0 ? limits.self_min_m : limits.external_min_m[i.member];
    }
  }

  // The state at u * T, from `tabled` (the basis at u, or null) when it is the basis traj.evaluate would
  // compute: the same state bit for bit either way.
  // The distance beyond which external shape e's clearance cannot change the verdict judged so far (nor
  // any later judgement of the same sample: every term only falls as samples are judged): it would be
  // neither the family's worst, nor the worst constraint, nor a failure of the true or the loose test.
  // Such a shape is not measured (evaluate_values' `far`: the row reads as unmeasured and judge skips it),
  // so the report is the one every distance would give. Infinite before the first clearance is judged.
  double relevant_within(int e, bool planning) const {
    const int collision = static_cast<int>(RowFamily::kCollision);
    if (!family_seen[collision]) return std::numeric_limits<double>::infinity();
    const double required = limits.external_min_m[e] - kClearanceTolerance;
    double x = std::max(family_worst[collision], required - worst_excess / 100.0);
    if (true_ok) x = std::max(x, required);
    if (planning && loose_ok) x = std::max(x, -0.01);
    // Far above the certificates' rounding; the certificates need a distance >= 0.
    x += 1e-9;
    return x >= 0.0 ? x : std::numeric_limits<double>::infinity();
  }

  void evaluate(const SplineTrajectory& traj, double u, const SampleBasis* tabled, bool planning,
                Evaluated& out) {
    const SampleContext& ctx = problem.context();
    const double t = u * traj.duration;
    SampleState s;
    const bool from_table = tabled && tabled->u == traj.u_at(t);
    if (from_table)
      traj.evaluate_basis(tabled->first, tabled->b0.data(), tabled->b1.data(), tabled->b2.data(), s.q.data(),
                          s.qd.data(), s.qdd.data());
    else
      traj.evaluate(t, s.q.data(), s.qd.data(), s.qdd.data());
    if (ctx.layout.needs_jerk()) {
      if (from_table)
        traj.evaluate_jerk_basis(tabled->first, tabled->b3.data(), s.qddd.data());
      else
        traj.evaluate_jerk(t, s.qddd.data());
    }
    std::array<double, kMaxShapes> far;
    for (int e = 0; e < ctx.layout.n_external; ++e) far[e] = relevant_within(e, planning);
    evaluate_values(ctx, s, values, &broad, far.data());
    constraint_rows(ctx, limits, s, values, out.g.data());
    out.t = t;
    out.self = values.self;
    for (int e = 0; e < ctx.layout.n_external; ++e) out.external[e] = values.external[e];
  }

  void judge(const Evaluated& v, bool planning) {
    const RowLayout& L = problem.layout();
    const double t = v.t;
    const auto& g = v.g;
    for (int r = 0; r < L.rows(); ++r) {
      if (!std::isfinite(g[r])) {
        report.finite = false;
        true_ok = loose_ok = false;
        continue;
      }
      const RowInfo& info = rows[r];
      const bool clearance = info.clearance;
      double clear = 0.0, required = 0.0;
      if (clearance) {
        clear = info.member < 0 ? v.self.distance : v.external[info.member].distance;
        required = info.required;
        if (!std::isfinite(clear)) continue;  // no pair / no obstacle
      }
      const double excess = clearance ? (required - clear) - kClearanceTolerance : g[r] - kRowTolerance;
      if (excess > 0.0) true_ok = false;
      if (planning && (clearance ? clear < -0.01 : g[r] > 0.01)) loose_ok = false;
      const int f = info.family;
      double& worst = family_worst[f];
      if (!family_seen[f]) {
        family_seen[f] = true;
        worst = clearance ? clear : g[r];
      } else {
        worst = clearance ? std::min(worst, clear) : std::max(worst, g[r]);
      }
      if (clearance)
        report.min_clearance_m = std::min(report.min_clearance_m, clear);
      else
        report.max_violation = std::max(report.max_violation, g[r]);
      // Normalise the clearance excess to be comparable with rows: 1 cm of penetration ~ a 100 % overshoot.
      const double score = clearance ? excess * 100.0 : excess;
      if (score > worst_excess) {
        worst_excess = score;
        WorstConstraint& w = report.worst;
        w.name = problem.row_name(r);
        w.time_s = t;
        w.is_clearance = clearance;
        w.value = clearance ? clear : g[r];
        w.obstacle.clear();
        const RobotModel& robot = problem.robot();
        if (r == L.self() && v.self.pair >= 0) {
          const auto& [a, b] = robot.self_pairs[v.self.pair];
          w.obstacle = robot.shapes[a].name + " vs " + robot.shapes[b].name;
        } else if (r > L.self()) {
          const int k = v.external[r - L.self() - 1].obstacle;
          if (k >= 0) w.obstacle = problem.scene().obstacles[k].name;
        }
      }
    }
  }
};

}  // namespace

namespace {

// Samples between two looks at the clock: a clock read is ~1 % of the cheapest sample's check, and a
// sample near a large mesh scans all its triangles (~1.6 ms at 65536).
constexpr int kSamplesPerClockRead = 8;

void time_out(FeasibilityReport& report) {
  report = FeasibilityReport{};
  report.timed_out = true;
  report.worst.name = "time limit (the verdict was cut short)";
}

}  // namespace

FeasibilityReport check_feasibility(const TrajectoryProblem& problem, const SplineTrajectory& traj,
                                    int refine, const Deadline& deadline) {
  FeasibilityReport report;
  report.max_violation = -std::numeric_limits<double>::infinity();
  report.min_clearance_m = std::numeric_limits<double>::infinity();
  Check check{problem, problem.true_limits(), report};
  check.broad.reset(problem.layout().n_external, static_cast<int>(problem.scene().obstacles.size()));
  if (!(traj.duration > 0.0) || !std::isfinite(traj.duration) || !traj.control.allFinite()) {
    report.finite = false;
    report.worst.name = "non-finite trajectory";
    return report;
  }
  check.describe_rows();
  if (deadline.grace_passed()) {  // before the re-sampling grid's tables are built
    time_out(report);
    return report;
  }
  const int fine = problem.num_samples() * refine;
  // The problem's basis tables (planning samples, and the shared re-sampling grid) serve traj only if it
  // has the problem's basis (the knots follow from degree and size).
  const bool same_basis = traj.basis.degree() == problem.basis().degree() &&
                          traj.basis.num_control() == problem.basis().num_control();
  const std::shared_ptr<const std::vector<SampleBasis>> grid =
      same_basis && fine >= 1 ? grid_basis(problem.basis(), fine, [&] { return deadline.grace_passed(); })
                              : nullptr;
  if (same_basis && fine >= 1 && !grid) {  // its grace ended while the tables were built
    time_out(report);
    return report;
  }
  // A planning sample that is also a re-sampling point (the same u exactly, so the same t and state) is
  // evaluated once and judged twice, in the order of the two passes.
  std::vector<int> planned(static_cast<std::size_t>(std::max(fine, 0)) + 1, -1);
  std::vector<Evaluated> at_planning(problem.samples().size());
  // Out of time: the grace has passed, or the pace so far says it will pass before the last sample (a
  // verdict that cannot finish gives up at once rather than at the end of the grace).
  const auto t0 = std::chrono::steady_clock::now();
  const double total = static_cast<double>(problem.samples().size()) + fine + 1;
  double done = 0.0;
  const auto out_of_time = [&](std::size_t i) {
    ++done;
    if (i % kSamplesPerClockRead != kSamplesPerClockRead - 1 || deadline.none()) return false;
    const double left_s = deadline.grace_remaining_s();
    if (left_s <= 0.0) return true;
    const double spent_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return done >= 8 * kSamplesPerClockRead && spent_s / done * (total - done) > left_s;
  };
  for (std::size_t i = 0; i < problem.samples().size(); ++i) {
    if (out_of_time(i)) {
      time_out(report);
      return report;
    }
    const SampleBasis& b = problem.samples()[i];
    check.evaluate(traj, b.u, same_basis ? &b : nullptr, true, at_planning[i]);
    check.judge(at_planning[i], true);
    const long m = std::lround(b.u * fine);
    if (m >= 0 && m <= fine && static_cast<double>(m) / fine == b.u) planned[m] = static_cast<int>(i);
  }
  Evaluated scratch;
  for (int k = 0; k <= fine; ++k) {
    if (out_of_time(static_cast<std::size_t>(k))) {
      time_out(report);
      return report;
    }
    if (planned[k] >= 0) {
      check.judge(at_planning[planned[k]], false);
      continue;
    }
    check.evaluate(traj, static_cast<double>(k) / fine, grid ? &(*grid)[k] : nullptr, false, scratch);
    check.judge(scratch, false);
  }
  for (int f = 0; f < Check::kFamilies; ++f)
    if (check.family_seen[f])
      report.family_worst[family_name(static_cast<RowFamily>(f))] = check.family_worst[f];
  report.success = check.true_ok && report.finite;
  report.success_loose = check.loose_ok && report.finite;
  return report;
}

}  // namespace knotspan
