#include "testing/paths.h"

namespace gs::testing {

std::filesystem::path freiburg_dir() {
  auto dir = source_dir().parent_path() / "shared" / "maps" / "freiburg";
  if (std::filesystem::exists(dir / "elevation.tif")) return dir;
  return {};
}

}  // namespace gs::testing
