// --robust through the CLI: plan records the spec in trajectory.json (canonical text) and in the plan's notes
// (so every report names it), a plan without it records null, and bench records it in its configuration
// and summary.
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace knotspan::test {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Robust, PlanAndBenchRecordTheSpecTheyHeld) {
  const std::string dir = temp_dir("cli_robust");
  CliResult p = run_knotspan("plan --task 3 --robust payload=0..5,inertia=0.1 --out " + dir + "/robust");
  ASSERT_EQ(p.code, 0) << p.out;
  const nlohmann::json t = read_json(dir + "/robust/trajectory.json");
  EXPECT_EQ(t["robust"], "payload=0..5,com=0.1,inertia=0.1");
  bool noted = false;
  for (const auto& note : t["notes"]) noted |= contains(note.get<std::string>(), "robust: torque rows hold");
  EXPECT_TRUE(noted) << t["notes"];
  EXPECT_TRUE(t["success"].get<bool>());

  CliResult bare = run_knotspan("plan --task 3 --out " + dir + "/bare");
  ASSERT_EQ(bare.code, 0) << bare.out;
  const nlohmann::json u = read_json(dir + "/bare/trajectory.json");
  EXPECT_TRUE(u["robust"].is_null());
  // The heavier set costs time.
  EXPECT_GE(t["duration_s"].get<double>(), u["duration_s"].get<double>() * (1 - 1e-3));
  // The recorded plan still verifies (the record's schema knows the field).
  EXPECT_EQ(run_knotspan("verify " + dir + "/robust/trajectory.json --no-plot").code, 0);

  CliResult b = run_knotspan("bench --guess default --methods spdup3 --runs 1 --tasks 3 --robust inertia=0.1 --out " +
                             dir + "/bench");
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_TRUE(contains(read_text(dir + "/bench/summary.md"), "- robust: torque rows hold for every plant of inertia=0.1"));
}

}  // namespace
}  // namespace knotspan::test
