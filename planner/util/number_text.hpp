#pragma once
// Numbers as messages print them: %g, so that 1e300 is "1e+300" and not 301 digits (std::to_string's %f), and
// ratios with enough digits that an overshoot never prints as "1".
#include <string>

namespace knotspan {

// %.*g with `digits` significant digits (default 6).
std::string number_text(double v, int digits = 6);

// A ratio to a limit: at least 4 significant digits, more where fewer would hide that it is above (or below)
// 1 (1.0005 prints "1.0005", never "1" or "1.001").
std::string ratio_text(double r);

// The fewest %g digits that read back as exactly v (1.94822, not 1.9482200000000001): for files that
// hand numbers on to other programs.
std::string exact_number_text(double v);

}  // namespace knotspan
