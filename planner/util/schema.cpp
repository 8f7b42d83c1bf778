#include "planner/util/schema.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace knotspan::schema {

namespace {

NodePtr make(Node n) {
  return std::make_shared<const Node>(std::move(n));
}

bool takes(Kind node, ValueKind value) {
  switch (node) {
    case Kind::kScalar:
      return value == ValueKind::kScalar;
    case Kind::kNull:
      return value == ValueKind::kNull;
    case Kind::kList:
      return value == ValueKind::kList;
    case Kind::kMap:
    case Kind::kDict:
    case Kind::kTagged:
      return value == ValueKind::kMap;
    case Kind::kOneOf:
      return false;
  }
  return false;
}

// Optimal string alignment distance: edits, with a swap of neighbours as one ("rotatoin", "gaol").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void describe_node(const Node& n, int indent, std::ostringstream& os);

std::string summary(const Node& n) {
  switch (n.kind) {
    case Kind::kScalar:
      return n.what;
    case Kind::kNull:
      return "nothing (null)";
    case Kind::kList:
      if (!n.what.empty()) return n.what;
      return n.element->kind == Kind::kMap || n.element->kind == Kind::kTagged
                 ? "list"
                 : "list of " + summary(*n.element);
    case Kind::kMap:
    case Kind::kTagged:
      return "mapping";
    case Kind::kDict:
      return "mapping of " + n.what;
    case Kind::kOneOf: {
      if (!n.what.empty()) return n.what;
      std::string s;
      for (const NodePtr& a : n.alternatives) s += (s.empty() ? "" : " | ") + summary(*a);
      return s;
    }
  }
  return "";
}

void describe_fields(const std::vector<Field>& fields, int indent, std::ostringstream& os) {
  for (const Field& f : fields) {
    os << std::string(indent, ' ') << f.key << ": " << summary(*f.value) << (f.required ? "  (required)" : "")
       << (f.doc.empty() ? "" : "  # " + f.doc) << "\n";
    describe_node(*f.value, indent + 2, os);
  }
}

void describe_node(const Node& n, int indent, std::ostringstream& os) {
  const std::string pad(indent, ' ');
  switch (n.kind) {
    case Kind::kScalar:
    case Kind::kNull:
      return;
    case Kind::kList:
      if (n.element->kind == Kind::kMap || n.element->kind == Kind::kTagged) {
        os << pad << "- each:\n";
        describe_node(*n.element, indent + 2, os);
      }
      return;
    case Kind::kMap:
      describe_fields(n.fields, indent, os);
      return;
    case Kind::kDict:
      os << pad << "<" << n.what << ">: " << summary(*n.element) << "\n";
      describe_node(*n.element, indent + 2, os);
      return;
    case Kind::kTagged:
      describe_fields(n.fields, indent, os);
      for (const auto& [value, variant] : n.variants) {
        os << pad << "# " << n.tag << ": " << value << "\n";
        describe_fields(variant->fields, indent, os);
      }
      return;
    case Kind::kOneOf:
      if (!n.what.empty()) return;
      for (const NodePtr& a : n.alternatives)
        if (a->kind == Kind::kMap || a->kind == Kind::kTagged || a->kind == Kind::kDict) {
          os << pad << "# as a mapping:\n";
          describe_node(*a, indent, os);
        }
      return;
  }
}

}  // namespace

NodePtr scalar(std::string what) {
  Node n;
  n.kind = Kind::kScalar;
  n.what = std::move(what);
  return make(std::move(n));
}

NodePtr null_value() {
  Node n;
  n.kind = Kind::kNull;
  return make(std::move(n));
}

NodePtr list(NodePtr element, std::string what) {
  Node n;
  n.kind = Kind::kList;
  n.element = std::move(element);
  n.what = std::move(what);
  return make(std::move(n));
}

NodePtr map(std::vector<Field> fields) {
  Node n;
  n.kind = Kind::kMap;
  n.fields = std::move(fields);
  return make(std::move(n));
}

