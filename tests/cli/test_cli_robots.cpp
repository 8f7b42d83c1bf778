// `--robot <short name>` for the shipped robots, task files that name their robot, and a 7-joint plan through
// the real executable.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "support/test_paths.hpp"

namespace {

struct Output {
  int code = -1;
  std::string text;  // stdout + stderr
};

Output knotspan_cli(const std::string& args) {
  // Runs in a scratch folder (plan writes renders/... there); scenes/ and models/ resolve through a link.
  const std::string dir = knotspan::test::temp_dir("cli_robots");
  const std::string cmd = "cd " + dir + " && ln -sfn " + knotspan::test::source_path("scenes") +
                          " scenes && " + knotspan::test::binary_path("apps/knotspan") + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Output r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.text += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(CliRobots, ShortNameLoadsTheShippedRobot) {
  Output r = knotspan_cli(
      "info --robot ur10e --scene scenes/bookshelf.yaml --tasks scenes/bookshelf_tasks_ur10e.yaml --task 3");
  EXPECT_EQ(r.code, 0) << r.text;
  EXPECT_NE(r.text.find("robot ur10e"), std::string::npos) << r.text;
}

TEST(CliRobots, UnknownShortNameListsTheShippedOnes) {
  Output r = knotspan_cli("plan --robot ur99e");
  EXPECT_EQ(r.code, 2) << r.text;
  for (const char* part : {"--robot", "unknown robot 'ur99e'", "panda", "ur10e", "ur16e", "ur3e", "ur5e"})
    EXPECT_NE(r.text.find(part), std::string::npos) << part << "\n" << r.text;
}

TEST(CliRobots, TaskFileForAnotherRobotIsBadInput) {
  Output r = knotspan_cli(
      "info --robot ur5e --scene scenes/bookshelf.yaml --tasks scenes/bookshelf_tasks_ur10e.yaml");
  EXPECT_EQ(r.code, 2) << r.text;
  EXPECT_NE(r.text.find("for robot 'ur10e', not 'ur5e'"), std::string::npos) << r.text;
}

TEST(CliRobots, SevenJointPandaPlans) {
  Output r = knotspan_cli(
      "plan --robot panda --scene scenes/tabletop.yaml --tasks scenes/tabletop_tasks_panda.yaml --task 0 "
      "--json");
  EXPECT_EQ(r.code, 0) << r.text;
  EXPECT_NE(r.text.find("\"success\": true"), std::string::npos) << r.text;
}

// info says whether the robot's jerk and torque rate are limited: the shipped Panda's libfranka limits, and
// none for a UR.
TEST(CliRobots, InfoSaysWhetherJerkIsLimited) {
  Output panda = knotspan_cli(
      "info --robot panda --scene scenes/tabletop.yaml --tasks scenes/tabletop_tasks_panda.yaml --task 0");
  EXPECT_EQ(panda.code, 0) << panda.text;
  EXPECT_NE(panda.text.find("jerk limits (rad/s^3, planned and verified): panda_joint1 7500 panda_joint2 3750"),
            std::string::npos)
      << panda.text;
  EXPECT_NE(panda.text.find("torque-rate limits (N m/s, planned and verified): panda_joint1 1000"),
            std::string::npos)
      << panda.text;
  Output ur = knotspan_cli(
      "info --robot ur10e --scene scenes/bookshelf.yaml --tasks scenes/bookshelf_tasks_ur10e.yaml --task 0");
  EXPECT_EQ(ur.code, 0) << ur.text;
  EXPECT_NE(ur.text.find("jerk limits: none"), std::string::npos) << ur.text;
  EXPECT_NE(ur.text.find("torque-rate limits: none"), std::string::npos) << ur.text;
}

}  // namespace
