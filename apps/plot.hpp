#pragma once
// PNG plots through Debian's gnuplot (gnuplot-nox): the script is piped to `gnuplot`.
#include <string>

namespace knotspan::cli {
// Returns an empty string on success, else why it failed (gnuplot missing, script error).
std::string run_gnuplot(const std::string& script);
}  // namespace knotspan::cli
