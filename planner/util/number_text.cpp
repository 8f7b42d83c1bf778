#include "planner/util/number_text.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace knotspan {

std::string number_text(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string ratio_text(double r) {
  if (!std::isfinite(r) || r == 1.0) return number_text(r, 4);
  // The fewest digits (from 4) whose printed value is on the same side of 1 as r.
  for (int digits = 4; digits < 17; ++digits) {
    const std::string s = number_text(r, digits);
    const double printed = std::strtod(s.c_str(), nullptr);
    if ((printed - 1.0) * (r - 1.0) > 0.0) return s;
  }
  return number_text(r, 17);
}

std::string exact_number_text(double v) {
  if (!std::isfinite(v)) return number_text(v);
  for (int digits = 1; digits < 17; ++digits) {
    const std::string s = number_text(v, digits);
    if (std::strtod(s.c_str(), nullptr) == v) return s;
  }
  return number_text(v, 17);
}

}  // namespace knotspan
