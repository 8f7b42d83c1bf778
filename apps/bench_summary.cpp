#include "bench_summary.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "planner/solve/coarse_to_fine.hpp"
#include "planner/solve/restoration.hpp"
#include "sim/gnuplot.hpp"

namespace knotspan::cli {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

namespace {

// A plan none of whose duration-dependent rows is within this share of its limit could simply run faster.
constexpr double kSlackShare = 0.01;

struct MethodStats {
  std::vector<double> compute, duration_ok, ratio_ok;  // ratio_ok: T / T_lb of the successes
  int optimal = 0, feasible = 0;  // successes by status (files without a status column: neither)
  double gradient = 0, constraint = 0, solver = 0, qp = 0, n_eval = 0;
  int n = 0, ok = 0, ok_loose = 0, rows = 0, executed = 0, passed = 0, slack = 0, timed = 0;
};

std::map<std::string, MethodStats> collect(const std::vector<BenchRow>& rows, const BenchConfig& c) {
  std::map<std::string, MethodStats> s;
  for (const BenchRow& r : rows) {
    MethodStats& m = s[column_label(c, r.method, r.solver)];
    m.qp += r.qp_s;
    m.compute.push_back(r.compute_s);
    if (r.success) m.duration_ok.push_back(r.duration_s);
    m.gradient += r.gradient_s;
    m.constraint += r.constraint_s;
    m.solver += r.solver_s;
    m.n_eval += r.n_eval;
    ++m.n;
    m.ok += r.success;
    m.ok_loose += r.success_loose;
    m.rows = r.rows;
    m.executed += r.verified >= 0;
    m.passed += r.verified == 1;
    m.optimal += r.success && r.status == "OPTIMAL";
    m.feasible += r.success && r.status == "FEASIBLE";
    if (r.success && std::isfinite(r.duration_ratio)) m.ratio_ok.push_back(r.duration_ratio);
    if (r.success && std::isfinite(r.timing_margin)) {
      ++m.timed;
      m.slack += r.timing_margin < -kSlackShare;
    }
  }
  return s;
}

}  // namespace

std::string machine_description() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  int cores = 0;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0 && model == "unknown CPU") model = line.substr(line.find(':') + 2);
    if (line.rfind("processor", 0) == 0) ++cores;
  }
  std::string out = model + ", " + std::to_string(cores) + " logical cores";
  // The logical cores of a virtual machine need not be equally fast (on the project's 2-core machine one ran
  // ~40 % slower than the other for hours), so a figure says which cores it may have run on.
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) < cores) {
    std::string list;
    for (int c = 0; c < cores; ++c)
      if (CPU_ISSET(c, &set)) list += (list.empty() ? "" : ",") + std::to_string(c);
    out += ", pinned to CPU " + list;
  } else {
    out += ", not pinned";
  }
  return out;
}

