// Class of defect: a verdict about something other than what the file records. verify judged the spline of a
// trajectory.json whose recorded boundary states had been edited (the goal moved by 0.5 rad: PASSED,
// goal_reached), read files of a format it does not know, and verify.json did not say which file it judged.
// The rule: the recorded start/goal states (q, qd, qdd) must be the spline's ends to kBoundaryAgreement, the
// format must be the one this knotspan reads, else exit 2 before anything is written; verify.json names the
// trajectory file it judged and that file's content hash.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"

namespace knotspan {
namespace {

using nlohmann::json;

// FNV-1a 64 written out here from its definition (offset basis and prime), independent of the project's.
std::string fnv1a64_of_file(const std::string& path) {
  const std::string bytes = test::read_text(path);
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  char text[40];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

class RecordAgreement : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::temp_dir("record_agreement"));
    // Non-zero boundary velocity and acceleration, so that qd and qdd rows are tested too.
    const test::CliResult r = test::run_knotspan(
        "plan-and-verify --start 1.948,0.474,-0.026,-0.448,0.370,-3.129 --goal "
        "2.583,0.07,-0.389,0.320,0.993,-3.173 "
        "--start-velocity 0.3,-0.2,0.1,0.2,0,0.5 --goal-acceleration 0.5,0.5,-1,0,0,2 --no-video --no-plot "
        "--out " +
        *dir_ + "/plan");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { delete dir_; }

  // A copy of the plan's trajectory.json with `edit` applied, in a folder of its own.
  std::string edited(const std::string& name, const std::function<void(json&)>& edit) {
    json j = test::read_json(*dir_ + "/plan/trajectory.json");
    edit(j);
    const std::string folder = *dir_ + "/" + name;
    std::filesystem::create_directories(folder);
    std::ofstream(folder + "/trajectory.json") << j.dump(2);
    return folder + "/trajectory.json";
  }

  static std::string* dir_;
};
std::string* RecordAgreement::dir_ = nullptr;

TEST_F(RecordAgreement, PlanAndVerifyNamesTheTrajectoryItWroteByPathAndHash) {
  const json v = test::read_json(*dir_ + "/plan/verify.json");
  EXPECT_EQ(v["trajectory"]["path"], *dir_ + "/plan/trajectory.json");
  EXPECT_EQ(v["trajectory"]["hash"], fnv1a64_of_file(*dir_ + "/plan/trajectory.json"));
}

TEST_F(RecordAgreement, VerifyOfTheUneditedRecordPassesAndNamesTheFileItJudged) {
  const std::string path = edited("unedited", [](json&) {});
  const test::CliResult r = test::run_knotspan("verify --no-plot " + path);
  EXPECT_EQ(r.code, 0) << r.out;
  const json v = test::read_json(std::filesystem::path(path).parent_path().string() + "/verify.json");
  EXPECT_EQ(v["trajectory"]["path"], path);
  EXPECT_EQ(v["trajectory"]["hash"], fnv1a64_of_file(path));
}

TEST_F(RecordAgreement, AnEditedBoundaryStateIsRefusedBeforeAnythingIsWritten) {
  struct Edit {
    const char* end;
    const char* part;
    int joint;
    double delta;
  };
  // The 0.5 rad on the goal; small edits of a velocity and an acceleration, far above the 1e-9 bound.
  for (const Edit& e :
       {Edit{"goal", "q", 0, 0.5}, Edit{"start", "qd", 5, 1e-6}, Edit{"goal", "qdd", 2, 1e-4}}) {
    const std::string name = std::string(e.end) + "_" + e.part;
    const std::string path = edited(name, [&](json& j) {
      j["boundary"][e.end][e.part][e.joint] = j["boundary"][e.end][e.part][e.joint].get<double>() + e.delta;
    });
    const test::CliResult r = test::run_knotspan("verify --no-plot " + path);
    EXPECT_EQ(r.code, 2) << r.out;
    const std::string field =
        std::string("boundary.") + e.end + "." + e.part + "[" + std::to_string(e.joint) + "]";
    EXPECT_NE(r.out.find(path + ": " + field + ": "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the record is not the trajectory"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(path).parent_path() / "verify.json")) << name;
  }
}

TEST_F(RecordAgreement, AnUnknownFormatIsRefused) {
  const std::string path = edited("format", [](json& j) { j["format"] = "knotspan-trajectory-2"; });
  const test::CliResult r = test::run_knotspan("verify --no-plot " + path);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(path + ": format: unknown format \"knotspan-trajectory-2\""), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace knotspan
