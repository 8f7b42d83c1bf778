#include "sim/piped_program.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "sim/sim_error.hpp"

extern char** environ;

namespace knotspan {

namespace {

// A dead program must surface as a failed write, not as SIGPIPE killing the process.
void ignore_sigpipe() {
  struct sigaction action {};
  sigaction(SIGPIPE, nullptr, &action);
  if (action.sa_handler == SIG_DFL) {
    action.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &action, nullptr);
  }
}

// Its last lines, joined, at most ~300 characters: enough to say "No space left on device".
std::string tail_of(int fd) {
  std::string text;
  char buffer[4096];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buffer, sizeof(buffer))) > 0;) {
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > 8192) text.erase(0, text.size() - 4096);
  }
  std::istringstream in(text);
  std::string line, joined;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    joined += (joined.empty() ? "" : "; ") + line;
  }
  if (joined.size() > 300) joined = "..." + joined.substr(joined.size() - 300);
  return joined;
}

}  // namespace

bool program_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return true;
  }
  return false;
}

PipedProgram::PipedProgram(const std::vector<std::string>& argv) {
  ignore_sigpipe();
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw SimError("cannot start " + argv[0] + ": " + std::strerror(errno));
  std::FILE* errors = std::tmpfile();  // unnamed: gone with the process
  if (!errors) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw SimError("cannot start " + argv[0] + ": no temporary file for its messages");
  }
  errors_ = ::fcntl(::fileno(errors), F_DUPFD_CLOEXEC, 0);
  std::fclose(errors);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, errors_, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[0]);
  if (rc != 0) {
    ::close(pipe_fds[1]);
    ::close(errors_);
    throw SimError("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
  input_ = pipe_fds[1];
  cleanup_ = InterruptCleanup::kill_program(pid_);
}

PipedProgram::~PipedProgram() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  cleanup_.release();
  if (input_ >= 0) ::close(input_);
  if (errors_ >= 0) ::close(errors_);
}

bool PipedProgram::write(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = input_ >= 0 ? ::write(input_, p, size) : -1;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

PipedProgram::Result PipedProgram::finish() {
  Result r;
  if (input_ >= 0) ::close(input_);
  input_ = -1;
  int status = 0;
  pid_t done;
  while ((done = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  cleanup_.release();
  if (done > 0 && WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
  r.error_text = tail_of(errors_);
  return r;
}

}  // namespace knotspan
