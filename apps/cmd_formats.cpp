// `knotspan formats`: every file format knotspan reads, printed from the declared schemas the readers enforce
// (planner/formats/file_formats.hpp), so the description cannot differ from what is accepted.
#include <cstdio>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "planner/formats/file_formats.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::cli {

std::string formats_text(const std::string& only) {
  std::string out;
  bool found = false;
  for (const formats::FileFormat& f : formats::all()) {
    if (!only.empty() && f.name != only) continue;
    found = true;
    out += "## " + f.name + "\n" + f.description + (f.example.empty() ? "" : "; e.g. " + f.example) +
           "\n\n```yaml\n" + schema::describe(*f.schema) + "```\n\n";
  }
  if (only.empty() || only == "srdf") {
    found = true;
    out +=
        "## srdf\nMoveIt's SRDF (XML): the elements of <robot> knotspan accepts, and the attributes it "
        "reads\n\n";
    for (const formats::XmlElement& e : formats::srdf_elements()) {
      std::string attributes;
      for (const std::string& a : e.attributes) attributes += (attributes.empty() ? "" : ", ") + a;
      out +=
          "- `<" + e.name + ">`" + (attributes.empty() ? "" : " (" + attributes + ")") + ": " + e.doc + "\n";
    }
    out += "\n";
  }
  if (!found) {
    std::vector<std::string> names;
    for (const formats::FileFormat& f : formats::all()) names.push_back(f.name);
    names.push_back("srdf");
    throw_input_error("", "format", schema::unknown_key_message(only, names, "format"));
  }
  return out;
}

void add_formats_command(CLI::App& root, int& exit_code) {
  auto* cmd = root.add_subcommand(
      "formats",
      "print every file format knotspan reads (the schemas its readers enforce: unknown keys are errors)");
  auto only = std::make_shared<std::string>();
  cmd->add_option("format", *only,
                  "one format only, e.g. scene, 'side file', tool, 'task file', trajectory.json");
  cmd->callback([only, &exit_code] {
    std::printf("%s", formats_text(*only).c_str());
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
