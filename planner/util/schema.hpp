#pragma once
// The declared schema of a file format: which keys each mapping of it may hold, which of them are required,
// and what kind of value each one takes. One declaration per format is read three ways:
//   - check_yaml_schema / check_json_schema refuse a document with an unknown key (naming the nearest
//   declared
//     one), a duplicate key, a missing required key or a value of the wrong kind, before the format's reader
//     runs, so a misspelt key can never be dropped without a word;
//   - the reader may only ask for keys the schema declares (YamlField checks it when given the schema), so
//   the
//     declaration cannot fall behind the reader;
//   - describe() prints the format for the documentation and for `knotspan formats`.
// Values are checked only for their kind here (scalar, list, mapping): the readers check numbers, ranges and
// names, with the file's own words.
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace knotspan::schema {

struct Node;
using NodePtr = std::shared_ptr<const Node>;

struct Field {
  std::string key;
  bool required = false;
  NodePtr value;
  std::string doc;  // one line for the documentation
};

enum class Kind {
  kScalar,  // a number, a string or true/false: `what` says which (the reader checks it)
  kNull,    // JSON null or an empty YAML value (an alternative of kOneOf: "none")
  kList,    // every element is `element`
  kMap,     // the declared `fields` only
  kDict,    // keys the file itself defines (joint names, state names), every value `element`
  kTagged,  // a mapping whose field `tag` picks a variant: `fields` (common to all) plus the variant's own
  kOneOf,   // alternatives told apart by the value's kind (scalar, list or mapping), at most one of each
};

struct Node {
  Kind kind = Kind::kScalar;
  // kScalar: "number", "string", "path", ...; kList: its shape ("[x, y, z]"); kDict: its keys; kTagged: the
  // thing it describes ("obstacle"). For documentation and errors.
  std::string what;
  NodePtr element;                                        // kList, kDict
  std::vector<Field> fields;                              // kMap, kTagged
  std::string tag;                                        // kTagged
  std::vector<std::pair<std::string, NodePtr>> variants;  // kTagged: tag value -> a kMap of its own fields
  std::vector<NodePtr> alternatives;                      // kOneOf
};

// Builders, so that a format's declaration reads like the file it describes.
NodePtr scalar(std::string what);
NodePtr null_value();
NodePtr list(NodePtr element, std::string what = "");
NodePtr map(std::vector<Field> fields);
NodePtr dict(NodePtr element, std::string what);
// `what` names the thing the tag's value chooses, for errors ("unknown obstacle type 'cone'").
NodePtr tagged(std::string tag, std::vector<Field> common,
               std::vector<std::pair<std::string, NodePtr>> variants, std::string what = "");
// `what`, when given, is how the documentation names the value (its alternatives are then not spelt out).
NodePtr one_of(std::vector<NodePtr> alternatives, std::string what = "");
Field required(std::string key, NodePtr value, std::string doc = "");
Field optional(std::string key, NodePtr value, std::string doc = "");

// Common values.
NodePtr number();
NodePtr text();
NodePtr boolean();
NodePtr vec3(std::string what = "[x, y, z]");
NodePtr rotation();  // a 3x3 row-major list of rows, or {quaternion: [w, x, y, z]}

// The kind of a value as it is in a document, for matching kOneOf and for errors.
enum class ValueKind { kScalar, kNull, kList, kMap };
const char* value_kind_name(ValueKind k);  // "a scalar", "nothing", "a list", "a mapping"

// The schema node that applies to a value of kind `k` (kOneOf resolved to its alternative), or nullptr when
// no alternative takes that kind.
const Node* resolve(const Node& node, ValueKind k);
// The declared fields of a mapping node for a given tag value (kTagged: common plus the variant's; empty tag:
// common only); nullptr when the variant is unknown.
std::vector<const Field*> fields_of(const Node& node, const std::string& tag_value);
// The node a reader gets for `key` of a mapping described by `node` (tag_value for kTagged), or nullptr when
// the key is not declared there. kDict answers its element for every key.
const Node* child(const Node& node, const std::string& key, const std::string& tag_value);

// "robot.base" + "rotation" -> "robot.base.rotation" (the paths every message names).
std::string member_path(const std::string& path, const std::string& key);

// The declared name nearest to `word` by edit distance, if near enough to be a likely misspelling ("" if
// none).
std::string nearest(const std::string& word, const std::vector<std::string>& names);
// "unknown key 'rotatoin' (did you mean 'rotation'?; expected one of name, type, center, ...)"
std::string unknown_key_message(const std::string& word, const std::vector<std::string>& names,
                                const char* noun = "key");

// A human description of the format, one line per field, indented like the file.
std::string describe(const Node& root);

}  // namespace knotspan::schema
