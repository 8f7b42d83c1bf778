// `knotspan bench` with several solvers and methods: each (task, run) is planned by every method and solver
// before the next one starts (so a core that changes speed slows every compared solver alike), and runs.csv
// keeps its order (solver, method, task, run).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"

namespace {

using knotspan::test::run_knotspan;
using knotspan::test::temp_dir;

TEST(BenchOrder, SolversAndMethodsTakeTurnsRunByRunAndRunsCsvKeepsItsOrder) {
  const std::string dir = temp_dir("bench_order");
  const auto r = run_knotspan("bench --methods spdup3,analytic --solver slsqp,sqp --tasks 3,8 --runs 2 --guess paper "
                              "--max-evaluations 15 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  // Progress lines "(method solver task T run R: ...)" in the order the runs finished (one thread).
  const std::regex progress(R"(\((\w+) (\w+) task (\d+) run (\d+):)");
  std::vector<std::string> ran;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), progress); it != std::sregex_iterator(); ++it)
    ran.push_back((*it)[3].str() + "/" + (*it)[4].str() + " " + (*it)[1].str() + " " + (*it)[2].str());
  const std::vector<std::string> expected_ran = {
      "3/0 spdup3 slsqp", "3/0 spdup3 sqp", "3/0 analytic slsqp", "3/0 analytic sqp",
      "3/1 spdup3 slsqp", "3/1 spdup3 sqp", "3/1 analytic slsqp", "3/1 analytic sqp",
      "8/0 spdup3 slsqp", "8/0 spdup3 sqp", "8/0 analytic slsqp", "8/0 analytic sqp",
      "8/1 spdup3 slsqp", "8/1 spdup3 sqp", "8/1 analytic slsqp", "8/1 analytic sqp"};
  EXPECT_EQ(ran, expected_ran);
  std::ifstream csv(dir + "/runs.csv");
  std::vector<std::string> rows;
  std::string line;
  std::getline(csv, line);  // header: method,task,run,...,solver (column 15)
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::string cell;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');) cells.push_back(cell);
    ASSERT_GT(cells.size(), 14u) << line;
    rows.push_back(cells[14] + " " + cells[0] + " " + cells[1] + "/" + cells[2]);
  }
  const std::vector<std::string> expected_rows = {
      "slsqp spdup3 3/0", "slsqp spdup3 3/1", "slsqp spdup3 8/0", "slsqp spdup3 8/1",
      "slsqp analytic 3/0", "slsqp analytic 3/1", "slsqp analytic 8/0", "slsqp analytic 8/1",
      "sqp spdup3 3/0", "sqp spdup3 3/1", "sqp spdup3 8/0", "sqp spdup3 8/1",
      "sqp analytic 3/0", "sqp analytic 3/1", "sqp analytic 8/0", "sqp analytic 8/1"};
  EXPECT_EQ(rows, expected_rows);
}

}  // namespace
