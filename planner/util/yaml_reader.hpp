#pragma once
// Checked reading of YAML documents: every failure names the file and the dotted field path.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace knotspan {

// A YAML node plus where it came from, so that errors can say "scene.yaml: obstacles[3].radius: ...".
class YamlField {
 public:
  YamlField(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  // Loads a whole file; a missing, unreadable or syntactically broken file is an InputError.
  static YamlField load_file(const std::string& file);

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
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// Rotation matrix from a nearly orthonormal 3x3 (rows given to ~5 digits): the nearest rotation, or an error
// if it is a reflection or further than `tolerance` (Frobenius) from any rotation.
std::optional<Eigen::Matrix3d> nearest_rotation(const Eigen::Matrix3d& m, double tolerance);

}  // namespace knotspan
