#include "core/output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "core/error.h"

namespace gs {
namespace {

std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  auto dir = target.parent_path();
  std::string name = "." + target.stem().string() + ".tmp." + std::to_string(::getpid()) +
                     target.extension().string();
  return dir.empty() ? std::filesystem::path(name) : dir / name;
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
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw Error(target_.string(), std::string("cannot rename into place: ") + std::strerror(errno));
  done_ = true;
}

}  // namespace gs
