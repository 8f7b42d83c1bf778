#pragma once
// What a SIGINT or SIGTERM must undo so that an interrupted command leaves its output folder as it was: the
// temporary files of outputs still being written, the programs writing them (ffmpeg, gnuplot) and the folders
// (and their lock files) that the command created and has not filled. Each is registered for as long as it
// exists (InterruptCleanup, held by StagedFile, OutputFolder and the pipe to a program). The handler that
// install_interrupt_cleanup() sets kills and reaps those programs, removes those files and empty folders,
// and then dies of the signal, as the default action would.
//
// The handler may run on any thread at any moment, so the registry is a list of fixed-size slots that is
// never freed (a slot is reused once released), read without locks or allocation.
#include <sys/types.h>

#include <string>

namespace knotspan {

// For the command-line program: SIGINT and SIGTERM run the cleanup above; SIGXFSZ is ignored, so that a file
// size limit (RLIMIT_FSIZE) is a failed write (EFBIG) reported like a full disk, not a silent kill. Idempotent.
void install_interrupt_cleanup();

class InterruptCleanup {
 public:
  InterruptCleanup() = default;
  static InterruptCleanup remove_file(const std::string& path);
  static InterruptCleanup remove_empty_folder(const std::string& path);
  static InterruptCleanup kill_program(pid_t pid);
  InterruptCleanup(InterruptCleanup&& other) noexcept;
  InterruptCleanup& operator=(InterruptCleanup&& other) noexcept;
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;
  ~InterruptCleanup() { release(); }
  void release();  // no longer to be undone (committed, removed, or reaped)

  struct Slot;

 private:
  explicit InterruptCleanup(Slot* slot) : slot_(slot) {}
  Slot* slot_ = nullptr;
};

}  // namespace knotspan
