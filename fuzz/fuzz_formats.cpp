// The schema check of every declared file format on arbitrary bytes: the first byte picks the format
// (formats::all()), the rest is the document. A conforming document or an InputError, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "planner/formats/file_formats.hpp"
#include "planner/util/json_reader.hpp"
#include "planner/util/yaml_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const auto& all = knotspan::formats::all();
  const knotspan::formats::FileFormat& f = all[data[0] % all.size()];
  const bool json = f.name.find(".json") != std::string::npos;
  static const std::string path = knotspan::fuzz::scratch_dir() + "/document";
  knotspan::fuzz::write_file(path, data + 1, size - 1);
  knotspan::fuzz::expect_input_error_only("schema check", [&] {
    if (json)
      knotspan::read_json_checked(path, *f.schema, f.name);
    else
      knotspan::YamlField::load_file(path, f.schema);
  });
  return 0;
}
