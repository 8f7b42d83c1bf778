#include "planner/util/yaml_reader.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "planner/util/errors.hpp"
#include "planner/util/schema_check.hpp"

namespace knotspan {

namespace {

struct YamlTree {
  using Value = YAML::Node;
  static schema::ValueKind kind(const Value& v) {
    if (v.IsMap()) return schema::ValueKind::kMap;
    if (v.IsSequence()) return schema::ValueKind::kList;
    if (v.IsScalar()) return schema::ValueKind::kScalar;
    return schema::ValueKind::kNull;
  }
  static std::string scalar(const Value& v) { return v.Scalar(); }
  static std::size_t size(const Value& v) { return v.size(); }
  static Value element(const Value& v, std::size_t i) { return v[i]; }
  template <class F>
  static void each_member(const Value& v, F f) {
    for (auto it = v.begin(); it != v.end(); ++it) f(it->first.Scalar(), it->second);
  }
};

// A complex key (`? [a, b]`) or a null one would make yaml-cpp throw its own exception type, and no schema
// has such keys: refused wherever they are.
void check_plain_keys(const YAML::Node& n, const std::string& path, const std::string& file) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      check_plain_keys(n[i], path + "[" + std::to_string(i) + "]", file);
  } else if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar())
        throw_input_error(file, path.empty() ? "(top level)" : path,
                          "expected plain keys, got a list, mapping or null as a key");
      check_plain_keys(it->second, schema::member_path(path, it->first.Scalar()), file);
    }
  }
}

}  // namespace

void check_yaml_schema(const YAML::Node& root, const schema::Node& schema, const std::string& file) {
  check_plain_keys(root, "", file);
  schema::check_against<YamlTree>(root, schema, "", [&](const std::string& path, const std::string& what) {
    throw_input_error(file, path.empty() ? "(top level)" : path, what);
  });
}

YamlField YamlField::load_file(const std::string& file, const schema::NodePtr& schema) {
  std::ifstream in(file);
  if (!in) throw_input_error(file, "", "cannot open file for reading");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw_input_error(file, "line " + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw_input_error(file, "", "expected a YAML mapping at the top level");
  check_yaml_schema(root, *schema, file);
  return YamlField(root, file, "", schema.get());
}

const schema::Node* YamlField::member_schema(const std::string& key) const {
  if (!schema_) return nullptr;
  const schema::Node* resolved = schema::resolve(*schema_, YamlTree::kind(node_));
  std::string tag;
  if (resolved && resolved->kind == schema::Kind::kTagged && node_[resolved->tag].IsScalar())
    tag = node_[resolved->tag].Scalar();
  const schema::Node* c = resolved ? schema::child(*resolved, key, tag) : nullptr;
  if (!c)
    throw std::logic_error(file_ + ": the reader asks for '" + schema::member_path(path_, key) +
                           "', which the format's schema does not declare");
  return c;
}

void YamlField::fail(const std::string& what) const {
  throw_input_error(file_, path_.empty() ? "(top level)" : path_, what);
}

bool YamlField::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  member_schema(key);
  return node_[key].IsDefined() && !node_[key].IsNull();
}

YamlField YamlField::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping");
  const schema::Node* s = member_schema(key);
  std::string child = schema::member_path(path_, key);
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) throw_input_error(file_, child, "missing required field");
  return YamlField(n, file_, child, s);
}

YamlField YamlField::at(std::size_t index) const {
  if (!node_.IsSequence()) fail("expected a list");
  if (index >= node_.size()) fail("index " + std::to_string(index) + " out of range");
  const schema::Node* list = schema_ ? schema::resolve(*schema_, schema::ValueKind::kList) : nullptr;
  return YamlField(node_[index], file_, path_ + "[" + std::to_string(index) + "]",
                   list ? list->element.get() : nullptr);
}

std::size_t YamlField::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

std::string YamlField::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

double YamlField::as_number() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string& s = node_.Scalar();
  // YAML spells non-finite floats .nan / .inf, which std::stod does not read.
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
    fail("expected a finite number, got '" + s + "'");
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    fail("expected a number, got '" + s + "'");
  }
  if (used != s.size()) fail("expected a number, got '" + s + "'");
  if (!std::isfinite(v)) fail("expected a finite number, got '" + s + "'");
  return v;
}

int YamlField::as_int() const {
  double v = as_number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected an integer, got '" + node_.Scalar() + "'");
  return static_cast<int>(v);
}

bool YamlField::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string& s = node_.Scalar();
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  fail("expected true or false, got '" + s + "'");
}

std::vector<double> YamlField::as_numbers() const {
  if (!node_.IsSequence()) fail("expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).as_number());
  return out;
}

Eigen::Vector3d YamlField::as_vec3() const {
  std::vector<double> v = as_numbers();
  if (v.size() != 3) fail("expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::vector<std::string> YamlField::keys() const {
  if (!node_.IsMap()) fail("expected a mapping");
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    // A complex key (`? [a, b]`) or a null one would make yaml-cpp throw its own exception type.
    if (!it->first.IsScalar()) fail("expected plain keys, got a list, mapping or null as a key");
    out.push_back(it->first.Scalar());
  }
  return out;
}

std::optional<Eigen::Matrix3d> nearest_rotation(const Eigen::Matrix3d& m, double tolerance) {
  if (!m.allFinite()) return std::nullopt;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0.0) return std::nullopt;
  if ((r - m).norm() > tolerance) return std::nullopt;
  return r;
}

Eigen::Matrix3d YamlField::as_rotation() const {
  if (node_.IsMap()) {
    if (!has("quaternion"))
      fail("expected a 3x3 rotation (row-major list of rows) or {quaternion: [w, x, y, z]}");
    YamlField qf = (*this)["quaternion"];
    std::vector<double> q = qf.as_numbers();
    if (q.size() != 4) qf.fail("expected 4 numbers [w, x, y, z], got " + std::to_string(q.size()));
    double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(n - 1.0) > 1e-6) {
      std::ostringstream os;
      os << "quaternion is not of unit length (norm " << n << ")";
      qf.fail(os.str());
    }
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  }
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a 3x3 rotation as a list of 3 rows");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    YamlField row = at(r);
    std::vector<double> v = row.as_numbers();
    if (v.size() != 3) row.fail("expected 3 numbers in a rotation row, got " + std::to_string(v.size()));
    for (int c = 0; c < 3; ++c) m(r, c) = v[c];
  }
  // Published rotations carry ~5 significant digits; accept that, reject anything else.
  auto rot = nearest_rotation(m, 1e-3);
  if (!rot) fail("not a proper rotation (orthonormal with determinant +1, to 1e-3)");
  return *rot;
}

bool yaml_mapping_has(const std::string& file, const std::string& key, const std::string& unless) {
  try {
    const YAML::Node root = YAML::LoadFile(file);
    return root.IsMap() && root[key] && !root[unless];
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace knotspan
