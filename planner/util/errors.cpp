#include "planner/util/errors.hpp"

namespace knotspan {

std::string input_message(const std::string& file, const std::string& field, const std::string& what) {
  std::string m;
  if (!file.empty()) m += file + ": ";
  if (!field.empty()) m += field + ": ";
  return m + what;
}

void throw_input_error(const std::string& file, const std::string& field, const std::string& what) {
  throw InputError(input_message(file, field, what));
}

}  // namespace knotspan
