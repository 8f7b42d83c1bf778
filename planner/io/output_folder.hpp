#pragma once
// The folder one run writes its outputs into, and the checks of output paths.
//
// Checked first: check_output_folder and check_output_file refuse, as bad input naming the flag, a path that
// cannot take outputs (it is a file, it lies under a file, its folder is not writable), so that a command
// finds it before it reads a file for work or plans.
//
// One run per folder: opening an OutputFolder creates it (and its missing parents) and takes an exclusive
// lock (flock on <dir>/.knotspan.lock, which the kernel releases however the process ends). A second run does
// not wait: it is bad input naming the folder and the pid of the run that holds it. The holder then removes
// the temporaries that killed processes left (atomic_file.hpp).
//
// The run stages its files (each written in full under a temporary name) and commit() puts them in place:
// it closes and syncs every staged file, removes the older files that would no longer match (`replaces`,
// e.g. the verification of another trajectory) and the older verdict, then renames the staged files in
// staging order, the verdict last. So the folder always shows the older run's files, the new ones, or a mix
// without a verdict, never a verdict beside files it did not judge; and a run that fails or is interrupted
// before commit() changes nothing (the folders it created are removed again).
#include <memory>
#include <string>
#include <vector>

#include "planner/io/atomic_file.hpp"
#include "planner/io/interrupt_cleanup.hpp"

namespace knotspan {

inline constexpr const char* kOutputLockFile = ".knotspan.lock";

// InputError naming `dir` and `field` unless `dir` is a writable folder or can be created as one.
void check_output_folder(const std::string& dir, const std::string& field);
// InputError unless `path` can become a regular file: not a folder or a device, short enough a name for its
// temporary, in a folder check_output_folder accepts.
void check_output_file(const std::string& path, const std::string& field);

class OutputFolder {
 public:
  // check_output_folder, create, lock (InputError naming `field` if another run holds it), sweep.
  OutputFolder(const std::string& dir, const std::string& field);
  ~OutputFolder();  // unlocks; not committed: the staged temporaries and the folders it created are removed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const;  // <dir>/<name>

  // A new file of this run. `verdict`: renamed after all the others (verify.json).
  StagedFile& stage(const std::string& name, bool verdict = false);
  bool staged(const std::string& name) const;

  // Puts the staged files in place as described above; returns their paths in the order they appeared.
  // OutputError: nothing changed if closing a file failed; files renamed before a failed rename stay.
  std::vector<std::string> commit(const std::vector<std::string>& replaces = {});

 private:
  struct Staged {
    std::unique_ptr<StagedFile> file;
    std::string name;
    bool verdict;
  };
  void create_missing_folders();
  void lock();
  void remove_stale_temporaries();

  std::string dir_, field_;
  std::vector<std::pair<std::string, InterruptCleanup>> created_;  // parent first
  int lock_fd_ = -1;
  InterruptCleanup lock_cleanup_;
  std::vector<Staged> staged_;
};

}  // namespace knotspan
