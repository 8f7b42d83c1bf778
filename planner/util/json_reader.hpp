#pragma once
// Checked reading of JSON documents against their declared schema (planner/util/schema.hpp), like YamlField
// for YAML: a duplicate key (which nlohmann's parser would silently resolve to the last), an unknown or
// missing key and a value of the wrong kind are InputErrors naming the file and the path.
#include <nlohmann/json.hpp>
#include <string>

#include "planner/util/schema.hpp"

namespace knotspan {

// Parses `text` (from `file`, for messages), refusing duplicate keys, and holds it against `schema`.
nlohmann::json parse_json_checked(const std::string& text, const schema::Node& schema,
                                  const std::string& file);
// Reads and parses `file`; `what` names it in the can't-open message ("trajectory", "bench configuration").
nlohmann::json read_json_checked(const std::string& file, const schema::Node& schema,
                                 const std::string& what);

void check_json_schema(const nlohmann::json& root, const schema::Node& schema, const std::string& file);

}  // namespace knotspan
