#pragma once
// Opening an input file with the one-line errors every reader shares. A folder opens as an empty
// stream on Linux, which would otherwise surface as a parse error about an empty document.
#include <filesystem>
#include <fstream>

namespace gs {

// Throws gs::Error("<path>: is a directory") for a folder and gs::Error("<path>: <missing>")
// when the path names nothing at all.
void require_input_file(const std::filesystem::path& path, const char* missing = "cannot open file");
// The file opened for binary reading; errors as above, or "cannot open file" when it exists but
// cannot be read.
std::ifstream open_input_file(const std::filesystem::path& path);

}  // namespace gs
