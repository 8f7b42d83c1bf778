// Class of defect: messages that are not one readable line. urdfdom and OctoMap printed lines of their own to
// stderr before knotspan's error, bytes of a binary file were echoed raw, std::to_string wrote 1e300 as 301
// digits, and a 1.0005x overshoot printed as "1x its limit".
// The rule: an error is one line of printable text (InputError folds line breaks, shows other bytes as \xNN,
// cuts what is too long); third-party messages are caught and become part of it; numbers print in %g form and
// ratios with the digits that show on which side of 1 they are; absurd masses are refused up front.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "cli/cli_support.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"

namespace knotspan {
namespace {

bool one_printable_line(const std::string& out) {
  if (out.empty() || out.back() != '\n' || out.find('\n') != out.size() - 1) return false;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    const auto c = static_cast<unsigned char>(out[i]);
    if (c < 0x20 || c == 0x7F) return false;
  }
  return true;
}

TEST(BadInputMessages, WhatUrdfdomAndOctoMapSayBecomesPartOfOneLine) {
  const std::string dir = test::model_copies("messages_urdf");
  test::edit_file(dir + "/ur5e.urdf", "<parent link=\"base_link\"/>", "<parent link=\"nonexistent\"/>");
  const test::CliResult urdf = test::run_knotspan("info --robot " + dir + "/ur5e.urdf");
  EXPECT_EQ(urdf.code, 2);
  EXPECT_TRUE(one_printable_line(urdf.out)) << urdf.out;
  EXPECT_NE(urdf.out.find("malformed URDF (urdfdom: Failed to build tree: parent link [nonexistent]"),
            std::string::npos)
      << urdf.out;

  std::ofstream(dir + "/bad.bt")
      << "# Octomap OcTree binary file\nid OcTree\nsize 100\nres 0.1\ndata\n\x01\x02\x03";
  std::ofstream(dir + "/bt.yaml") << "obstacles:\n  - {name: m, type: occupancy, file: bad.bt}\n";
  const test::CliResult bt = test::run_knotspan("info --scene " + dir + "/bt.yaml");
  EXPECT_EQ(bt.code, 2);
  EXPECT_TRUE(one_printable_line(bt.out)) << bt.out;
  EXPECT_NE(bt.out.find("(OctoMap: Tree size mismatch: # read nodes (3) != # expected nodes (100))"),
            std::string::npos)
      << bt.out;
}

TEST(BadInputMessages, BytesOfABinaryFileAreShownAsHexNotEchoed) {
  const std::string dir = test::temp_dir("messages_binary");
  const char text[] =
      "obstacles:\n  - {name: a, type: sphere, center: [0, 0, 0], radius: \"\x89PNG\x1a\x00\x00\xff\"}\n";
  std::ofstream(dir + "/s.yaml", std::ios::binary).write(text, sizeof text - 1);
  const test::CliResult r = test::run_knotspan("info --scene " + dir + "/s.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(one_printable_line(r.out)) << r.out;
  EXPECT_NE(r.out.find("obstacles[0].radius: expected a number, got '\\x89PNG\\x1A\\x00\\x00\\xFF'"),
            std::string::npos)
      << r.out;
  // Past kMaxMessageBytes the rest is cut and counted, so a huge binary value cannot flood the terminal.
  const std::string huge(5000, 'x');
  const std::string m = InputError(huge).what();
  EXPECT_LT(m.size(), kMaxMessageBytes + 40);
  EXPECT_NE(m.find("(4000 more bytes)"), std::string::npos) << m.substr(m.size() - 40);
  EXPECT_EQ(std::string(InputError("a\n  b\r\n\tc").what()), "a b c");
}

TEST(BadInputMessages, AbsurdMassesAreRefusedUpFrontInGForm) {
  const std::string dir = test::model_copies("messages_mass");
  test::edit_file(dir + "/ur5e.urdf", "<mass value=\"3.7\"/>", "<mass value=\"1e300\"/>");
  const test::CliResult r = test::run_knotspan("info --robot " + dir + "/ur5e.urdf");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(one_printable_line(r.out)) << r.out;
  EXPECT_NE(r.out.find("link 'shoulder_link'.inertial.mass: 1e+300 kg is not a mass in [0, 10000] kg"),
            std::string::npos)
      << r.out;
  EXPECT_LT(r.out.size(), 200u);
}

TEST(BadInputMessages, NumbersPrintInGFormAndRatiosShowWhichSideOfOneTheyAre) {
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_EQ(number_text(0.5), "0.5");
  EXPECT_EQ(ratio_text(1.0005), "1.0005");
  EXPECT_EQ(ratio_text(44.0), "44");
  EXPECT_EQ(ratio_text(1.0), "1");
  // Any ratio off 1 prints as a number on the same side of 1 (what "1x its limit" for 1.0005 broke).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-15.0, 0.0);
  for (int i = 0; i < 2000; ++i) {
    const double r = 1.0 + (i % 2 ? 1 : -1) * std::pow(10.0, exponent(rng));
    const double printed = std::strtod(ratio_text(r).c_str(), nullptr);
    ASSERT_GT((printed - 1.0) * (r - 1.0), 0.0) << r << " printed " << ratio_text(r);
  }
}

}  // namespace
}  // namespace knotspan
