#pragma once
// The one walk that holds a document against its schema, for any tree type. `Tree` adapts a document's
// values:
//   static ValueKind kind(const Value&);
//   static std::string scalar(const Value&);                        // the text of a scalar
//   static std::size_t size(const Value&);  static Value element(const Value&, std::size_t);   // lists
//   template <class F> static void each_member(const Value&, F f);  // maps: f(key, value) in file order;
//                                                                    // throws via `fail` on a key that is no
//                                                                    string
// Used by yaml_reader.cpp and json_reader.cpp only.
#include <algorithm>
#include <functional>
#include <set>
#include <string>

#include "planner/util/schema.hpp"

namespace knotspan::schema {

// Throws: (path, what).
using Fail = std::function<void(const std::string& path, const std::string& what)>;

inline std::string expected_kinds(const Node& n) {
  if (n.kind != Kind::kOneOf) {
    switch (n.kind) {
      case Kind::kScalar:
        return n.what.empty() ? "a scalar" : n.what;
      case Kind::kNull:
        return "nothing";
      case Kind::kList:
        return "a list";
      default:
        return "a mapping";
    }
  }
  std::string s;
  for (const NodePtr& a : n.alternatives) s += (s.empty() ? "" : " or ") + expected_kinds(*a);
  return s;
}

template <class Tree>
void check_against(const typename Tree::Value& v, const Node& s, const std::string& path, const Fail& fail) {
  const ValueKind k = Tree::kind(v);
  const Node* node = resolve(s, k);
  if (!node) {
    fail(path, std::string("expected ") + expected_kinds(s) + ", got " + value_kind_name(k));
    return;
  }
  switch (node->kind) {
    case Kind::kScalar:
    case Kind::kNull:
    case Kind::kOneOf:
      return;
    case Kind::kList:
      for (std::size_t i = 0; i < Tree::size(v); ++i)
        check_against<Tree>(Tree::element(v, i), *node->element, path + "[" + std::to_string(i) + "]", fail);
      return;
    case Kind::kDict: {
      std::set<std::string> seen;
      Tree::each_member(v, [&](const std::string& key, const typename Tree::Value& m) {
        if (!seen.insert(key).second) fail(member_path(path, key), "duplicate key");
        check_against<Tree>(m, *node->element, member_path(path, key), fail);
      });
      return;
    }
    case Kind::kMap:
    case Kind::kTagged: {
      std::string tag_value;
      if (node->kind == Kind::kTagged) {
        bool found = false;
        Tree::each_member(v, [&](const std::string& key, const typename Tree::Value& m) {
          if (key != node->tag || found) return;
          found = true;
          const std::string p = member_path(path, key);
          if (Tree::kind(m) != ValueKind::kScalar) fail(p, "expected a scalar");
          tag_value = Tree::scalar(m);
          std::vector<std::string> names;
          for (const auto& variant : node->variants) names.push_back(variant.first);
          const std::string noun = node->what.empty() ? node->tag : node->what + " " + node->tag;
          if (fields_of(*node, tag_value).empty())
            fail(p, unknown_key_message(tag_value, names, noun.c_str()));
        });
        if (!found) {
          // Without the tag no variant applies; a key no variant knows is the likelier mistake ("tpye").
          std::vector<std::string> any;
          for (const Field& f : node->fields) any.push_back(f.key);
          for (const auto& variant : node->variants)
            for (const Field& f : variant.second->fields) any.push_back(f.key);
          Tree::each_member(v, [&](const std::string& key, const typename Tree::Value&) {
            if (std::find(any.begin(), any.end(), key) == any.end())
              fail(member_path(path, key), unknown_key_message(key, any));
          });
          fail(member_path(path, node->tag), "missing required field");
        }
      }
      const std::vector<const Field*> fields = fields_of(*node, tag_value);
      std::vector<std::string> names;
      for (const Field* f : fields) names.push_back(f->key);
      std::set<std::string> seen;
      Tree::each_member(v, [&](const std::string& key, const typename Tree::Value& m) {
        const std::string p = member_path(path, key);
        if (!seen.insert(key).second) fail(p, "duplicate key");
        const Field* f = nullptr;
        for (const Field* c : fields)
          if (c->key == key) f = c;
        if (!f) fail(p, unknown_key_message(key, names));
        // An empty optional value is an absent one, as the readers treat it (`has` is false).
        if (Tree::kind(m) == ValueKind::kNull && !resolve(*f->value, ValueKind::kNull)) {
          if (f->required) fail(p, "missing required field");
          return;
        }
        check_against<Tree>(m, *f->value, p, fail);
      });
      for (const Field* f : fields)
        if (f->required && !seen.count(f->key)) fail(member_path(path, f->key), "missing required field");
      return;
    }
  }
}

}  // namespace knotspan::schema
