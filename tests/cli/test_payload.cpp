// A declared payload through the CLI: --payload and a scene's robot.payload load the joints, every report and
// trajectory.json name it, verify runs on the recorded payload and refuses another one unless forced, and bad
// values are the flag's error before any file is read.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;
constexpr int kOk = 0, kBadInput = 2;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Payload, PlanRecordsItVerifyRunsOnItAndRefusesAnother) {
  const std::string dir = temp_dir("cli_payload");
  const std::string out = dir + "/plan";
  CliResult p = run_knotspan("plan --task 11 --payload 2,0,0,0.05 --out " + out + " --json");
  ASSERT_EQ(p.code, kOk) << p.out;
  const nlohmann::json summary = nlohmann::json::parse(p.out.substr(p.out.find('{')));
  const nlohmann::json t = read_json(out + "/trajectory.json");
  EXPECT_EQ(t["payload"]["mass_kg"].get<double>(), 2.0);
  EXPECT_EQ(t["payload"]["center_of_mass_m"], nlohmann::json({0.0, 0.0, 0.05}));
  EXPECT_EQ(t["payload"]["inertia_kgm2"].size(), 6u);

  CliResult v = run_knotspan("verify " + out + "/trajectory.json --no-plot");
  EXPECT_EQ(v.code, kOk) << v.out;
  EXPECT_TRUE(contains(v.out, "payload 2 kg at [0, 0, 0.05] m (TCP frame)")) << v.out;
  EXPECT_TRUE(contains(v.out, "payload: recorded in")) << v.out;

  CliResult other = run_knotspan("verify " + out + "/trajectory.json --no-plot --payload 1 --out " + dir + "/v1");
  EXPECT_EQ(other.code, kBadInput) << other.out;
  EXPECT_TRUE(contains(other.out, "--payload: payload 1 kg at [0, 0, 0] m (TCP frame) is not the payload")) << other.out;
  EXPECT_FALSE(fs::exists(dir + "/v1"));
  CliResult forced =
      run_knotspan("verify " + out + "/trajectory.json --no-plot --payload 1 --force-model --out " + dir + "/v2");
  EXPECT_TRUE(contains(forced.out, "forced model: payload 1 kg")) << forced.out;

  // A plan without a payload records null, and a payload given to its verify is another model.
  CliResult bare = run_knotspan("plan --task 11 --out " + dir + "/bare");
  ASSERT_EQ(bare.code, kOk) << bare.out;
  EXPECT_TRUE(read_json(dir + "/bare/trajectory.json")["payload"].is_null());
  CliResult added = run_knotspan("verify " + dir + "/bare/trajectory.json --no-plot --payload 3");
  EXPECT_EQ(added.code, kBadInput) << added.out;
}

TEST(Payload, TheScenesPayloadLoadsTheRobotAndTheFlagReplacesItSayingSo) {
  const std::string dir = model_copies("cli_scene_payload");
  const std::string scene = dir + "/kitchen.yaml";
  edit_file(scene, "robot:\n", "robot:\n  payload:\n    mass: 1.25\n    center_of_mass: [0, 0, 0.1]\n");
  CliResult i = run_knotspan("info --scene " + scene);
  EXPECT_EQ(i.code, kOk) << i.out;
  EXPECT_TRUE(contains(i.out, "payload 1.25 kg at [0, 0, 0.1] m (TCP frame)")) << i.out;
  EXPECT_TRUE(contains(i.out, "payload: robot.payload of the scene file " + scene)) << i.out;
  CliResult r = run_knotspan("info --scene " + scene + " --payload 0.5");
  EXPECT_TRUE(contains(r.out, "payload 0.5 kg at [0, 0, 0] m (TCP frame)")) << r.out;
  EXPECT_TRUE(contains(r.out, "payload: --payload, replacing robot.payload of the scene file " + scene)) << r.out;
  edit_file(scene, "    mass: 1.25\n", "    mas: 1.25\n");
  CliResult bad = run_knotspan("info --scene " + scene);
  EXPECT_EQ(bad.code, kBadInput) << bad.out;
  EXPECT_TRUE(contains(bad.out, "robot.payload.mas: unknown key 'mas' (did you mean 'mass'?)")) << bad.out;
}

TEST(Payload, BadValuesAreTheFlagsErrorBeforeAnyFileIsRead) {
  const std::string never = temp_dir("cli_payload_bad") + "/never";
  for (const auto& [value, expected] : std::vector<std::pair<std::string, std::string>>{
           {"2,0,0", "expected MASS[,CX,CY,CZ[,IXX,IYY,IZZ,IXY,IXZ,IYZ]] (1, 4 or 10 numbers"},
           {"-1", "-1 kg is not a mass in [0, 10000] kg"},
           {"1,0,0,0,1,1,5,0,0,0", "principal moments violate the triangle inequality"},
           {"1,0,0,50", "centre of mass [0, 0, 50] m is more than 10 m from the TCP"},
           {"1,a", "'a' in '1,a' is not a finite number"}}) {
    CliResult r = run_knotspan("plan --payload=" + value + " --scene /nonexistent.yaml --out " + never);
    EXPECT_EQ(r.code, kBadInput) << value << ": " << r.out;
    EXPECT_TRUE(contains(r.out, "--payload: " + expected)) << value << ": " << r.out;
  }
  EXPECT_FALSE(fs::exists(never));
}

}  // namespace
}  // namespace knotspan::test
