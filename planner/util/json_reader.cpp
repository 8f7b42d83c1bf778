#include "planner/util/json_reader.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "planner/util/errors.hpp"
#include "planner/util/schema_check.hpp"

namespace knotspan {

namespace {

using nlohmann::json;

struct JsonTree {
  using Value = json;
  static schema::ValueKind kind(const Value& v) {
    if (v.is_object()) return schema::ValueKind::kMap;
    if (v.is_array()) return schema::ValueKind::kList;
    if (v.is_null()) return schema::ValueKind::kNull;
    return schema::ValueKind::kScalar;
  }
  static std::string scalar(const Value& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }
  static std::size_t size(const Value& v) { return v.size(); }
  static const Value& element(const Value& v, std::size_t i) { return v[i]; }
  template <class F>
  static void each_member(const Value& v, F f) {
    for (auto it = v.begin(); it != v.end(); ++it) f(it.key(), it.value());
  }
};

// The path of the value being parsed, kept from the parser's events: nlohmann keeps the last of two equal
// keys without a word, so duplicates are caught while parsing.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string file) : file_(std::move(file)) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        open_value();
        frames_.push_back({event == json::parse_event_t::array_start, -1, "", {}});
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw_input_error(file_, path(), "duplicate key");
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        break;
      case json::parse_event_t::value:
        open_value();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    long index;
    std::string key;
    std::set<std::string> keys;
  };
  // A value begins inside the innermost container: an array counts it.
  void open_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_)
      p = f.array ? p + "[" + std::to_string(f.index) + "]" : schema::member_path(p, f.key);
    return p;
  }

  std::string file_;
  std::vector<Frame> frames_;
};

}  // namespace

void check_json_schema(const json& root, const schema::Node& schema, const std::string& file) {
  schema::check_against<JsonTree>(root, schema, "", [&](const std::string& path, const std::string& what) {
    throw_input_error(file, path.empty() ? "(top level)" : path, what);
  });
}

json parse_json_checked(const std::string& text, const schema::Node& schema, const std::string& file) {
  json j;
  try {
    j = json::parse(text, DuplicateKeyCheck(file));
  } catch (const json::exception& e) {
    throw_input_error(file, "", std::string("malformed JSON: ") + e.what());
  }
  check_json_schema(j, schema, file);
  return j;
}

json read_json_checked(const std::string& file, const schema::Node& schema, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw_input_error(file, "", "cannot open " + what + " for reading");
  std::stringstream text;
  text << in.rdbuf();
  return parse_json_checked(text.str(), schema, file);
}

}  // namespace knotspan
