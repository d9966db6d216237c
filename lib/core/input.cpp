#include "core/input.h"

#include "core/error.h"

namespace gs {

void require_input_file(const std::filesystem::path& path, const char* missing) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw Error(path.string(), "is a directory");
  if (!std::filesystem::exists(status)) throw Error(path.string(), missing);
}

std::ifstream open_input_file(const std::filesystem::path& path) {
  require_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open file");
  return in;
}

}  // namespace gs
