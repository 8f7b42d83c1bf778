// Class of defect: a --robust spec (robust_set.hpp) that names no set of plants, or one the planner cannot honour,
// planned anyway (an unknown key ignored, a reversed range read as empty, a fraction of 1 or more letting a
// mass vanish, friction and headroom that leave a joint no torque, a declared payload outside the range).
// Rule: parse_robust_spec and check_robust_spec (beside RobustSpec) refuse every such spec before any file is
// read, robust_set() refuses what needs the robot (friction and headroom against each torque limit, the
// declared payload) before planning: bad input, exit 2, one line naming --robust (or robust) and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "planner/robot/robust_set.hpp"
#include "planner/util/errors.hpp"
#include "support/input_error_message.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string spec, names;
};

const std::vector<Case>& bad_specs() {
  static const std::vector<Case> cases = {
      {"", "is empty"},
      {"mass=0..5", "unknown key 'mass'"},
      {"payload=0..5,payload=1..2", "'payload' is given twice"},
      {"payload=5..0", "payload=5..0 is not a range"},
      {"payload=-1..5", "payload=-1..5 is not a range"},
      {"payload=0..1e9", "is not a range"},
      {"payload=0-5", "is not a range LO..HI"},
      {"payload=0..x", "payload='x'"},
      {"payload=0..nan", "payload='nan'"},
      {"payload=0..5,com=-0.1", "com=-0.1 is outside"},
      {"payload=0..5,com=100", "com=100 is outside"},
      {"com=0.1", "com= needs payload="},
      {"inertia=1", "inertia=1 is outside [0, 1)"},
      {"inertia=-0.1", "inertia=-0.1 is outside"},
      {"inertia=0.1,", "ends in a comma"},
      {"inertia", "is not KEY=VALUE"},
      {"friction=-1", "friction=-1 is outside"},
      {"headroom=1", "headroom=1 is outside [0, 1)"},
      {"inertia=0", "asks for no uncertainty"},
  };
  return cases;
}

TEST(BadInputRobustSpec, EveryBadSpecIsRefusedByTheParserNamingTheKey) {
  for (const Case& c : bad_specs()) {
    const std::string m = message_of([&] { parse_robust_spec(c.spec, "--robust"); });
    EXPECT_NE(m.find("--robust"), std::string::npos) << c.spec << ": " << m;
    EXPECT_NE(m.find(c.names), std::string::npos) << c.spec << ": " << m;
  }
  // And the parser's good specs read back from their canonical text.
  for (const std::string good : {"payload=0..5", "payload=0..5,inertia=0.1", "payload=1..2,com=0.05,friction=2",
                                 "inertia=0.2,headroom=0.1", "friction=0.5"}) {
    const RobustSpec s = parse_robust_spec(good, "--robust");
    EXPECT_EQ(parse_robust_spec(robust_spec_text(s), "--robust"), s) << good;
  }
}

TEST(BadInputRobustSpec, TheCliRefusesABadSpecBeforeReadingAFileAndWritesNothing) {
  const std::string out = temp_dir("robust_spec") + "/never";
  for (const Case& c : bad_specs()) {
    if (c.spec.empty()) continue;  // an empty value is CLI11's to refuse
    for (const std::string command : {"plan", "bench"}) {
      const CliResult r =
          run_knotspan(command + " --robust '" + c.spec + "' --scene /nonexistent/scene.yaml --out " + out);
      EXPECT_EQ(r.code, 2) << command << " " << c.spec << "\n" << r.out;
      EXPECT_NE(r.out.find("--robust: "), std::string::npos) << c.spec << "\n" << r.out;
      EXPECT_NE(r.out.find(c.names), std::string::npos) << c.spec << "\n" << r.out;
      EXPECT_EQ(r.out.find("/nonexistent/"), std::string::npos) << "a file was read first: " << r.out;
      EXPECT_FALSE(fs::exists(out));
    }
  }
}

TEST(BadInputRobustSpec, ASpecTheRobotCannotHonourIsRefusedBeforePlanning) {
  const std::string out = temp_dir("robust_robot") + "/never";
  const std::vector<Case> cases = {
      // The UR5e's wrist joints have 28 N m: 30 N m of friction leaves them nothing.
      {"--robust friction=30", "leave no torque at joint wrist_1_joint"},
      {"--robust headroom=0.5,friction=14", "leave no torque at joint wrist_1_joint"},
      // A declared payload outside the range would make the plan for another payload.
      {"--payload 3 --robust payload=0..2", "the declared payload's 3 kg is outside payload=0..2"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_knotspan("plan --task 3 " + c.spec + " --out " + out);
    EXPECT_EQ(r.code, 2) << c.spec << "\n" << r.out;
    EXPECT_NE(r.out.find("robust: "), std::string::npos) << c.spec << "\n" << r.out;
    EXPECT_NE(r.out.find(c.names), std::string::npos) << c.spec << "\n" << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << c.spec;
  }
}

}  // namespace
}  // namespace knotspan::test
