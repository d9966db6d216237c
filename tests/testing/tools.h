#pragma once
// Running the built tools and scripts/validate-json from a unit test, as a user would.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "testing/paths.h"

namespace gs::testing {

// The exit status of a shell command, -1 when it did not exit normally.
inline int run_command(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// scripts/validate-json on the files (one interpreter start for all: it is the slow part).
inline int validate_json(const std::vector<std::filesystem::path>& files, bool quiet = false) {
  std::string command = "python3 " + (source_dir() / "scripts" / "validate-json").string();
  for (const auto& f : files) command += " " + f.string();
  return run_command(command + (quiet ? " 2>/dev/null" : " 2>&1"));
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// build/bin/<name>
inline std::filesystem::path tool(const std::string& name) { return binary_dir() / "bin" / name; }

}  // namespace gs::testing
