#include "bench_shard.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "bench_csv.hpp"
#include "bench_outputs.hpp"
#include "planner/formats/file_formats.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/json_reader.hpp"

namespace knotspan::cli {

Shard parse_shard(const std::string& text, const std::string& flag) {
  Shard s;
  std::istringstream in(text);
  char slash = 0;
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 || s.index < 0 ||
      s.index >= s.count)
    throw_input_error("", flag, "'" + text + "' is not I/N with 0 <= I < N");
  return s;
}

nlohmann::json bench_configuration(const BenchConfig& c, const LoadedWorld& world,
                                   const std::string& tasks_file) {
  const ProblemOptions& p = c.problem;
  const SolverOptions& s = c.plan.solver;
  nlohmann::json config = {{"robot",
                            {{"urdf", world.robot().files.urdf},
                             {"side", world.robot().files.side},
                             {"srdf", world.robot().files.srdf}}},
                           {"scene", world.scene().file},
                           {"tasks_file", tasks_file},
                           {"methods", c.methods},
                           {"solvers", c.solvers},
                           {"tasks", c.tasks},
                           {"runs", c.runs},
                           {"seed", c.seed},
                           {"guess", c.guess == GuessMode::kPaper ? "paper" : "default"},
                           {"verify", c.verify},
                           {"problem",
                            {{"degree", p.degree},
                             {"num_control", p.num_control},
                             {"samples_per_span", p.samples_per_span},
                             {"safety_margin_m", p.safety_margin_m},
                             {"solver_limit_scale", p.solver_limit_scale},
                             {"solver_clearance_margin_m", p.solver_clearance_margin_m},
                             {"distance", distance_backend_name(p.backend)},
                             {"robust", p.robust.enabled() ? nlohmann::json(robust_spec_text(p.robust))
                                                           : nlohmann::json(nullptr)}}},
                           {"plan",
                            {{"restarts", c.plan.restarts},
                             {"attempt_threads", c.plan.threads},
                             {"coarse_control", c.plan.coarse_control},
                             {"restoration", restoration_name(c.plan.restoration)},
                             {"time_limit_s", c.plan.time_limit_s},
                             {"max_evaluations", s.max_evaluations},
                             {"solve_time_limit_s", s.time_limit_s},
                             {"ftol_rel", s.ftol_rel},
                             {"xtol_rel", s.xtol_rel},
                             {"constraint_tol", s.constraint_tol},
                             {"min_duration_s", s.min_duration_s},
                             {"max_duration_s", s.max_duration_s},
                             {"bound_control_points", s.bound_control_points},
                             {"skip_position_rows", s.skip_position_rows},
                             {"plain", s.plain}}}};
  if (!world.robot().files.tool.empty())
    config["robot"]["tool"] = world.robot().files.tool;  // absent: no tool
  if (world.robot().payload.declared())  // absent: none declared
    config["robot"]["payload"] = payload_values(world.robot().payload);
  return config;
}

std::string bench_configuration_text(const nlohmann::json& configuration, const Shard& shard) {
  nlohmann::json j = configuration;
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  return j.dump(2) + "\n";
}

namespace {

nlohmann::json read_configuration(const std::string& path) {
  if (!std::ifstream(path))
    throw_input_error(path, "", "cannot open for reading (not a bench output folder?)");
  return read_json_checked(path, *formats::bench_configuration(), "bench configuration");
}

// Attaches a shard's verified.csv (one line per executed run, in runs.csv's order) to its rows.
void attach_verified(const std::string& path, std::vector<BenchRow>& rows) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, "", "cannot open for reading (the configuration has --verify)");
  std::string line;
  std::getline(in, line);  // header
  std::size_t next = 0;
  for (int n = 2; std::getline(in, line); ++n) {
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    while (next < rows.size() && !rows[next].success) ++next;  // only successful plans were executed
    if (c.size() < 4 || next == rows.size() || c[0] != rows[next].method ||
        c[1] != std::to_string(rows[next].task) || c[2] != std::to_string(rows[next].run) ||
        (c.size() > 5 && c[5] != rows[next].solver))
      throw_input_error(path, "line " + std::to_string(n),
                        "does not match the next successful run of runs.csv");
    rows[next].verified = c[3] == "1" ? 1 : 0;
    rows[next].first_violation = c.size() > 4 ? c[4] : "";
    ++next;
  }
}

}  // namespace

