// The plan's status, KKT certificate and duration bound reach every output: `plan --json`, trajectory.json
// (the same numbers), the human report, and the benchmark's runs.csv and summary.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace {

using knotspan::test::read_json;
using knotspan::test::read_text;
using knotspan::test::run_knotspan;
using knotspan::test::temp_dir;

nlohmann::json plan_json(const std::string& out) {
  const auto start = out.find('{');
  return start == std::string::npos ? nlohmann::json() : nlohmann::json::parse(out.substr(start));
}

TEST(PlanStatusCli, JsonFileAndReportAgree) {
  const std::string dir = temp_dir("status_cli") + "/t0";
  const auto r = run_knotspan("plan --task 0 --json --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json p = plan_json(r.out)["plan"];
  const std::string status = p["status"].get<std::string>();
  EXPECT_TRUE(status == "OPTIMAL" || status == "FEASIBLE") << status;
  ASSERT_TRUE(p["kkt"].is_object()) << p.dump();
  EXPECT_EQ(p["kkt"]["holds"].get<bool>(), status == "OPTIMAL");
  EXPECT_EQ(p["kkt"]["stationarity_tol"].get<double>(), 1e-4);
  EXPECT_LE(p["kkt"]["primal"].get<double>(), p["kkt"]["primal_tol"].get<double>());
  const double T = p["duration_s"].get<double>(), lb = p["duration_lower_bound"]["lower_s"].get<double>();
  EXPECT_GT(lb, 0.0);
  EXPECT_GE(T, lb);
  EXPECT_NEAR(p["duration_ratio"].get<double>(), T / lb, 1e-12);
  EXPECT_FALSE(p["restoration_used"].get<bool>());
  const nlohmann::json file = read_json(dir + "/trajectory.json");
  for (const char* k : {"status", "kkt", "duration_lower_bound", "duration_ratio", "restoration_used"})
    EXPECT_EQ(file[k], p[k]) << k;

  const auto human = run_knotspan("plan --task 0 --out " + dir + "_human");
  ASSERT_EQ(human.code, 0) << human.out;
  EXPECT_NE(human.out.find("status           " + status), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("stationarity"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("T / T_lb"), std::string::npos) << human.out;
}

TEST(PlanStatusCli, BenchRunsCsvAndSummaryCarryTheStatus) {
  const std::string dir = temp_dir("status_bench");
  const auto r = run_knotspan("bench --guess default --methods spdup3 --tasks 0,9 --runs 1 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream csv(dir + "/runs.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",status,kkt_stationarity,kkt_complementarity,kkt_primal,duration_lb_s,duration_ratio,"
                        "restoration_used"),
            std::string::npos)
      << header;
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    return c;
  };
  const std::vector<std::string> names = cells(header);
  auto at = [&](const char* name) { return std::find(names.begin(), names.end(), name) - names.begin(); };
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    const std::vector<std::string> c = cells(line);
    ASSERT_EQ(c.size(), names.size()) << line;
    const std::string status = c[at("status")];
    EXPECT_EQ(c[at("success")] == "1", status == "OPTIMAL" || status == "FEASIBLE") << line;
    EXPECT_GE(std::stod(c[at("duration_s")]), std::stod(c[at("duration_lb_s")])) << line;
  }
  EXPECT_EQ(rows, 2);
  const std::string summary = read_text(dir + "/summary.md");
  EXPECT_NE(summary.find("OPTIMAL / FEASIBLE"), std::string::npos);
  EXPECT_NE(summary.find("T / T_lb"), std::string::npos);
}

}  // namespace