NodePtr dict(NodePtr element, std::string what) {
  Node n;
  n.kind = Kind::kDict;
  n.element = std::move(element);
  n.what = std::move(what);
  return make(std::move(n));
}

NodePtr tagged(std::string tag, std::vector<Field> common,
               std::vector<std::pair<std::string, NodePtr>> variants, std::string what) {
  Node n;
  n.what = std::move(what);
  n.kind = Kind::kTagged;
  n.tag = std::move(tag);
  n.fields = std::move(common);
  n.variants = std::move(variants);
  return make(std::move(n));
}

NodePtr one_of(std::vector<NodePtr> alternatives, std::string what) {
  Node n;
  n.what = std::move(what);
  n.kind = Kind::kOneOf;
  n.alternatives = std::move(alternatives);
  return make(std::move(n));
}

Field required(std::string key, NodePtr value, std::string doc) {
  return Field{std::move(key), true, std::move(value), std::move(doc)};
}

Field optional(std::string key, NodePtr value, std::string doc) {
  return Field{std::move(key), false, std::move(value), std::move(doc)};
}

NodePtr number() {
  static const NodePtr n = scalar("number");
  return n;
}

NodePtr text() {
  static const NodePtr n = scalar("string");
  return n;
}

NodePtr boolean() {
  static const NodePtr n = scalar("true or false");
  return n;
}

NodePtr vec3(std::string what) {
  return list(number(), std::move(what));
}

NodePtr rotation() {
  static const NodePtr n =
      one_of({list(vec3("[r1, r2, r3]"), "[[3 numbers], [3], [3]] (row-major)"),
              map({required("quaternion", list(number(), "[w, x, y, z]"), "unit quaternion")})},
             "[[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]] (row-major) or {quaternion: [w, x, y, z]}");
  return n;
}

const char* value_kind_name(ValueKind k) {
  switch (k) {
    case ValueKind::kScalar:
      return "a scalar";
    case ValueKind::kNull:
      return "nothing";
    case ValueKind::kList:
      return "a list";
    case ValueKind::kMap:
      return "a mapping";
  }
  return "?";
}

const Node* resolve(const Node& node, ValueKind k) {
  if (node.kind != Kind::kOneOf) return takes(node.kind, k) ? &node : nullptr;
  for (const NodePtr& a : node.alternatives)
    if (const Node* r = resolve(*a, k)) return r;
  return nullptr;
}

std::vector<const Field*> fields_of(const Node& node, const std::string& tag_value) {
  std::vector<const Field*> out;
  for (const Field& f : node.fields) out.push_back(&f);
  if (node.kind == Kind::kTagged && !tag_value.empty()) {
    const auto it = std::find_if(node.variants.begin(), node.variants.end(),
                                 [&](const auto& v) { return v.first == tag_value; });
    if (it == node.variants.end()) return {};
    for (const Field& f : it->second->fields) out.push_back(&f);
  }
  return out;
}

const Node* child(const Node& node, const std::string& key, const std::string& tag_value) {
  if (node.kind == Kind::kDict) return node.element.get();
  for (const Field* f : fields_of(node, tag_value))
    if (f->key == key) return f->value.get();
  return nullptr;
}

std::string member_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string nearest(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = 0;
  for (const std::string& n : names) {
    const std::size_t d = edit_distance(lower(word), lower(n));
    if (best.empty() || d < best_d) best = n, best_d = d;
  }
  // Two edits, and never more than half the word: "capsule" -> "capsules", "gaol" -> "goal", not "xyz" ->
  // "rpy".
  if (best.empty() || best_d > 2 || 2 * best_d > word.size()) return "";
  return best;
}

std::string unknown_key_message(const std::string& word, const std::vector<std::string>& names,
                                const char* noun) {
  std::string m = std::string("unknown ") + noun + " '" + word + "'";
  const std::string near = nearest(word, names);
  if (!near.empty()) m += " (did you mean '" + near + "'?)";
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return m + "; expected " + (names.size() == 1 ? "" : "one of ") + list;
}

std::string describe(const Node& root) {
  std::ostringstream os;
  describe_node(root, 0, os);
  return os.str();
}

}  // namespace knotspan::schema
