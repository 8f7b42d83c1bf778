#pragma once
// Output files are never seen half-written. Each is written under a temporary name in its own folder
// (".<name>.knotspan-<pid>-<6 characters><extension of name>", on the same file system, so that the rename is
// atomic), flushed to disk (fsync) and closed, and only then renamed over its final name. A temporary that is
// not committed is removed: by the destructor (any exception), and on SIGINT/SIGTERM by the CLI's handler
// (interrupt_cleanup.hpp); one left by a killed process is removed by the next run in that folder
// (output_folder.hpp). So a failure leaves the older file, complete, or no file; never a truncated one.
#include <stdexcept>
#include <string>

#include "planner/io/interrupt_cleanup.hpp"

namespace knotspan {

/// An output could not be written: disk full (ENOSPC), file size limit (EFBIG), I/O error, quota, or a writer
/// program that failed. The message names the file and the system's reason. Not bad input (the path was
/// checked before the run; see output_folder.hpp) and not an internal error: the CLI exits 5 (exit_codes.hpp).
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message, bool folder_unchanged = true)
      : std::runtime_error(message), folder_unchanged_(folder_unchanged) {}
  /// False only when a commit failed after it had changed the folder (the message says how).
  bool folder_unchanged() const { return folder_unchanged_; }

 private:
  bool folder_unchanged_;
};

/// "cannot write <path>: <strerror(error)>"
[[noreturn]] void throw_output_error(const std::string& path, int error);

/// Whether a file name is one of the temporaries above, and if so the pid of the process that made it.
bool is_temporary_name(const std::string& name, long* pid = nullptr);

class StagedFile {
 public:
  /// Creates the temporary beside `path` (mode 0666 less the umask, as a plain open would). OutputError.
  explicit StagedFile(const std::string& path);
  ~StagedFile();  ///< unless committed: removes the temporary
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  const std::string& path() const { return path_; }       // the final name
  const std::string& temp_path() const { return temp_; }  // where the bytes go, also for another program

  void write(const std::string& bytes);  ///< appends; OutputError
  /// fsync (unless !sync) and close; for bytes another program wrote into temp_path() too (same file).
  /// OutputError. Without the fsync the rename is as atomic, only not proof against a power cut: for bulk
  /// files like video frames, where it costs ~15 ms a file on a virtual disk.
  void close(bool sync = true);
  long long size() const;  ///< bytes in the temporary now
  /// close() if still open, then rename over path(). OutputError; the temporary is removed on failure.
  void commit();

 private:
  std::string path_, temp_;
  int fd_ = -1;
  bool committed_ = false;
  InterruptCleanup cleanup_;
};

/// One complete file: StagedFile, write, commit.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace knotspan
