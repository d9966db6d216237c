#include "core/output.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>

#include "core/error.h"

namespace gs {
namespace {

std::string temporary_prefix(const std::filesystem::path& target) {
  return "." + target.stem().string() + ".tmp.";
}

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  auto dir = target.parent_path();
  std::string name = temporary_prefix(target) + std::to_string(::getpid()) + target.extension().string();
  return dir.empty() ? std::filesystem::path(name) : dir / name;
}

// Whether `pid` names a process that can still write. A zombie cannot: a writer killed by SIGKILL
// whose parent (make) was killed too stays a zombie until init reaps it, and in containers
// whose init does not reap, that is forever.
bool process_can_write(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
  const auto paren = line.rfind(')');        // the command name may itself hold spaces or ')'
  if (paren == std::string::npos || paren + 2 >= line.size()) return true;
  const char state = line[paren + 2];
  return state != 'Z' && state != 'X';
}

// Temporaries of `target` left by a process that no longer runs (killed by SIGKILL): removed.
// A name whose pid still runs, or that is not of our form, is left alone.
void remove_stale_temporaries(const std::filesystem::path& target) {
  const std::string prefix = temporary_prefix(target), ext = target.extension().string();
  const auto dir = target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + ext.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid == ::getpid() || process_can_write(pid)) continue;
    std::error_code ignored;
    std::filesystem::remove(it->path(), ignored);
  }
}

// The temporaries being written, for the signal handler: fixed storage, no allocation there.
constexpr int kSlots = 16;
struct Slot {
  std::atomic<bool> used{false};
  char path[PATH_MAX];
};
Slot slots[kSlots];
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (Slot& s : slots)
    if (s.used.load(std::memory_order_acquire)) ::unlink(s.path);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : kSignals) {
      struct sigaction old{};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;  // e.g. nohup
      struct sigaction sa{};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      for (int other : kSignals) sigaddset(&sa.sa_mask, other);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

std::mutex slots_mutex;

int register_temporary(const std::filesystem::path& temp) {
  const std::string p = std::filesystem::absolute(temp).string();
  if (p.size() >= PATH_MAX) return -1;
  install_handlers();
  std::lock_guard<std::mutex> lock(slots_mutex);
  for (int i = 0; i < kSlots; ++i)
    if (!slots[i].used.load(std::memory_order_relaxed)) {
      std::memcpy(slots[i].path, p.c_str(), p.size() + 1);
      slots[i].used.store(true, std::memory_order_release);
      return i;
    }
  return -1;  // more than kSlots at once: that one is only removed by the destructor
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(slots_mutex);
  slots[slot].used.store(false, std::memory_order_release);
}

void sync_and_close(int fd, const std::string& path) {
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw Error(path, std::string("cannot write: ") + std::strerror(errno));
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  if (path == "-") {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    if (!std::cout) throw Error("-", "cannot write to standard output");
    return;
  }
  AtomicFile file(path);
  int fd = ::open(file.temporary().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw Error(path, std::string("cannot create: ") + std::strerror(errno));
  size_t written = 0;
  while (written < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      int e = errno;
      ::close(fd);
      throw Error(path, std::string("cannot write: ") + std::strerror(e));
    }
    written += static_cast<size_t>(n);
  }
  sync_and_close(fd, path);
  file.commit();
}

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temp_(temporary_beside(target_)) {
  auto dir = target_.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw Error(target_.string(), "folder " + dir.string() + " does not exist");
  if (std::filesystem::is_directory(target_)) throw Error(target_.string(), "is a folder");
  remove_stale_temporaries(target_);
  slot_ = register_temporary(temp_);
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
  unregister_temporary(slot_);
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw Error(target_.string(), std::string("cannot rename into place: ") + std::strerror(errno));
  done_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
}

}  // namespace gs