std::string summary_markdown(const std::vector<BenchRow>& rows, const BenchConfig& c,
                             const LoadedWorld& world) {
  auto stats = collect(rows, c);
  const std::vector<std::string> labels = column_labels(c);
  std::ostringstream os;
  os.precision(3);
  os << "# knotspan benchmark\n\n";
  os << "- machine: " << machine_description() << "; " << c.threads << " run(s) at a time, each ";
  if (c.guess == GuessMode::kDefault && c.plan.threads > 1)
    os << "running " << c.plan.threads << " attempts in parallel";
  else
    os << "single-threaded";
  os << "; Release build\n";
  os << "- scene: " << world.scene().name << ", robot: " << world.robot().name
     << ", tasks: " << c.tasks.size() << ", runs per task: " << c.runs << ", seed: " << c.seed << "\n";
  os << "- spline: degree " << c.problem.degree << ", K = " << c.problem.num_control << ", "
     << c.problem.samples_per_span << " samples per span\n";
  if (c.problem.robust.enabled())
    os << "- robust: torque rows hold for every plant of " << robust_spec_text(c.problem.robust)
       << " (docs/method.md, Robust plans)\n";
  if (c.guess == GuessMode::kPaper && c.plan.solver.plain)
    os << "- guess: paper protocol, plain (every control point uniform in [-1, 1] rad, absolute as in the "
          "paper, T uniform in [0.1, 2.1] s, shared by all methods), then ONE plain SLSQP call as the paper "
          "ran it: NLopt's own stopping tests (ftol "
       << c.plan.solver.ftol_rel << ", xtol " << c.plan.solver.xtol_rel
       << "), every row including position rows, control points unbounded (T >= "
       << c.plan.solver.min_duration_s
       << " s), NLopt's answer judged as it stands. The solver aims at limits x"
       << c.problem.solver_limit_scale << " and clearance +" << c.problem.solver_clearance_margin_m * 1e3
       << " mm.\n";
  else if (c.guess == GuessMode::kPaper)
    os << "- guess: paper protocol (every control point uniform in [-1, 1] rad, absolute as in the paper"
       << ", T uniform in [0.1, 2.1] s, shared by all methods), solved by knotspan's driver, NOT plain "
          "SLSQP: with slsqp "
          "up to 12 SLSQP rounds (restarts that reset its quasi-Newton model), re-timing of stuck iterates, "
          "knotspan's own convergence test, a choice among three candidate points (end, best acceptable, "
          "best "
          "feasible) and up to 2 re-solves against tightened limits (`--plain` runs the paper's one SLSQP "
          "call instead). Control points bounded by the joint limits; position rows left to those bounds; "
          "the "
          "solver aims at limits x"
       << c.problem.solver_limit_scale << " and clearance +" << c.problem.solver_clearance_margin_m * 1e3
       << " mm.\n";
  if (c.guess == GuessMode::kPaper)
    os << "- verdict: success = every row within the true limits at the samples and 10x between them, "
          "clearance >= 0; the second success column is a looser verdict (normalised rows <= 0.01 and "
          "clearance >= -1 cm, at the planning samples only). The paper defines no success criterion.\n";
  else
    os << "- guess: knotspan default (straight joint-space line when collision-free, else an RRT-Connect "
          "path; T timed to 97% of the dynamic limits; up to "
       << c.plan.restarts << " restarts from new paths; marginal between-sample misses re-solved tighter)\n";
  if (c.guess != GuessMode::kPaper && coarser_control(c.problem.num_control, c.plan.coarse_control) > 0) {
    std::string levels = "K = " + std::to_string(c.problem.num_control);
    for (int k = c.problem.num_control; (k = coarser_control(k, c.plan.coarse_control)) > 0;)
      levels = "K = " + std::to_string(k) + ", then " + levels;
    os << "- coarse to fine (sqp only): each attempt solved with " << levels
       << ", each from the plan before refitted (`--coarse-control 0` solves directly)\n";
  }
  const auto runs = [&](const char* name) {
    return std::find(c.solvers.begin(), c.solvers.end(), name) != c.solvers.end();
  };
  if (runs("slsqp") && c.plan.solver.plain)
    os << "- solver slsqp: one SLSQP (NLopt) call per run, stopped by NLopt's own ftol/xtol tests; N_con is "
          "every row\n";
  else if (runs("slsqp"))
    os << "- solver slsqp: SLSQP (NLopt) with knotspan's convergence test (best acceptable T steady for 3 "
          "iterations; acceptable = every row within 0.5% of the solver limits or 0.5 mm of the solver "
          "clearance; a plan whose clearance anywhere is under a third of the solver clearance margin is "
          "re-solved once with the margin raised, as the sqp's); N_con is what SLSQP sees (position rows are "
          "left to the control-point bounds)\n";
  if (runs("sqp"))
    os << "- solver sqp: knotspan's structured SQP (Goldfarb–Idnani QP warm-started from the last active set, "
          "partitioned damped BFGS, l1 merit, KKT stopping test on the same acceptance tolerances; a plan whose "
          "clearance anywhere is under a third of the solver clearance margin is re-solved once with the margin "
          "raised); the QP share is timed inside it (SLSQP's QP is not separable from NLopt and stays in \"the "
          "rest\")\n";
  if (runs("sqp") && c.plan.restoration != Restoration::kNone &&
      restoration_applies(Solver::kSqp, c.guess, c.plan.solver.plain))
    os << "- restoration (sqp, `--restoration " << restoration_name(c.plan.restoration)
       << "`): a run whose plan misses a row at its samples is solved again from a point IPOPT reaches from the "
          "same guess that meets every row (up to "
       << kRestorationIterations
       << " IPOPT iterations on each constraint's worst sample per knot span); its time is in the run's "
          "compute time\n";
  os << "\n| | ";
  for (const std::string& m : labels) os << m << " | ";
  os << "\n|---|";
  for (std::size_t i = 0; i < labels.size(); ++i) os << "---|";
  os << "\n";
  auto row = [&](const std::string& name, auto fn) {
    os << "| " << name << " | ";
    for (const std::string& m : labels) os << fn(stats[m]) << " | ";
    os << "\n";
  };
  auto share = [](double part, const MethodStats& s) {
    const double total = s.gradient + s.constraint + s.solver;
    std::ostringstream o;
    o.precision(3);
    o << (total > 0 ? 100.0 * part / total : 0.0) << "% (" << part / std::max(1, s.n) << " s)";
    return o.str();
  };
  row("Gradients", [&](const MethodStats& s) { return share(s.gradient, s); });
  row("Constraints", [&](const MethodStats& s) { return share(s.constraint, s); });
  row("QP subproblems (sqp)", [&](const MethodStats& s) { return share(s.qp, s); });
  row("SQP and the rest", [&](const MethodStats& s) { return share(s.solver - s.qp, s); });
  row("N_eval (mean)", [](const MethodStats& s) {
    return std::to_string(static_cast<int>(s.n_eval / std::max(1, s.n) + 0.5));
  });
  row("N_con", [](const MethodStats& s) { return std::to_string(s.rows); });
  auto pct = [](int a, int n) {
    std::ostringstream o;
    o.precision(3);
    o << 100.0 * a / std::max(1, n) << "%";
    return o.str();
  };
  row("success (true limits, 10x re-sampled)", [&](const MethodStats& s) { return pct(s.ok, s.n); });
  row("success (loose: rows <= 0.01, clearance >= -1 cm, planning samples)",
      [&](const MethodStats& s) { return pct(s.ok_loose, s.n); });
  if (c.verify)
    row("successful plans that pass the MuJoCo verifier",
        [&](const MethodStats& s) { return std::to_string(s.passed) + "/" + std::to_string(s.executed); });
  row("successful plans with every duration-dependent row > 1% slack",
      [&](const MethodStats& s) { return std::to_string(s.slack) + "/" + std::to_string(s.timed); });
  row("successes OPTIMAL / FEASIBLE (KKT certificate, docs/status.md)", [&](const MethodStats& s) {
    return std::to_string(s.optimal) + " / " + std::to_string(s.feasible);
  });
  row("T / T_lb of successes: median [p10, p90], max", [](const MethodStats& s) {
    if (s.ratio_ok.empty()) return std::string("-");
    std::ostringstream o;
    o.precision(3);
    o << quantile(s.ratio_ok, 0.5) << " [" << quantile(s.ratio_ok, 0.1) << ", " << quantile(s.ratio_ok, 0.9)
      << "], " << *std::max_element(s.ratio_ok.begin(), s.ratio_ok.end());
    return o.str();
  });
  row("compute time median [q1, q3] (s)", [](const MethodStats& s) {
    std::ostringstream o;
    o.precision(3);
    o << quantile(s.compute, 0.5) << " [" << quantile(s.compute, 0.25) << ", " << quantile(s.compute, 0.75)
      << "]";
    return o.str();
  });
  row("compute time p95 (s)", [](const MethodStats& s) {
    std::ostringstream o;
    o.precision(3);
    o << quantile(s.compute, 0.95);
    return o.str();
  });
  row("median duration T of successful runs (s)", [](const MethodStats& s) {
    std::ostringstream o;
    o.precision(4);
    o << quantile(s.duration_ok, 0.5);
    return o.str();
  });
  const bool has_base = stats.count("baseline") > 0;
  if (has_base) {
    const double base_med = quantile(stats["baseline"].compute, 0.5);
    const double base_total =
        std::max(1e-12, stats["baseline"].gradient + stats["baseline"].constraint + stats["baseline"].solver);
    row("speedup over baseline (median compute time)", [&](const MethodStats& s) {
      std::ostringstream o;
      o.precision(3);
      o << base_med / std::max(1e-12, quantile(s.compute, 0.5)) << "x";
      return o.str();
    });
    row("speedup over baseline (total compute time)", [&](const MethodStats& s) {
      std::ostringstream o;
      o.precision(3);
      o << base_total / std::max(1e-12, s.gradient + s.constraint + s.solver) << "x";
      return o.str();
    });
  }
  return os.str();
}

