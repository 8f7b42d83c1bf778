#pragma once
// The one error type for bad input: the message names the file, the field and the value.
#include <stdexcept>
#include <string>

namespace knotspan {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// "file: field: what" with empty parts left out.
std::string input_message(const std::string& file, const std::string& field, const std::string& what);

[[noreturn]] void throw_input_error(const std::string& file, const std::string& field,
                                    const std::string& what);

}  // namespace knotspan
