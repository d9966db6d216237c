#pragma once
// Outputs appear whole or not at all: bytes go to a temporary file beside the target, which is
// flushed to disk and renamed over it. "-" means standard output.
//
// The temporary is ".<stem>.tmp.<pid><ext>" in the target's folder. It is removed when the write
// fails, and when the tool is stopped by SIGINT, SIGTERM, SIGHUP or SIGQUIT (the signal then
// takes its usual effect). Only SIGKILL (or a crash) can leave one behind; the next write of the
// same target removes temporaries of that target whose process no longer exists.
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
  int slot_ = -1;  // in the table the signal handler cleans up
  bool done_ = false;
};

}  // namespace gs
