#include "bench_page.hpp"

#include <map>
#include <nlohmann/json.hpp>

#include "bench_summary.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/version.hpp"
#include "sim/html_page.hpp"
#include "sim/page_assets.hpp"

namespace knotspan::cli {

std::string bench_page_text(const std::vector<BenchRow>& rows, const BenchConfig& c, const LoadedWorld& world) {
  struct Group {
    std::vector<double> compute, duration_ok;
    int n = 0, ok = 0;
  };
  std::map<std::string, Group> groups;
  nlohmann::json data_rows = nlohmann::json::array();
  for (const BenchRow& r : rows) {
    const std::string label = column_label(c, r.method, r.solver);
    Group& g = groups[label];
    ++g.n;
    g.ok += r.success;
    g.compute.push_back(r.compute_s);
    if (r.success) g.duration_ok.push_back(r.duration_s);
    data_rows.push_back({{"group", label},
                         {"task", r.task},
                         {"run", r.run},
                         {"success", r.success},
                         {"compute_s", r.compute_s},
                         {"duration_s", r.duration_s}});
  }
  std::string h = "<h1>knotspan benchmark: " + html_escape(world.world.scene().name) + ", " +
                  html_escape(world.world.robot().name) + "</h1>\n";
  h += "<p class=\"note\">" + std::to_string(rows.size()) + " runs: " + std::to_string(c.tasks.size()) +
       " task(s) x " + std::to_string(c.runs) + " run(s) per method and solver, seed " + std::to_string(c.seed) +
       "; machine " + html_escape(machine_description()) + "; knotspan " + html_escape(version()) +
       ". The figures are those of summary.md, from the rows of runs.csv.</p>\n";
  h += "<table class=\"grid\" id=\"summary\"><tr><th>method / solver</th><th>runs</th><th>success</th>"
       "<th>compute median [s]</th><th>q1 [s]</th><th>q3 [s]</th><th>p95 [s]</th>"
       "<th>median T of successful runs [s]</th></tr>\n";
  for (const std::string& label : column_labels(c)) {
    const auto it = groups.find(label);
    if (it == groups.end()) continue;
    const Group& g = it->second;
    h += "<tr><td>" + html_escape(label) + "</td><td class=\"num\">" + std::to_string(g.n) +
         "</td><td class=\"num\">" + number_text(100.0 * g.ok / std::max(1, g.n), 3) + " %</td>";
    for (double q : {0.5, 0.25, 0.75, 0.95}) h += "<td class=\"num\">" + number_text(quantile(g.compute, q), 3) + "</td>";
    h += "<td class=\"num\">" + (g.duration_ok.empty() ? std::string("-") : number_text(quantile(g.duration_ok, 0.5), 4)) +
         "</td></tr>\n";
  }
  h += "</table>\n";
  const nlohmann::json data = {{"format", "knotspan bench page 1"}, {"groups", column_labels(c)}, {"rows", data_rows}};
  return html_page_text("knotspan benchmark: " + world.world.scene().name, h, data.dump(), bench_page_assets());
}

}  // namespace knotspan::cli
