#pragma once
// The one error type for bad input: the message names the file, the field and the value.
#include <stdexcept>
#include <string>

namespace knotspan {

/// What a message may hold: one line of printable text. Line breaks and tabs (third-party parsers' messages
/// span lines) become spaces, other control bytes and bytes that are not UTF-8 (a binary file quoted as a
/// value) become \xNN, and past kMaxMessageBytes the rest is cut and counted.
std::string one_line(const std::string& text);
inline constexpr std::size_t kMaxMessageBytes = 1000;

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(one_line(message)) {}
};

/// "file: field: what" with empty parts left out.
std::string input_message(const std::string& file, const std::string& field, const std::string& what);

/// Throws InputError(input_message(file, field, what)).
[[noreturn]] void throw_input_error(const std::string& file, const std::string& field,
                                    const std::string& what);

}  // namespace knotspan
