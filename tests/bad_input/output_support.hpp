#pragma once
// For the output tests of the bad-input suite: the real `knotspan` run as a child process (with a file size
// limit, or in the background to be signalled), and what a folder holds, byte for byte.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_support.hpp"
#include "planner/io/atomic_file.hpp"
#include "support/test_paths.hpp"

namespace knotspan::test {

// Every entry of a folder (hidden ones too) with its bytes; a sub-folder maps to "<folder>".
inline std::map<std::string, std::string> folder_contents(const std::string& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    files[e.path().filename().string()] = e.is_directory() ? "<folder>" : read_text(e.path().string());
  return files;
}

inline std::vector<std::string> temporaries_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : folder_contents(dir))
    if (is_temporary_name(name)) names.push_back(name);
  return names;
}

// A `knotspan <args>` child: stdout and stderr go to a file; `file_size_limit` > 0 sets RLIMIT_FSIZE (bytes)
// in the child only, as a full disk would stop its writes (SIGXFSZ is knotspan's to handle).
class KnotspanProcess {
 public:
  explicit KnotspanProcess(const std::string& args, long file_size_limit = 0)
      : log_(temp_dir("knotspan_log") + "/output.txt") {
    const std::string cwd = temp_dir("cli_cwd");
    const std::string command = "exec " + binary_path("apps/knotspan") + " " + args;
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      if (::chdir(cwd.c_str()) != 0) _exit(120);
      if (file_size_limit > 0) {
        const rlimit limit{static_cast<rlim_t>(file_size_limit), static_cast<rlim_t>(file_size_limit)};
        setrlimit(RLIMIT_FSIZE, &limit);
      }
      execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~KnotspanProcess() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  pid_t pid() const { return pid_; }
  std::string output() const { return read_text(log_); }

  // Polls (every 20 ms, up to `timeout_s`) until `ready()` holds; false if the process ended first or the
  // time ran out.
  template <typename F>
  bool wait_until(F ready, double timeout_s = 120.0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (ready()) return true;
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        waited_ = true;
        status_ = status;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  bool said(const std::string& text) const { return output().find(text) != std::string::npos; }

  // The wait status.
  int wait() {
    if (!waited_) {
      while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
      }
      waited_ = true;
    }
    return status_;
  }
  int exit_code() {
    const int s = wait();
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
  bool waited_ = false;
  int status_ = 0;
};

// Processes whose command line mentions `text` (e.g. an output folder): none may outlive an interrupted run.
inline std::vector<std::string> processes_mentioning(const std::string& text) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_text(e.path().string() + "/cmdline");
    for (char& c : cmdline)
      if (c == '\0') c = ' ';
    if (cmdline.find(text) != std::string::npos && std::stol(name) != ::getpid()) found.push_back(cmdline);
  }
  return found;
}

}  // namespace knotspan::test
