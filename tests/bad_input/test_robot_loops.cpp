// Class of defect: a robot description whose joints do not form a tree. A fixed joint from tool0 back to
// shoulder_link made every walk of urdfdom's tree endless (13 GB after 2 min in info, verify and Python's
// Robot() alike).
// The rule: before anything walks the tree, its joints are checked to form one (each link the child of at
// most one joint, none its own parent, every child link below the root), in one pass and one bounded walk;
// anything else is exit 2 naming the link and joints.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "cli/cli_support.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {
namespace {

struct LoopCase {
  const char* name;
  const char* joints;    // inserted before </robot>
  const char* expected;  // part of the message
};

const LoopCase kCases[] = {
    {"back_to_the_shoulder",
     R"(<joint name="loop_back" type="fixed"><parent link="tool0"/><child link="shoulder_link"/></joint>)",
     "link 'shoulder_link': is the child of two joints, 'loop_back' and 'shoulder_pan_joint': a kinematic "
     "loop"},
    {"detached_cycle",
     R"(<link name="a"/><link name="b"/>
        <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint>)",
     "is not below the root link 'base_link': its joints form a loop detached from the tree"},
    {"own_parent",
     R"(<link name="c"/><joint name="cc" type="fixed"><parent link="c"/><child link="c"/></joint>)",
     "joint 'cc': its parent and child are the same link 'c'"},
};

std::string robot_with(const LoopCase& c) {
  const std::string dir = test::model_copies(std::string("loops_") + c.name);
  test::edit_file(dir + "/ur5e.urdf", "</robot>", std::string(c.joints) + "\n</robot>");
  return dir;
}

TEST(BadInputRobotLoops, EveryNonTreeIsAnInputErrorNamingTheJoint) {
  for (const LoopCase& c : kCases) {
    const std::string dir = robot_with(c);
    try {
      RobotModel::load(dir + "/ur5e.urdf");
      ADD_FAILURE() << c.name << ": loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << c.name << ": " << e.what();
    }
  }
}

TEST(BadInputRobotLoops, InfoAndVerifyRefuseItAtOnce) {
  const LoopCase& c = kCases[0];
  const std::string dir = robot_with(c);
  const auto t0 = std::chrono::steady_clock::now();
  const test::CliResult info = test::run_knotspan("info --robot " + dir + "/ur5e.urdf");
  EXPECT_EQ(info.code, 2) << info.out;
  EXPECT_NE(info.out.find(c.expected), std::string::npos) << info.out;
  const test::CliResult verify = test::run_knotspan("verify --no-plot --robot " + dir + "/ur5e.urdf --csv " +
                                                    test::source_path("fuzz/corpus/trajectory/truncated"));
  EXPECT_EQ(verify.code, 2) << verify.out;
  EXPECT_NE(verify.out.find(c.expected), std::string::npos) << verify.out;
  // Bounded: each refusal is one parse and one walk (the loop ran out of memory without ending before). The
  // allowance is for a loaded machine and a sanitizer build; an endless walk never meets it.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
}

}  // namespace
}  // namespace knotspan
