#include "planner/io/interrupt_cleanup.hpp"

#include <limits.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

namespace knotspan {

enum class CleanupKind { kFile, kFolder, kProgram };

struct InterruptCleanup::Slot {
  // 0 free, 1 being filled, 2 registered: the handler only reads slots in state 2.
  std::atomic<int> state{0};
  CleanupKind kind = CleanupKind::kFile;
  pid_t pid = 0;
  char path[PATH_MAX] = {};
};

namespace {

using Slot = InterruptCleanup::Slot;

struct Chunk {
  Slot slots[16];
  std::atomic<Chunk*> next{nullptr};
};

// Further chunks hang off this one and are never freed: they stay reachable, and the handler never meets
// freed memory.
Chunk first_chunk;
std::mutex grow_mutex;

Slot* claim_slot() {
  for (;;) {
    Chunk* last = nullptr;
    for (Chunk* c = &first_chunk; c; c = c->next.load(std::memory_order_acquire)) {
      for (Slot& s : c->slots) {
        int free = 0;
        if (s.state.load(std::memory_order_relaxed) == 0 &&
            s.state.compare_exchange_strong(free, 1, std::memory_order_acquire))
          return &s;
      }
      last = c;
    }
    std::lock_guard<std::mutex> lock(grow_mutex);
    if (!last->next.load(std::memory_order_acquire)) last->next.store(new Chunk, std::memory_order_release);
  }
}

Slot* register_slot(CleanupKind kind, const std::string& path, pid_t pid) {
  if (path.size() >= PATH_MAX) return nullptr;  // cannot name a file the system could open either
  Slot* s = claim_slot();
  s->kind = kind;
  s->pid = pid;
  std::memcpy(s->path, path.c_str(), path.size() + 1);
  s->state.store(2, std::memory_order_release);
  return s;
}

template <typename F>
void for_each_registered(CleanupKind kind, F f) {
  for (Chunk* c = &first_chunk; c; c = c->next.load(std::memory_order_acquire))
    for (Slot& s : c->slots)
      if (s.state.load(std::memory_order_acquire) == 2 && s.kind == kind) f(s);
}

// Async-signal-safe: kill, waitpid, unlink and rmdir only. Programs first, so that none of them recreates a
// file after it was removed.
void run_cleanup() {
  for_each_registered(CleanupKind::kProgram, [](Slot& s) {
    if (kill(s.pid, SIGKILL) == 0)
      while (waitpid(s.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
  });
  for_each_registered(CleanupKind::kFile, [](Slot& s) { unlink(s.path); });
  // Nested folders were created parent first: repeat until no rmdir succeeds.
  for (bool removed = true; removed;) {
    removed = false;
    for_each_registered(CleanupKind::kFolder, [&](Slot& s) {
      if (rmdir(s.path) == 0) {
        s.state.store(0, std::memory_order_release);
        removed = true;
      }
    });
  }
}

void on_interrupt(int signal_number) {
  const int saved_errno = errno;
  run_cleanup();
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal_number, &fallback, nullptr);
  // Still blocked inside the handler: delivered, with its default action, as the handler returns.
  raise(signal_number);
  errno = saved_errno;
}

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);
    sigaddset(&action.sa_mask, SIGTERM);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGXFSZ, &ignore, nullptr);
  });
}

InterruptCleanup InterruptCleanup::remove_file(const std::string& path) {
  return InterruptCleanup(register_slot(CleanupKind::kFile, path, 0));
}

InterruptCleanup InterruptCleanup::remove_empty_folder(const std::string& path) {
  return InterruptCleanup(register_slot(CleanupKind::kFolder, path, 0));
}

InterruptCleanup InterruptCleanup::kill_program(pid_t pid) {
  return InterruptCleanup(register_slot(CleanupKind::kProgram, "", pid));
}

InterruptCleanup::InterruptCleanup(InterruptCleanup&& other) noexcept : slot_(other.slot_) {
  other.slot_ = nullptr;
}

InterruptCleanup& InterruptCleanup::operator=(InterruptCleanup&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = nullptr;
  }
  return *this;
}

void InterruptCleanup::release() {
  if (slot_) slot_->state.store(0, std::memory_order_release);
  slot_ = nullptr;
}

}  // namespace knotspan
