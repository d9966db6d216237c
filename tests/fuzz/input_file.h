#pragma once
// The fuzz input as a file: the readers take paths, as the tools do, so each harness writes the
// bytes to one file of a fixed name (its extension picks the decoder, as for a user's file) in a
// private temporary folder, in memory (/dev/shm) where there is one. Removed at exit.
#include <cstddef>
#include <cstdint>
#include <string>

namespace gs::fuzz {

class InputFile {
 public:
  explicit InputFile(const std::string& file_name);
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  const std::string& path() const { return path_; }
  const std::string& folder() const { return folder_; }
  // Replaces the file's content with the bytes.
  void write(const uint8_t* data, size_t size) const;

 private:
  std::string folder_, path_;
};

}  // namespace gs::fuzz

// One harness = one call: every reader must turn bad bytes into gs::Error; anything else that
// escapes (another exception, a sanitizer report, a crash, a hang, a huge allocation) is a finding.
#define GS_FUZZ_READER(file_name, call)                                     \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { \
    static const gs::fuzz::InputFile input(file_name);                      \
    input.write(data, size);                                                \
    const std::string& path = input.path();                                 \
    try {                                                                   \
      call;                                                                 \
    } catch (const gs::Error&) {                                            \
    }                                                                       \
    return 0;                                                               \
  }
