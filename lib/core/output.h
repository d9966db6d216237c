#pragma once
// Outputs appear whole or not at all: bytes go to a temporary file beside the target, which is
// flushed to disk and renamed over it. "-" means standard output.
#include <filesystem>
#include <string>
#include <string_view>

namespace gs {

void write_file_atomically(const std::string& path, std::string_view bytes);

// For writers that need a real file (GDAL, OpenCV): gives a temporary path in the target's
// folder with the same extension; commit() renames it over the target, the destructor removes
// it if commit() was never reached.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  const std::filesystem::path& temporary() const { return temp_; }
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool done_ = false;
};

}  // namespace gs
