#include "input_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace gs::fuzz {

InputFile::InputFile(const std::string& file_name) {
  // scripts/fuzz names a folder of its own, so that what a crashed run leaves is removed.
  const char* chosen = std::getenv("GS_FUZZ_TMPDIR");
  std::string base = chosen && *chosen ? chosen
                     : ::access("/dev/shm", W_OK) == 0 ? "/dev/shm"
                                                        : std::filesystem::temp_directory_path().string();
  std::string templ = base + "/gs-fuzz-XXXXXX";
  if (!::mkdtemp(templ.data())) throw std::runtime_error("cannot create a folder in " + base);
  folder_ = templ;
  path_ = folder_ + "/" + file_name;
}

InputFile::~InputFile() {
  std::error_code ec;
  std::filesystem::remove_all(folder_, ec);
}

void InputFile::write(const uint8_t* data, size_t size) const {
  int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) {
    std::perror(path_.c_str());
    std::abort();
  }
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n <= 0) {
      std::perror(path_.c_str());
      std::abort();
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  ::close(fd);
}

}  // namespace gs::fuzz
