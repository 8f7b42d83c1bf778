// Software rendering: frames show the kitchen and the robot, and the MP4 is what ffprobe expects.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "sim/renderer.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

const SimModel& kitchen_sim() {
  static const SimModel s = SimModel::build(test::kitchen().world);
  return s;
}

SplineTrajectory plan() {
  return test::line_spline(test::state_q("start0"), test::state_q("goal4"), 1.0);
}

RenderOptions small(const std::string& dir) {
  RenderOptions o;
  o.out_dir = dir;
  o.width = 160;
  o.height = 120;
  o.fps = 10.0;
  o.hold_time = 0.0;
  o.max_frames = 10;
  return o;
}

std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 256> buffer;
  while (pipe && fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

TEST(Renderer, FramesShowTheSceneAndTheRobotAndTheMp4IsValid) {
  const std::string dir = test::temp_dir("render");
  std::vector<std::vector<unsigned char>> with_robot, without_robot;
  RenderOptions o = small(dir);
  o.on_frame = [&](int, const std::vector<unsigned char>& rgb) { with_robot.push_back(rgb); };
  const RenderStats stats = render(kitchen_sim(), plan(), o);
  EXPECT_EQ(stats.frames, 10);
  EXPECT_GT(stats.frames_per_second, 0.0);
  ASSERT_EQ(with_robot.size(), 10u);

  // Not blank: the pixel values vary.
  const std::vector<unsigned char>& first = with_robot.front();
  double mean = 0.0, var = 0.0;
  for (unsigned char c : first) mean += c;
  mean /= first.size();
  for (unsigned char c : first) var += (c - mean) * (c - mean);
  var /= first.size();
  EXPECT_GT(var, 100.0);

  // Robot pixels: the same frames without the robot's visual geoms differ where the robot stands.
  RenderOptions hidden = small(test::temp_dir("render_hidden"));
  hidden.write_video = false;
  hidden.show_robot = false;
  hidden.show_tcp_path = false;
  hidden.on_frame = [&](int, const std::vector<unsigned char>& rgb) { without_robot.push_back(rgb); };
  render(kitchen_sim(), plan(), hidden);
  ASSERT_EQ(without_robot.size(), 10u);
  int robot_pixels_first = 0, robot_pixels_last = 0, moved = 0;
  const std::size_t pixels = first.size() / 3;
  for (std::size_t p = 0; p < pixels; ++p) {
    auto differs = [&](const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(a[3 * p + c] - b[3 * p + c]));
      return d > 40;
    };
    robot_pixels_first += differs(with_robot.front(), without_robot.front());
    robot_pixels_last += differs(with_robot.back(), without_robot.back());
    moved += differs(with_robot.front(), with_robot.back());
  }
  EXPECT_GT(robot_pixels_first, 60);  // of 19200; the arm is small in the overview
  EXPECT_GT(robot_pixels_last, 60);
  EXPECT_GT(moved, 20);  // the arm moved between the first and the last frame

  ASSERT_TRUE(std::filesystem::exists(stats.video_path));
  const std::string probe =
      run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
          "stream=codec_name,pix_fmt,width,height,nb_read_frames -of json '" +
          stats.video_path + "'");
  const nlohmann::json j = nlohmann::json::parse(probe);
  const nlohmann::json& s = j["streams"][0];
  EXPECT_EQ(s["codec_name"], "h264");
  EXPECT_EQ(s["pix_fmt"], "yuv420p");
  EXPECT_EQ(s["width"], 160);
  EXPECT_EQ(s["height"], 120);
  EXPECT_EQ(s["nb_read_frames"], "10");
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(hidden.out_dir);
}

TEST(Renderer, WritesPngFramesOnRequest) {
  RenderOptions o = small(test::temp_dir("render_png"));
  o.write_video = false;
  o.write_pngs = true;
  o.max_frames = 2;
  const RenderStats stats = render(kitchen_sim(), plan(), o);
  ASSERT_EQ(stats.png_paths.size(), 2u);
  for (const std::string& p : stats.png_paths) EXPECT_GT(std::filesystem::file_size(p), 500u) << p;
  std::filesystem::remove_all(o.out_dir);
}

TEST(Renderer, RejectsOddVideoSizesAndUnknownCameras) {
  const std::string dir = test::temp_dir("render_bad");
  RenderOptions o = small(dir);
  o.width = 161;
  EXPECT_THROW(render(kitchen_sim(), plan(), o), SimError);
  o = small(dir);
  o.camera = "nope";
  EXPECT_THROW(render(kitchen_sim(), plan(), o), SimError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace knotspan
