#pragma once
// A program fed through its standard input (ffmpeg, gnuplot): started without a shell, its standard error
// kept for the error message instead of mixed into ours, and killed and reaped by the CLI's interrupt
// handler while it runs (planner/io/interrupt_cleanup.hpp), so that it never writes on after an interrupt.
#include <sys/types.h>

#include <string>
#include <vector>

#include "planner/io/interrupt_cleanup.hpp"

namespace knotspan {

// Whether `name` is an executable file in a folder of $PATH.
bool program_on_path(const std::string& name);

class PipedProgram {
 public:
  // argv[0] is looked up on $PATH. Throws SimError when it cannot start.
  explicit PipedProgram(const std::vector<std::string>& argv);
  ~PipedProgram();  // not finished: kills and reaps the program
  PipedProgram(const PipedProgram&) = delete;
  PipedProgram& operator=(const PipedProgram&) = delete;

  // False once the program stopped reading (it exited; finish() says why).
  bool write(const void* data, std::size_t size);

  struct Result {
    int exit_status = -1;  // 0: success; -1: killed by a signal
    std::string error_text;  // the last lines it wrote to its standard error, on one line
    bool ok() const { return exit_status == 0; }
  };
  // Closes its input and waits for it.
  Result finish();

 private:
  pid_t pid_ = -1;
  int input_ = -1, errors_ = -1;
  InterruptCleanup cleanup_;
};

}  // namespace knotspan