std::vector<BenchRow> merge_shards(const std::vector<std::string>& dirs, const nlohmann::json& configuration,
                                   const BenchConfig& c) {
  std::map<int, std::string> shards;  // index -> folder
  int count = 0;
  std::vector<BenchRow> rows;
  for (const std::string& dir : dirs) {
    const std::string path = dir + "/" + bench_files::kConfiguration;
    const nlohmann::json j = read_configuration(path);
    for (const auto& [key, value] : configuration.items())
      if (!j.contains(key) || j[key].dump() != value.dump())
        throw_input_error(path, key,
                          "differs from this run's configuration: " +
                              (j.contains(key) ? j[key].dump() : "absent") + " vs " + value.dump());
    Shard s;
    try {
      s = {j.at("shard").at("index").get<int>(), j.at("shard").at("count").get<int>()};
    } catch (const nlohmann::json::exception&) {
      throw_input_error(path, "shard", "missing or not {index, count}");
    }
    if (count == 0) count = s.count;
    if (s.count != count)
      throw_input_error(path, "shard",
                        "count " + std::to_string(s.count) + " but " + shards.begin()->second + " has " +
                            std::to_string(count));
    if (!shards.emplace(s.index, dir).second)
      throw_input_error(path, "shard",
                        "shard " + std::to_string(s.index) + " given twice (also " + shards[s.index] + ")");
    std::vector<BenchRow> part = read_runs_csv(dir + "/" + bench_files::kRuns);
    if (c.verify) attach_verified(dir + "/" + bench_files::kVerified, part);
    rows.insert(rows.end(), part.begin(), part.end());
  }
  for (int i = 0; i < count; ++i)
    if (!shards.count(i))
      throw_input_error("", "--merge",
                        "shard " + std::to_string(i) + "/" + std::to_string(count) + " missing");

  // The unsharded run's order: solver, method, task position, run (as run_benchmark lays out its jobs).
  auto position = [](const std::vector<std::string>& v, const std::string& x) {
    return static_cast<int>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  std::map<int, int> task_position;
  for (std::size_t i = 0; i < c.tasks.size(); ++i) task_position.emplace(c.tasks[i], static_cast<int>(i));
  using Key = std::tuple<int, int, int, int>;
  std::map<Key, BenchRow> ordered;
  for (const BenchRow& r : rows) {
    const Key key{position(c.solvers, r.solver), position(c.methods, r.method),
                  task_position.count(r.task) ? task_position[r.task] : -1, r.run};
    if (std::get<0>(key) == static_cast<int>(c.solvers.size()) ||
        std::get<1>(key) == static_cast<int>(c.methods.size()) || std::get<2>(key) < 0 || r.run < 0 ||
        r.run >= c.runs)
      throw_input_error("", "--merge",
                        "row " + r.method + " (" + r.solver + ") task " + std::to_string(r.task) + " run " +
                            std::to_string(r.run) + " is not in this configuration");
    if (!ordered.emplace(key, r).second)
      throw_input_error("", "--merge",
                        "row " + r.method + " (" + r.solver + ") task " + std::to_string(r.task) + " run " +
                            std::to_string(r.run) + " appears in two shards");
  }
  const std::size_t expected = c.solvers.size() * c.methods.size() * c.tasks.size() * c.runs;
  if (ordered.size() != expected)
    throw_input_error(
        "", "--merge",
        std::to_string(ordered.size()) + " rows, the configuration has " + std::to_string(expected));
  std::vector<BenchRow> out;
  for (auto& [key, r] : ordered) out.push_back(std::move(r));
  return out;
}

}  // namespace knotspan::cli
