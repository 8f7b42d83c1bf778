#include "planner/util/content_hash.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "planner/util/errors.hpp"

namespace knotspan {

std::uint64_t fnv1a64(const std::string& bytes) {
  constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t h = kOffsetBasis;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= kPrime;
  }
  return h;
}

std::string file_content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, "", "cannot open for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw_input_error(path, "", "read failed");
  return content_hash(buffer.str());
}

std::string content_hash(const std::string& bytes) {
  char text[40];
  std::snprintf(text, sizeof(text), "fnv1a64:%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return text;
}

}  // namespace knotspan
