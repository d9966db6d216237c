#pragma once
// What --version prints: the tool's version, the git commit it was built from, and the libraries
// it was built with (GDAL also as loaded at run time: a shared library may be newer than its
// headers). The commit is for people and bug reports only; outputs carry kVersion alone
// (core/version.h), so the same inputs give the same bytes whatever commit built the tool.
#include <string>

namespace gs {

// "<commit>", "<commit>-dirty" or "unknown" (built without git, e.g. from a tarball).
const char* git_commit();

// Several lines: "gs-fly 0.1.0", "commit  1a2b3c4d5e6f", then one line per library.
std::string version_text(const std::string& tool);

}  // namespace gs