void plot_compute_time(StagedFile& png, const std::vector<BenchRow>& rows, const BenchConfig& c) {
  auto stats = collect(rows, c);
  const std::vector<std::string> methods = column_labels(c);
  std::ostringstream script;
  script << "set terminal pngcairo size 900,560 font 'DejaVu Sans,11'\n" << gnuplot_output(png);
  // An inline datablock: no data file beside the plot.
  script << "$times << EOD\n";
  std::size_t longest = 0;
  for (const auto& m : methods) longest = std::max(longest, stats[m].compute.size());
  for (std::size_t i = 0; i < longest; ++i)
    for (std::size_t k = 0; k < methods.size(); ++k) {
      const auto& v = stats[methods[k]].compute;
      script << (i < v.size() ? std::to_string(v[i]) : std::string("NaN")) << (k + 1 < methods.size() ? " " : "\n");
    }
  script << "EOD\n";
  script << "set title 'knotspan: compute time per method (" << rows.size() << " runs)'\n"
         << "set bmargin 5\nset ylabel 'compute time [s]'\nset logscale y\nset grid ytics\nset style fill "
            "solid 0.35 border -1\n"
         << "set style boxplot outliers pointtype 7\nset style data boxplot\nset boxwidth 0.5\nunset key\n"
         << "set xtics (";
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const MethodStats& s = stats[methods[k]];
    char label[128];
    std::snprintf(label, sizeof label, "%s\\n%.1f%%%% success", methods[k].c_str(),
                  100.0 * s.ok / std::max(1, s.n));
    script << (k ? ", " : "") << "\"" << label << "\" " << k + 1;
  }
  script << ")\nset xrange [0.3:" << methods.size() + 0.7 << "]\nplot ";
  for (std::size_t k = 0; k < methods.size(); ++k)
    script << (k ? ", " : "") << "$times using (" << k + 1 << "):" << k + 1 << " lc " << k + 1;
  script << "\nset output\n";
  run_gnuplot(script.str(), png);
}

}  // namespace knotspan::cli
