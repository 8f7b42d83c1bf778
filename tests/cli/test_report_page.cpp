// report.html, read as a file (the browser test, tests/report, loads it in Chromium): every plan-and-verify,
// verify and bench writes one beside its other outputs, one self-contained file whose header carries the
// verdict and whose embedded data holds the decimated frames, every constraint family and the violations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "sim/run_page.hpp"

namespace knotspan::test {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The page's JSON blob, with the writer's "<\/" turned back into "</".
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"knotspan-data\">";
  const std::size_t a = page.find(open);
  if (a == std::string::npos) return nullptr;
  const std::size_t b = page.find("</script>", a);
  std::string text = page.substr(a + open.size(), b - a - open.size());
  for (std::size_t i = 0; (i = text.find("<\\/", i)) != std::string::npos;) text.replace(i, 3, "</");
  return nlohmann::json::parse(text);
}

std::vector<float> floats(const std::string& b64) {
  auto digit = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<std::uint8_t> bytes;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : b64) {
    const int d = digit(c);
    if (d < 0) break;  // '=' padding
    acc = (acc << 6) | static_cast<std::uint32_t>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xff));
    }
  }
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

TEST(ReportPage, PlanAndVerifyWritesOneSelfContainedPageWithTheVerdictAndDecimatedFrames) {
  const std::string out = temp_dir("report_page_plan") + "/t";
  const CliResult r = run_knotspan("plan-and-verify --task 27 --no-video --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "output           " + out + "/report.html")) << r.out;
  const std::string page = read_text(out + "/report.html");
  EXPECT_LT(page.size(), 2u << 20) << "a 2.9 s kitchen run's page";
  // One file: no script, stylesheet or image from elsewhere (three.js names the XHTML namespace's URL: that
  // is no request).
  for (const char* outside : {"<script src", "<link", "src=\"http", "href=\"http", "url(http", "<img"})
    EXPECT_FALSE(contains(page, outside)) << outside;
  EXPECT_TRUE(contains(page, "PASSED in MuJoCo"));
  EXPECT_TRUE(contains(page, "none declared")) << "the payload";
  EXPECT_TRUE(contains(page, "CONVERGED")) << "the solver's status";
  const nlohmann::json d = page_data(page);
  ASSERT_TRUE(d.is_object());
  const nlohmann::json v = read_json(out + "/verify.json");
  const std::vector<float> t = floats(d["t"]);
  ASSERT_GE(t.size(), 2u);
  // Frames at kPageFrameRateHz over the whole execution (the settle time included), not every physics step.
  const double executed_s = t.back() - t.front();
  EXPECT_NEAR(executed_s, read_json(out + "/trajectory.json")["duration_s"].get<double>() + 0.5, 0.01);
  EXPECT_LE(t.size(), static_cast<std::size_t>(executed_s * kPageFrameRateHz) + 2);
  EXPECT_GE(t.size(), static_cast<std::size_t>(executed_s * kPageFrameRateHz * 0.95));
  for (std::size_t k = 1; k < t.size(); ++k) ASSERT_LE(t[k] - t[k - 1], 1.0 / kPageFrameRateHz + 1e-3) << k;
  // Every family has a value per frame and series, and one shading mask per frame.
  std::vector<std::string> keys;
  for (const auto& f : d["families"]) {
    keys.push_back(f["key"]);
    EXPECT_EQ(f["shade"].get<std::string>().size(), t.size()) << f["key"];
    EXPECT_EQ(f["shade"].get<std::string>().find('1'), std::string::npos) << "a passed run shades " << f["key"];
    for (const auto& series : f["values"]) EXPECT_EQ(floats(series).size(), t.size()) << f["key"];
  }
  for (const char* k : {"joint_position", "joint_velocity", "joint_acceleration", "joint_torque",
                        "joint_torque_applied", "tcp_speed", "scene_clearance", "self_clearance", "joint_tracking",
                        "tcp_tracking", "torque_model"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  // A pose (position + quaternion) per drawn body and frame, unit quaternions.
  const std::vector<float> poses = floats(d["poses"]);
  ASSERT_EQ(poses.size(), t.size() * d["bodies"].get<std::size_t>() * 7);
  for (std::size_t i = 0; i < poses.size(); i += 7)
    ASSERT_NEAR(std::sqrt(poses[i + 3] * poses[i + 3] + poses[i + 4] * poses[i + 4] + poses[i + 5] * poses[i + 5] +
                          poses[i + 6] * poses[i + 6]),
                1.0, 1e-5)
        << i;
  EXPECT_EQ(floats(d["tcp_planned"]).size(), 3 * t.size());
  // Every obstacle of the kitchen is drawn, besides the robot's shapes.
  int scene_geoms = 0, robot_shapes = 0;
  for (const auto& g : d["geoms"]) {
    scene_geoms += g["kind"] == "scene";
    robot_shapes += g["kind"] == "robot_shape";
  }
  EXPECT_GE(scene_geoms, 5);
  EXPECT_GE(robot_shapes, 6);
  EXPECT_TRUE(d["violations"].empty());
  EXPECT_TRUE(v["passed"].get<bool>());
  // A new trajectory makes the page stale with the rest of the verification.
  ASSERT_EQ(run_knotspan("plan --task 1 --out " + out).code, 0);
  EXPECT_FALSE(fs::exists(out + "/report.html"));
}

TEST(ReportPage, AFailedVerifyNamesItsFirstViolationAndShadesItsFamily) {
  const std::string out = temp_dir("report_page_failed") + "/t";
  ASSERT_EQ(run_knotspan("plan --task 27 --out " + out).code, 0);
  const CliResult r = run_knotspan("verify " + out + "/trajectory.json --no-plot --max-torque-model-error 0.01");
  ASSERT_EQ(r.code, 4) << r.out;
  const std::string page = read_text(out + "/report.html");
  const nlohmann::json v = read_json(out + "/verify.json");
  ASSERT_FALSE(v["violations"].empty());
  const nlohmann::json& first = v["violations"][0];
  EXPECT_TRUE(contains(page, "FAILED in MuJoCo"));
  EXPECT_TRUE(contains(page, "first: " + first["check"].get<std::string>() + " " + first["subject"].get<std::string>()))
      << first;
  const nlohmann::json d = page_data(page);
  EXPECT_EQ(d["violations"].size(), v["violations"].size());
  bool shaded = false;
  for (const auto& f : d["families"])
    if (f["key"] == "torque_model") shaded = f["shade"].get<std::string>().find('1') != std::string::npos;
  EXPECT_TRUE(shaded);
}

TEST(ReportPage, BenchWritesAPageOfTheRowsOfItsRunsCsv) {
  const std::string out = temp_dir("report_page_bench") + "/b";
  const CliResult r =
      run_knotspan("bench --methods spdup1,spdup3 --tasks 3,8 --runs 1 --guess default --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string page = read_text(out + "/report.html");
  const nlohmann::json d = page_data(page);
  ASSERT_TRUE(d.is_object());
  std::size_t lines = 0;
  for (char c : read_text(out + "/runs.csv")) lines += c == '\n';
  EXPECT_EQ(d["rows"].size(), lines - 1);
  EXPECT_EQ(d["groups"], (nlohmann::json{"spdup1", "spdup3"}));
  EXPECT_TRUE(contains(page, "<table class=\"grid\" id=\"summary\">"));
}

}  // namespace
}  // namespace knotspan::test
