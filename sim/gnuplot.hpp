#pragma once
// PNG plots through Debian's gnuplot (gnuplot-nox): a script piped to `gnuplot` that draws into a staged file's
// temporary (planner/io/atomic_file.hpp), which the caller commits.
#include <string>

#include "planner/io/atomic_file.hpp"

namespace knotspan {

// `set output '<png's temporary>'` for a script, the name quoted for gnuplot.
std::string gnuplot_output(const StagedFile& png);

// Runs the script. Throws SimError when gnuplot is not on PATH or cannot start, OutputError naming the file
// and gnuplot's message when it fails or writes nothing.
void run_gnuplot(const std::string& script, const StagedFile& png);

}  // namespace knotspan
