#pragma once
// Checked reading of YAML documents against their declared schema (planner/util/schema.hpp): every failure
// names the file and the dotted field path.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "planner/util/schema.hpp"

namespace knotspan {

// A YAML node plus where it came from, so that errors can say "scene.yaml: obstacles[3].radius: ...", and the
// schema node that describes it: asking for a key the schema does not declare is a std::logic_error (the
// reader and its format's declaration disagree), so a file's schema is always the whole of what its reader
// reads.
class YamlField {
 public:
  YamlField(YAML::Node node, std::string file, std::string path, const schema::Node* schema = nullptr)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), schema_(schema) {}

  // Loads a whole file and holds it against `schema` (unknown, duplicate and missing keys, values of the
  // wrong kind); a missing, unreadable, syntactically broken or non-conforming file is an InputError. The
  // schema must outlive the returned field and its children.
  static YamlField load_file(const std::string& file, const schema::NodePtr& schema);

  bool has(const std::string& key) const;
  YamlField operator[](const std::string& key) const;  // required member
  YamlField at(std::size_t index) const;               // element of a sequence
  std::size_t size() const;                            // of a sequence
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  std::string as_string() const;
  double as_number() const;  // finite
  bool as_bool() const;
  int as_int() const;
  Eigen::Vector3d as_vec3() const;
  std::vector<double> as_numbers() const;  // a sequence of finite numbers
  Eigen::Matrix3d as_rotation() const;    // 3x3 row-major list, or {quaternion: [w,x,y,z]}: a proper rotation
  std::vector<std::string> keys() const;  // of a map, in file order

  [[noreturn]] void fail(const std::string& what) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

 private:
  // The schema node of member `key` (nullptr without a schema); throws std::logic_error when undeclared.
  const schema::Node* member_schema(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  const schema::Node* schema_;
};

// Holds a parsed document against a schema; throws InputError naming `file` and the path.
void check_yaml_schema(const YAML::Node& root, const schema::Node& schema, const std::string& file);

// Whether `file` is a YAML mapping holding `key` and not `unless` (false for anything unreadable): how a
// reader tells another program's format from its own before either schema applies.
bool yaml_mapping_has(const std::string& file, const std::string& key, const std::string& unless);

// Rotation matrix from a nearly orthonormal 3x3 (rows given to ~5 digits): the nearest rotation, or an error
// if it is a reflection or further than `tolerance` (Frobenius) from any rotation.
std::optional<Eigen::Matrix3d> nearest_rotation(const Eigen::Matrix3d& m, double tolerance);

}  // namespace knotspan
