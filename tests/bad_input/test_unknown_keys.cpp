// Class of defect: a key the format does not have (a misspelling, a key of another format) was dropped
// without a word, so a verdict could be about another robot, scene or task than the file describes. The rule:
// every file format has one declared schema (planner/formats/file_formats.hpp), held against the file before
// its reader reads a value; an unknown key is exit 2 naming the file, the path and the nearest valid key.
// Tested on every mapping of every schema, and through the real readers and the CLI on each format.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "support/input_error_message.hpp"
#include "planner/formats/file_formats.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/request/task_set.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/scene/scene.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/json_reader.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {
namespace {

using nlohmann::json;
using schema::Kind;
using schema::Node;

// A document that conforms to `n` with every optional key present, so that every mapping of the format
// appears in it: lists of a tagged mapping hold one element per variant, alternatives take a mapping where
// they have one.
json sample(const Node& n) {
  switch (n.kind) {
    case Kind::kScalar:
      return n.what == "number" ? json(1.0) : n.what == "true or false" ? json(true) : json("s");
    case Kind::kNull:
      return nullptr;
    case Kind::kList: {
      json a = json::array();
      if (n.element->kind == Kind::kTagged) {
        for (const auto& [value, variant] : n.element->variants) {
          json e = json::object();
          for (const schema::Field& f : n.element->fields) e[f.key] = sample(*f.value);
          for (const schema::Field& f : variant->fields) e[f.key] = sample(*f.value);
          e[n.element->tag] = value;
          a.push_back(e);
        }
      } else {
        a.push_back(sample(*n.element));
      }
      return a;
    }
    case Kind::kMap:
    case Kind::kTagged: {
      json o = json::object();
      for (const schema::Field& f : n.fields) o[f.key] = sample(*f.value);
      if (n.kind == Kind::kTagged) {
        o[n.tag] = n.variants.front().first;
        for (const schema::Field& f : n.variants.front().second->fields) o[f.key] = sample(*f.value);
      }
      return o;
    }
    case Kind::kDict:
      return json{{"name", sample(*n.element)}};
    case Kind::kOneOf: {
      for (const schema::NodePtr& a : n.alternatives)
        if (a->kind == Kind::kMap || a->kind == Kind::kTagged) return sample(*a);
      return sample(*n.alternatives.front());
    }
  }
  return nullptr;
}

// Every mapping with declared keys in a conforming document: its JSON pointer, its dotted path and its keys.
struct MappingSite {
  json::json_pointer pointer;
  std::string path;
  std::vector<std::string> keys;
};

schema::ValueKind kind_of(const json& v) {
  if (v.is_object()) return schema::ValueKind::kMap;
  if (v.is_array()) return schema::ValueKind::kList;
  if (v.is_null()) return schema::ValueKind::kNull;
  return schema::ValueKind::kScalar;
}

// Walks the document with its schema: a dictionary's keys are the file's own names (not sites), its values
// are.
void collect(const Node& s, const json& doc, const json::json_pointer& at, const std::string& path,
             std::vector<MappingSite>& out) {
  const Node* n = schema::resolve(s, kind_of(doc));
  if (!n) return;
  if (n->kind == Kind::kList) {
    for (std::size_t i = 0; i < doc.size(); ++i)
      collect(*n->element, doc[i], at / i, path + "[" + std::to_string(i) + "]", out);
  } else if (n->kind == Kind::kDict) {
    for (auto it = doc.begin(); it != doc.end(); ++it)
      collect(*n->element, it.value(), at / it.key(), schema::member_path(path, it.key()), out);
  } else if (n->kind == Kind::kMap || n->kind == Kind::kTagged) {
    MappingSite site{at, path, {}};
    const std::string tag = n->kind == Kind::kTagged ? doc[n->tag].get<std::string>() : "";
    for (auto it = doc.begin(); it != doc.end(); ++it) {
      site.keys.push_back(it.key());
      collect(*schema::child(*n, it.key(), tag), it.value(), at / it.key(),
              schema::member_path(path, it.key()), out);
    }
    out.push_back(site);
  }
}

using test::message_of;

// A misspelling one edit away: the middle two letters swapped (or a letter doubled where they are equal).
std::string misspelt(const std::string& key) {
  std::string m = key;
  const std::size_t i = key.size() / 2 - 1;
  if (m[i] != m[i + 1])
    std::swap(m[i], m[i + 1]);
  else
    m.insert(i, 1, m[i]);
  return m;
}

void check_format(const formats::FileFormat& f, bool as_yaml) {
  const json doc = sample(*f.schema);
  auto check = [&](const json& d) {
    if (as_yaml)
      check_yaml_schema(YAML::Load(d.dump()), *f.schema, f.name);
    else
      check_json_schema(d, *f.schema, f.name);
  };
  ASSERT_NO_THROW(check(doc)) << f.name << ": the sample itself must conform: " << doc.dump();
  std::vector<MappingSite> sites;
  collect(*f.schema, doc, json::json_pointer(), "", sites);
  ASSERT_GE(sites.size(), 1u) << f.name;  // the root at least (the plant set has no other)
  int misspellings = 0;
  for (const MappingSite& site : sites) {
    json d = doc;
    d[site.pointer]["zz_not_a_key"] = 1;
    const std::string m = message_of([&] { check(d); });
    const std::string expected =
        f.name + ": " + schema::member_path(site.path, "zz_not_a_key") + ": unknown key";
    EXPECT_EQ(m.rfind(expected, 0), 0u) << f.name << " at '" << site.path << "': " << m;
    for (const std::string& key : site.keys) {
      if (key.size() < 4) continue;  // too short for a misspelling to point at one key
      json e = doc;
      json value = e[site.pointer][key];
      e[site.pointer].erase(key);
      e[site.pointer][misspelt(key)] = value;
      const std::string mm = message_of([&] { check(e); });
      EXPECT_NE(mm.find("(did you mean '" + key + "'?)"), std::string::npos)
          << f.name << " at '" << site.path << "', " << misspelt(key) << ": " << mm;
      ++misspellings;
    }
  }
  EXPECT_GT(misspellings, 0) << f.name;
}

bool is_yaml(const formats::FileFormat& f) {
  return f.name.find(".json") == std::string::npos;
}

TEST(BadInputUnknownKeys, EveryMappingOfEveryFormatRefusesAnUnknownKeyAndNamesTheNearestValidOne) {
  ASSERT_EQ(formats::all().size(), 10u);
  for (const formats::FileFormat& f : formats::all()) check_format(f, is_yaml(f));
}

TEST(BadInputUnknownKeys, DictionariesTakeTheFilesOwnNamesButTheirValuesAreChecked) {
  // The task file's `states` are named by the file; a state's own keys are declared.
  const json doc = {{"joints", {"j"}},
                    {"states", {{"any_name", {{"q", {1}}}}, {"other", {{"q", {1}}, {"qdot", {0}}}}}},
                    {"tasks", json::array()}};
  const std::string m =
      message_of([&] { check_yaml_schema(YAML::Load(doc.dump()), *formats::task_file(), "t.yaml"); });
  EXPECT_EQ(m.rfind("t.yaml: states.other.qdot: unknown key 'qdot'", 0), 0u) << m;
}

TEST(BadInputUnknownKeys, DuplicateAndMissingKeysAndValuesOfTheWrongKindAreRefusedWithTheirPath) {
  const std::string dup = message_of([&] {
    check_yaml_schema(
        YAML::Load("obstacles:\n  - {name: a, type: sphere, center: [0, 0, 0], radius: 1, radius: 2}\n"),
        *formats::scene(), "s.yaml");
  });
  EXPECT_EQ(dup, "s.yaml: obstacles[0].radius: duplicate key");
  const std::string missing = message_of([&] {
    check_yaml_schema(YAML::Load("obstacles:\n  - {name: a, type: sphere, center: [0, 0, 0]}\n"),
                      *formats::scene(), "s.yaml");
  });
  EXPECT_EQ(missing, "s.yaml: obstacles[0].radius: missing required field");
  const std::string kind =
      message_of([&] { check_yaml_schema(YAML::Load("obstacles: {a: 1}\n"), *formats::scene(), "s.yaml"); });
  EXPECT_EQ(kind.rfind("s.yaml: obstacles: expected a list, got a mapping", 0), 0u) << kind;
  const std::string json_dup = message_of([&] {
    parse_json_checked(R"({"degree": 5, "knots": [0, 1], "boundary": {"start": {"q": [0], "q": [1]}}})",
                       *formats::trajectory(), "t.json");
  });
  EXPECT_EQ(json_dup, "t.json: boundary.start.q: duplicate key");
}

// The real readers, on a copy of a shipped file with one key misspelt: each refuses it with the suggestion.
struct ReaderCase {
  const char* file;  // copied from the source tree
  const char* from;  // the key as shipped
  const char* to;    // misspelt
  const char* path;  // the path the message must name
  std::function<void(const std::string& dir)> load;
};

TEST(BadInputUnknownKeys, EveryReaderRefusesAMisspeltKeyOfItsShippedFile) {
  const std::string models = test::source_path("models");
  auto robot_with_side = [&](const std::string& side) {
    RobotModel::load(RobotFiles{models + "/ur5e.urdf", side, models + "/ur5e.srdf", ""});
  };
  const std::vector<ReaderCase> cases = {
      {"models/ur5e.collision.yaml", "capsules:", "capsule:", "capsule",
       [&](const std::string& d) { robot_with_side(d + "/ur5e.collision.yaml"); }},
      {"models/ur5e.collision.yaml", "speed_limit:", "speed_limt:", "tcp.speed_limt",
       [&](const std::string& d) { robot_with_side(d + "/ur5e.collision.yaml"); }},
      {"models/tools/gripper_2f85.yaml", "center_of_mass:", "centre_of_mass:", "centre_of_mass",
       [](const std::string& d) { Tool::load(d + "/gripper_2f85.yaml"); }},
      {"scenes/tabletop.yaml", "rotation:", "rotaton:", "robot.base.rotaton",
       [](const std::string& d) { Scene::load(d + "/tabletop.yaml"); }},
      {"scenes/kitchen_tasks.yaml", "goal: goal0", "gaol: goal0", "tasks[0].gaol",
       [&](const std::string& d) {
         TaskSet::load(d + "/kitchen_tasks.yaml", RobotModel::load(models + "/ur5e.urdf"));
       }},
      {"fuzz/corpus/trajectory/kitchen_task0_real", "\"worst_margins\":", "\"worst_margin\":", "worst_margin",
       [](const std::string& d) { read_trajectory_json(d + "/kitchen_task0_real"); }},
  };
  for (const ReaderCase& c : cases) {
    const std::string dir = test::temp_dir("unknown_keys");
    const std::string name = std::filesystem::path(c.file).filename().string();
    std::filesystem::copy_file(test::source_path(c.file), dir + "/" + name);
    test::edit_file(dir + "/" + name, c.from, c.to);
    const std::string m = message_of([&] { c.load(dir); });
    std::string key = std::string(c.from).substr(0, std::string(c.from).find(':'));
    key.erase(std::remove(key.begin(), key.end(), '"'), key.end());
    EXPECT_NE(m.find(dir + "/" + name + ": " + c.path + ": unknown key"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean '" + key + "'"), std::string::npos) << m;
  }
}

TEST(BadInputUnknownKeys, EveryShippedFileOfEveryFormatIsReadByItsSchema) {
  // A reader that asked for a key its schema does not declare would throw std::logic_error here.
  const std::string root = test::source_path("");
  int read = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root + "/models")) {
    const std::string p = entry.path().string();
    if (p.size() > 5 && p.substr(p.size() - 5) == ".urdf") {
      const RobotModel robot = RobotModel::load(p);
      EXPECT_GT(robot.dof(), 0) << p;
      ++read;
    }
  }
  for (const auto& entry : std::filesystem::directory_iterator(root + "/models/tools")) {
    EXPECT_NO_THROW(Tool::load(entry.path().string())) << entry.path();
    ++read;
  }
  for (const auto& entry : std::filesystem::directory_iterator(root + "/scenes")) {
    const std::string p = entry.path().string();
    if (p.find(".yaml") == std::string::npos) continue;
    if (p.find("_tasks") != std::string::npos) {
      // The robot a task set is for: its `robot:` line names the URDF's robot.
      const YAML::Node doc = YAML::LoadFile(p);
      const std::string robot = doc["robot"] ? doc["robot"].as<std::string>() : "ur5e";
      EXPECT_NO_THROW(TaskSet::load(p, RobotModel::load(root + "/models/" + robot + ".urdf"))) << p;
    } else {
      EXPECT_NO_THROW(Scene::load(p)) << p;
    }
    ++read;
  }
  EXPECT_GE(read, 19);  // 6 robots (and their side files), 1 tool, 6 scenes, 7 task sets
}

TEST(BadInputUnknownKeys, TheCliRefusesAMisspeltKeyWithExitTwoAndOneLine) {
  const std::string dir = test::model_copies("unknown_keys_cli");
  test::edit_file(dir + "/ur5e.collision.yaml", "capsules:", "capsule:");
  const test::CliResult r = test::run_knotspan("plan-and-verify --task 27 --no-video --no-plot --robot " +
                                               dir + "/ur5e.urdf --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("capsule: unknown key 'capsule' (did you mean 'capsules'?)"), std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out")) << "nothing is written for bad input";
}

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

TEST(BadInputUnknownKeys, TheDocumentedFormatsAreTheSchemasTheReadersEnforce) {
  const test::CliResult r = test::run_knotspan("formats");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string doc = test::read_text(test::source_path("docs/formats.md"));
  const std::string marker = "prints one.\n\n";
  ASSERT_NE(doc.find(marker), std::string::npos);
  EXPECT_EQ(doc.substr(doc.find(marker) + marker.size()), r.out)
      << "docs/formats.md is stale: regenerate its body with `knotspan formats`";
}

}  // namespace
}  // namespace knotspan
