// The real `knotspan` executable: exit codes, one-line errors naming the file/field/value, and no partial
// outputs on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "support/test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using knotspan::test::binary_path;
using knotspan::test::source_path;
using knotspan::test::temp_dir;

struct Result {
  int code = -1;
  std::string out;  // stdout + stderr
};

Result run(const std::string& args) {
  const std::string cmd =
      "cd " + temp_dir("cli_cwd") + " && " + binary_path("apps/knotspan") + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Result r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

constexpr int kBadInput = 2, kNoPlan = 3, kFailedVerification = 4;

void expect_bad_input(const std::string& args, const std::string& part) {
  const std::string out = temp_dir("cli_out") + "/never";
  Result r = run(args + " --out " + out);
  EXPECT_EQ(r.code, kBadInput) << args << "\n" << r.out;
  EXPECT_NE(r.out.find(part), std::string::npos) << args << "\n" << r.out;
  EXPECT_FALSE(fs::exists(out)) << "partial outputs for: " << args;
}

std::string broken_copy(const std::string& file, const std::string& from, const std::string& to) {
  const std::string dir = temp_dir("cli_files");
  for (const char* f : {"models/ur5e.urdf", "models/ur5e.srdf", "models/ur5e.collision.yaml",
                        "scenes/kitchen.yaml", "scenes/kitchen_tasks.yaml"})
    fs::copy_file(source_path(f), dir + "/" + fs::path(f).filename().string());
  std::ifstream in(dir + "/" + file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto pos = text.find(from);
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  std::ofstream(dir + "/" + file) << text;
  return dir;
}

TEST(Cli, HelpExitsZeroOnEverySubcommand) {
  for (const char* sub : {"", "plan", "plan-and-verify", "verify", "render", "bench", "info"}) {
    Result r = run(std::string(sub) + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("--"), std::string::npos) << sub;
  }
}

TEST(Cli, UnknownFlagAndSubcommand) {
  expect_bad_input("plan --frobnicate", "--frobnicate");
  Result r = run("teleport");
  EXPECT_EQ(r.code, kBadInput);
  EXPECT_NE(r.out.find("teleport"), std::string::npos) << r.out;
}

TEST(Cli, MissingAndMalformedFiles) {
  expect_bad_input("plan --robot /nonexistent/robot.urdf", "/nonexistent/robot.urdf");
  expect_bad_input("plan --scene /nonexistent/scene.yaml", "/nonexistent/scene.yaml");
  expect_bad_input("plan --tasks /nonexistent/tasks.yaml", "/nonexistent/tasks.yaml");
  std::string d = broken_copy("ur5e.urdf", "</robot>", "");
  expect_bad_input("plan --robot " + d + "/ur5e.urdf", "malformed URDF");
  d = broken_copy("ur5e.srdf", "link1=\"wrist_1_link\"", "link1=\"wrist_7_link\"");
  expect_bad_input("plan --robot " + d + "/ur5e.urdf", "unknown link 'wrist_7_link'");
  d = broken_copy("ur5e.collision.yaml", "radius: 0.09}", "radius: big}");
  expect_bad_input("plan --robot " + d + "/ur5e.urdf", "capsules[0].radius");
  d = broken_copy("kitchen.yaml", "half_extents: [0.36029, 0.06, 0.36242]",
                  "half_extents: [0.36029, -0.06, 0.36242]");
  expect_bad_input("plan --scene " + d + "/kitchen.yaml", "obstacles[0].half_extents");
  d = broken_copy("kitchen_tasks.yaml", "start0: {q: [1.94822,", "start0: {q: [");
  expect_bad_input("plan --tasks " + d + "/kitchen_tasks.yaml", "expected 6 joint values, got 5");
}

TEST(Cli, BadJointVectors) {
  const std::string goal = " --goal 2.5825,0.07,-0.3892,0.3196,0.9927,-3.17328";
  expect_bad_input("plan --start 1,2,3" + goal, "--start: expected 6 comma-separated values, got 3");
  expect_bad_input("plan --start 1.94822,nan,-0.0255,-0.4484,0.3704,-3.1288" + goal, "not finite");
  expect_bad_input("plan --start 1.94822,0.4736,4.0,-0.4484,0.3704,-3.1288" + goal,
                   "position of elbow_joint = 4");
  expect_bad_input(
      "plan --start 1.94822,0.4736,-0.0255,-0.4484,0.3704,-3.1288 --start-velocity 0,0,0,0,5,0" + goal,
      "velocity of wrist_2_joint = 5");
  expect_bad_input("plan --start 1,x,3,4,5,6" + goal, "'x' is not a number");
  expect_bad_input("plan --task 64", "--task: 64 is out of range");
}

TEST(Cli, StartInCollisionNamesTheLinkAndTheObstacle) {
  // At 85 % of the straight line start0 -> goal1 the arm is 7 cm deep inside an obstacle.
  const double s0[6] = {1.94822, 0.473555, -0.0255247, -0.448375, 0.370356, -3.12883};
  const double g1[6] = {0.1706, -2.534, -1.2649, -2.4857, -1.4118, 2.9011};
  std::string q;
  for (int j = 0; j < 6; ++j) q += (j ? "," : "") + std::to_string(s0[j] + 0.85 * (g1[j] - s0[j]));
  Result r = run("plan --start " + q + " --goal 2.5825,0.07,-0.3892,0.3196,0.9927,-3.17328 --out " +
                 temp_dir("c") + "/x");
  EXPECT_EQ(r.code, kBadInput) << r.out;
  EXPECT_NE(r.out.find("is in collision"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obstacle '"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(link "), std::string::npos) << r.out;
}

TEST(Cli, BadProblemSizes) {
  expect_bad_input("plan -K 6", "K: must be at least 7");
  expect_bad_input("plan --degree 5 -K 5", "K: must be at least");
  expect_bad_input("plan --samples-per-span 0", "samples per span: must be positive");
  expect_bad_input("plan --samples-per-span -3", "samples per span: must be positive");
  expect_bad_input("plan --method fastest", "unknown method 'fastest'");
  expect_bad_input("bench --tasks 3-1", "reversed");
  expect_bad_input("bench --replan -0.1", "--replan: must be positive");
  expect_bad_input("bench --attempt-threads 0", "--attempt-threads: must be positive");
  expect_bad_input("plan --attempt-threads 0", "--attempt-threads: must be positive");
}

TEST(Cli, PlanWritesTrajectoryFilesAndJsonSummary) {
  const std::string out = temp_dir("cli_plan") + "/task11";
  Result r = run("plan --task 11 --json --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto json_start = r.out.find('{');
  ASSERT_NE(json_start, std::string::npos);
  nlohmann::json j = nlohmann::json::parse(r.out.substr(json_start));
  EXPECT_TRUE(j["plan"]["success"].get<bool>());
  EXPECT_GT(j["plan"]["duration_s"].get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(out + "/trajectory.json"));
  std::ifstream csv(out + "/trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,shoulder_pan_joint_q,", 0), 0u) << header;
  EXPECT_NE(header.find("wrist_3_joint_qdd"), std::string::npos);
}

TEST(Cli, NoFeasiblePlanWritesNothingAndSaysWhy) {
  const std::string out = temp_dir("cli_noplan") + "/x";
  Result r = run("plan --task 5 --guess paper --max-evaluations 2 --restarts 0 --out " + out);
  EXPECT_EQ(r.code, kNoPlan) << r.out;
  EXPECT_NE(r.out.find("worst constraint"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// --restoration is obeyed where it acts (the sqp with the paper guess; the plan's notes say what it did) and
// rejected, naming the flag, where it cannot (an explicit ipopt never goes silently unused).
TEST(Cli, RestorationIsObeyedOrRejected) {
  const std::string out = temp_dir("cli_restore");
  for (const std::string& args : {std::string("--restoration ipopt"), std::string("--restoration ipopt --guess paper"),
                                  std::string("--restoration ipopt --guess paper --solver slsqp"),
                                  std::string("--restoration ipopt --guess paper --solver sqp --plain"),
                                  std::string("--restoration bogus --guess paper --solver sqp")}) {
    Result r = run("plan --task 0 " + args + " --out " + out + "/rejected");
    EXPECT_EQ(r.code, kBadInput) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("--restoration"), std::string::npos) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out + "/rejected")) << args;
  }
  Result r = run("plan --task 42 --guess paper --solver sqp --seed 5667822086771387861 --restoration ipopt --json --out " +
                 out + "/restored");
  ASSERT_EQ(r.code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  bool said = false;
  for (const auto& n : j["plan"]["notes"]) said = said || n.get<std::string>().find("restoration: ") == 0;
  EXPECT_TRUE(said) << j["plan"]["notes"].dump();
  Result none = run("plan --task 42 --guess paper --solver sqp --seed 5667822086771387861 --restoration none --out " +
                    out + "/none");
  EXPECT_EQ(none.code, kNoPlan) << none.out;
}

TEST(Cli, VerifyOfASpedUpTrajectoryFailsAndKeepsTheEvidence) {
  const std::string out = temp_dir("cli_verify") + "/t";
  ASSERT_EQ(run("plan --task 11 --out " + out).code, 0);
  nlohmann::json j;
  std::ifstream(out + "/trajectory.json") >> j;
  j["duration_s"] = j["duration_s"].get<double>() / 1.6;
  std::ofstream(out + "/fast.json") << j.dump();
  Result r = run("verify " + out + "/fast.json");
  EXPECT_EQ(r.code, kFailedVerification) << r.out;
  EXPECT_NE(r.out.find("FAILED in MuJoCo"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out + "/verify.json"));
  EXPECT_TRUE(fs::exists(out + "/verify.csv"));
  // A malformed trajectory is bad input.
  std::ofstream(out + "/broken.json") << "{\"degree\": 5, \"num_control_points\": 16}";
  Result b = run("verify " + out + "/broken.json");
  EXPECT_EQ(b.code, kBadInput) << b.out;
  EXPECT_NE(b.out.find("knots: missing required field"), std::string::npos) << b.out;
}

}  // namespace

namespace {

// runs.csv without the timing columns (compute_s, gradient_s, constraint_s, solver_s, and qp_s when present).
std::vector<std::string> results_without_timing(const std::string& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    std::string kept;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if ((i < 6 || i > 9) && !(i == 15 && cells.size() >= 16)) kept += cells[i] + ",";
    rows.push_back(kept);
  }
  return rows;
}

TEST(Cli, BenchResultsDoNotDependOnTheThreadCount) {
  const std::string dir = temp_dir("cli_bench");
  const std::string common = "bench --methods spdup3 --tasks 8,40,41 --runs 2 --seed 5 --guess paper";
  ASSERT_EQ(run(common + " --threads 1 --out " + dir + "/t1").code, 0);
  ASSERT_EQ(run(common + " --threads 2 --out " + dir + "/t2").code, 0);
  const auto a = results_without_timing(dir + "/t1/runs.csv"),
             b = results_without_timing(dir + "/t2/runs.csv");
  ASSERT_EQ(a.size(), 7u);  // header + 3 tasks x 2 runs
  EXPECT_EQ(a, b);
  EXPECT_TRUE(fs::exists(dir + "/t1/summary.md"));
  EXPECT_TRUE(fs::exists(dir + "/t1/compute_time.png"));
}

TEST(Cli, SqpBenchResultsDoNotDependOnTheThreadCount) {
  const std::string dir = temp_dir("cli_bench_sqp");
  const std::string common =
      "bench --methods spdup3 --tasks 8,40 --runs 2 --seed 5 --guess default --solver slsqp,sqp";
  ASSERT_EQ(run(common + " --threads 1 --out " + dir + "/t1").code, 0);
  ASSERT_EQ(run(common + " --threads 2 --out " + dir + "/t2").code, 0);
  const auto a = results_without_timing(dir + "/t1/runs.csv"),
             b = results_without_timing(dir + "/t2/runs.csv");
  ASSERT_EQ(a.size(), 9u);  // header + 2 solvers x 2 tasks x 2 runs
  EXPECT_EQ(a, b);
  int sqp_rows = 0;
  for (const std::string& row : a) sqp_rows += row.find(",sqp,") != std::string::npos;
  EXPECT_EQ(sqp_rows, 4);
}

TEST(Cli, ReplanBenchmarkComparesColdAndWarmStarts) {
  const std::string dir = temp_dir("cli_replan");
  Result r = run("bench --methods spdup3 --tasks 11 --runs 1 --replan 0.05 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto rows = results_without_timing(dir + "/replan.csv");
  ASSERT_EQ(rows.size(), 2u);  // header + one re-plan
  EXPECT_NE(r.out.find("| success | 100% | 100% |"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/replan.md"));
}

}  // namespace
