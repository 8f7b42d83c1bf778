// verify --plant through the CLI: plant.json names what it judged (the trajectory file with its hash, the model
// files, the payload), counts the nominal plant, the corners and the samples, and the exit code says whether
// every run passed (0) or some failed (4); a new plan in the folder removes the older study.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"

namespace knotspan::test {
namespace {

TEST(PlantCli, PlantJsonNamesWhatItJudgedAndTheExitCodeSaysWhetherEveryRunPassed) {
  const std::string dir = temp_dir("cli_plant");
  ASSERT_EQ(run_knotspan("plan --task 5 --out " + dir).code, 0);
  const std::string traj = dir + "/trajectory.json";
  // Encoder noise of 1e-7 rad changes nothing a robot stops on: every run passes.
  const CliResult quiet = run_knotspan("verify " + traj + " --plant noise=1e-7 --samples 3 --no-margins");
  EXPECT_EQ(quiet.code, 0) << quiet.out;
  nlohmann::json j = read_json(dir + "/plant.json");
  EXPECT_EQ(j["runs"], 1 + 1 + 3);  // no axis varies: the one corner is the fixed plant
  EXPECT_TRUE(j["all_passed"].get<bool>());
  EXPECT_EQ(j["trajectory"]["path"], std::filesystem::absolute(traj).lexically_normal().string());
  EXPECT_EQ(j["trajectory"]["hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_NE(j["models"]["robot"].dump().find("ur5e.urdf"), std::string::npos) << j["models"];
  EXPECT_EQ(j["payload"], "none declared");
  EXPECT_EQ(j["controller"], "torque");
  EXPECT_EQ(j["tracking"], "clearance");
  EXPECT_TRUE(j["max_tcp_tracking_error_m"].is_null());
  // The clearance rule decides collisions itself: no contacts simulated, so no contact distance to report.
  EXPECT_FALSE(j["contacts_simulated"].get<bool>());
  EXPECT_TRUE(j["nominal"]["min_contact_distance_m"].is_null());
  EXPECT_GT(j["nominal"]["cpu_s"].get<double>(), 0.0);
  EXPECT_GE(j["cpu_s"].get<double>(), j["nominal"]["cpu_s"].get<double>());
  EXPECT_NE(quiet.out.find("tracking         every shape's deviation below the clearance"), std::string::npos) << quiet.out;
  // An undeclared 5 kg breaks the 1 mm TCP bound of --tracking tcp: exit 4, the study kept as evidence.
  const CliResult heavy =
      run_knotspan("verify " + traj + " --plant payload=5 --samples 0 --no-margins --tracking tcp");
  EXPECT_EQ(heavy.code, 4) << heavy.out;
  j = read_json(dir + "/plant.json");
  EXPECT_EQ(j["tracking"], "tcp");
  EXPECT_EQ(j["max_tcp_tracking_error_m"], 1e-3);
  EXPECT_TRUE(j["contacts_simulated"].get<bool>());
  EXPECT_TRUE(j["corners"][0]["min_contact_distance_m"].is_number());
  EXPECT_FALSE(j["all_passed"].get<bool>());
  EXPECT_EQ(j["corners"][0]["first_violation"]["check"], "tcp_tracking") << j["corners"][0];
  // A new plan makes the study stale.
  ASSERT_EQ(run_knotspan("plan --task 5 --out " + dir).code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/plant.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/plant.csv"));
}

}  // namespace
}  // namespace knotspan::test
