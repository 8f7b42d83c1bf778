#include "planner/util/errors.hpp"

#include <cstdio>

namespace knotspan {

namespace {

// Length of the UTF-8 sequence starting at s[i], or 0 when it is not one.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  return n;
}

}  // namespace

std::string one_line(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size() && out.size() < kMaxMessageBytes) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b == '\n' || b == '\r' || b == '\t') {
      // A run of line breaks and indentation is one space.
      if (!out.empty() && out.back() != ' ') out += ' ';
      while (i < text.size() && (text[i] == '\n' || text[i] == '\r' || text[i] == '\t' || text[i] == ' '))
        ++i;
      continue;
    }
    const std::size_t n = utf8_length(text, i);
    if (n == 0 || b < 0x20 || b == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", b);
      out += hex;
      ++i;
      continue;
    }
    out.append(text, i, n);
    i += n;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (i < text.size()) out += " ... (" + std::to_string(text.size() - i) + " more bytes)";
  return out;
}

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
