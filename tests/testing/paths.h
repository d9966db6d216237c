#pragma once
// Where tests find the repository's data and the shared Freiburg map.
#include <filesystem>
#include <string>

namespace gs::testing {

inline std::filesystem::path source_dir() { return GS_SOURCE_DIR; }
inline std::filesystem::path binary_dir() { return GS_BINARY_DIR; }
// ../shared/maps/freiburg beside the checkout; empty when it is not there.
std::filesystem::path freiburg_dir();

}  // namespace gs::testing
