#include "sim/gnuplot.hpp"

#include "sim/piped_program.hpp"
#include "sim/sim_error.hpp"

namespace knotspan {

std::string gnuplot_output(const StagedFile& png) {
  std::string quoted = "'";
  for (char c : png.temp_path()) quoted += c == '\'' ? std::string("''") : std::string(1, c);  // '' is one '
  return "set output " + quoted + "'\n";
}

void run_gnuplot(const std::string& script, const StagedFile& png) {
  if (!program_on_path("gnuplot"))
    throw SimError("cannot write " + png.path() + ": gnuplot not found on PATH (install gnuplot-nox)");
  PipedProgram gnuplot({"gnuplot"});
  gnuplot.write(script.data(), script.size());  // a gnuplot that stopped reading says why in finish()
  const PipedProgram::Result result = gnuplot.finish();
  if (!result.ok() || png.size() <= 0)
    throw OutputError("cannot write " + png.path() + ": gnuplot failed (exit status " +
                      std::to_string(result.exit_status) + ")" +
                      (result.error_text.empty() ? std::string() : ": " + result.error_text));
}

}  // namespace knotspan
