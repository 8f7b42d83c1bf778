// Class of defect: a plant study (verify --plant) run on a set or flags other than the ones written: an
// unknown or repeated key, a range the wrong way round, a negative friction, a set with more corners than
// can be run, a file with keys the format does not have, plant flags given without --plant, or a verifier
// bound the study's tracking rule does not judge.
// Rule: the set is read by one parser per form (parse_plant_set, read_plant_set against formats::plant_set)
// and held to check_plant_set, the study's flags to check_plant_study_options, before any file is read:
// bad input, exit 2, one line naming the flag or file and the key, nothing created.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_support.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

TEST(BadInputPlantFlags, EveryBadSetOrFlagIsRefusedBeforeAnyFileIsRead) {
  const std::string out = temp_dir("plant_flags") + "/never";
  const std::string base = "verify /nonexistent/trajectory.json --out " + out;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" --plant mass=1", "--plant: unknown key 'mass'"},
      {" --plant payload=5..1", "payload 5..1 must be finite, >= 0 and low..high"},
      {" --plant payload=1,payload=2", "key 'payload' is given twice"},
      {" --plant viscous=-1", "viscous -1 must be finite"},
      {" --plant com=0..1", "com takes one number"},
      {" --plant payload=0..x", "payload: 'x' is not a finite number"},
      {" --plant inertia=2", "inertia 2 (a fraction) is above the largest supported 0.9"},
      {" --plant payload=0..1,com=0.1,inertia=0.1,viscous=0..1,coulomb=0..1,armature=0..1,delay=0..1",
       "9 varying axes give 512 corners"},
      {" --plant payload=1 --controller velocity", "--controller: unknown controller 'velocity'"},
      {" --plant payload=1 --samples -1", "--samples: -1 must be in [0, 100000]"},
      {" --plant payload=1 --seed -2", "--seed: '-2'"},
      {" --plant payload=1 --bandwidth-hz 0", "--bandwidth-hz: 0 must be in (0, 100] Hz"},
      {" --plant payload=1 --bandwidth-hz 30 --integral-hz 40", "--integral-hz: 40 Hz must be >= 0 and below the bandwidth (30 Hz)"},
      {" --plant /nonexistent/plant.yaml", "is neither a file nor key=VALUE"},
      {" --samples 10", "--samples: only applies with --plant"},
      {" --controller franka", "--controller: only applies with --plant"},
      {" --tracking tcp", "--tracking: only applies with --plant"},
      {" --plant payload=1 --tracking joint", "--tracking: 'joint' is not a tracking rule (clearance, tcp)"},
      {" --plant payload=1 --max-tcp-tracking-error 0.002", "--max-tcp-tracking-error: is judged with --plant only under --tracking tcp"},
      {" --plant payload=1 --max-joint-tracking-error 0.01", "--max-joint-tracking-error: is not judged with --plant"},
      {" --plant payload=1 --max-torque-model-error 20", "--max-torque-model-error: is not judged with --plant"},
  };
  for (const auto& [args, names] : cases) {
    const CliResult r = run_knotspan(base + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(names), std::string::npos) << args << "\n" << r.out;
    EXPECT_EQ(r.out.find("/nonexistent/trajectory"), std::string::npos) << "read first: " << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(BadInputPlantFlags, APlantFileWithAnUnknownKeyIsRefusedNamingTheFileAndKey) {
  const std::string dir = temp_dir("plant_file");
  const std::string file = dir + "/plant.yaml";
  std::ofstream(file) << "payload: [0, 5]\ninertia: 0.1\nfriction: 0.3\n";
  const CliResult r = run_knotspan("verify /nonexistent/trajectory.json --plant " + file + " --out " + dir + "/never");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(file), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("friction"), std::string::npos) << r.out;
  std::ofstream(file) << "payload: [0, 5, 6]\n";
  const CliResult r3 = run_knotspan("verify /nonexistent/trajectory.json --plant " + file + " --out " + dir + "/never");
  EXPECT_EQ(r3.code, 2) << r3.out;
  EXPECT_NE(r3.out.find("expected [lo, hi]"), std::string::npos) << r3.out;
}

}  // namespace
}  // namespace knotspan::test
