// util/: the error message format every input error follows, the checked YAML reader, sign().
#include <gtest/gtest.h>

#include <fstream>

#include "planner/util/errors.hpp"
#include "planner/util/sign.hpp"
#include "planner/util/yaml_reader.hpp"
#include "support/input_error_message.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

using test::message_of;

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::temp_dir("util") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(InputMessage, NamesFileFieldAndWhatLeavingOutEmptyParts) {
  EXPECT_EQ(input_message("a.yaml", "obstacles[2].radius", "must be positive"),
            "a.yaml: obstacles[2].radius: must be positive");
  EXPECT_EQ(input_message("", "--task", "out of range"), "--task: out of range");
  EXPECT_EQ(input_message("a.yaml", "", "cannot be read"), "a.yaml: cannot be read");
  EXPECT_EQ(message_of([] { throw_input_error("f", "x", "bad"); }), "f: x: bad");
}

TEST(YamlField, ErrorsNameTheFileAndTheDottedPath) {
  using namespace schema;
  const NodePtr format =
      map({required("obstacles", list(map({required("name", text()), optional("radius", number()),
                                           optional("size", vec3()), optional("centre", vec3())})))});
  const std::string f = write("s.yaml", "obstacles:\n  - name: a\n    radius: -1\n    size: [1, 2]\n");
  const YamlField root = YamlField::load_file(f, format);
  const YamlField o = root["obstacles"].at(0);
  EXPECT_EQ(o["name"].as_string(), "a");
  EXPECT_DOUBLE_EQ(o["radius"].as_number(), -1.0);
  const std::string missing = message_of([&] { (void)o["centre"]; });
  EXPECT_NE(missing.find(f), std::string::npos) << missing;
  EXPECT_NE(missing.find("obstacles[0].centre"), std::string::npos) << missing;
  const std::string short_vec = message_of([&] { (void)o["size"].as_vec3(); });
  EXPECT_NE(short_vec.find("obstacles[0].size"), std::string::npos) << short_vec;
  const std::string not_number = message_of([&] { (void)o["name"].as_number(); });
  EXPECT_NE(not_number.find("obstacles[0].name"), std::string::npos) << not_number;
}

TEST(YamlField, AMissingOrBrokenFileIsAnInputErrorNamingIt) {
  const schema::NodePtr format = schema::map({schema::optional("a", schema::list(schema::number()))});
  const std::string absent = test::temp_dir("util") + "/absent.yaml";
  EXPECT_NE(message_of([&] { YamlField::load_file(absent, format); }).find(absent), std::string::npos);
  const std::string broken = write("broken.yaml", "a: [1, 2\nb: }\n");
  EXPECT_NE(message_of([&] { YamlField::load_file(broken, format); }).find(broken), std::string::npos);
}

TEST(YamlField, NonFiniteNumbersAndImproperRotationsAreRefused) {
  const std::string f =
      write("n.yaml", "x: .nan\nr: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]\nq: {quaternion: [1, 0, 0, 0]}\n");
  const schema::NodePtr format =
      schema::map({schema::required("x", schema::number()), schema::required("r", schema::rotation()),
                   schema::required("q", schema::rotation())});
  const YamlField root = YamlField::load_file(f, format);
  EXPECT_THROW((void)root["x"].as_number(), InputError);
  EXPECT_THROW((void)root["r"].as_rotation(), InputError);  // a reflection
  EXPECT_TRUE(root["q"].as_rotation().isIdentity(1e-15));
}

TEST(Sign, IsZeroAtZeroAsThePaperDefinesIt) {
  EXPECT_EQ(sign(2.5), 1.0);
  EXPECT_EQ(sign(-1e-300), -1.0);
  EXPECT_EQ(sign(0.0), 0.0);
  EXPECT_EQ(sign(-0.0), 0.0);
}

}  // namespace
}  // namespace knotspan
