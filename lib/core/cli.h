#pragma once
// The one way a gsearch tool behaves: options parsed by CLI11 into the tool's own struct, one
// library call, outputs written atomically; --help with an example, --version, --quiet; errors as
// one line "<tool>: error: <where>: <what>" with exit code 1 (bad data, failure) or 2 (usage).
#include <cstddef>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace gs {

struct ToolInfo {
  const char* name;     // "gs-sweep"
  const char* summary;  // one sentence
  const char* example;  // a typical command line
};

// A progress bar on stderr, drawn only when stderr is a terminal and the tool is not quiet.
class Progress {
 public:
  Progress(bool enabled, std::string label, size_t total);
  ~Progress();
  void update(size_t done);

 private:
  bool enabled_;
  std::string label_;
  size_t total_;
  int last_percent_ = -1;
};

class ToolContext {
 public:
  ToolContext(std::string tool, bool quiet) : tool_(std::move(tool)), quiet_(quiet) {}
  const std::string& tool() const { return tool_; }
  bool quiet() const { return quiet_; }
  // Informational line on stderr, prefixed with the tool name; silent with --quiet.
  void log(const std::string& line) const;
  Progress progress(const std::string& label, size_t total) const;

 private:
  std::string tool_;
  bool quiet_;
};

// Parses argv with the options `define` adds, then runs `body`. Exceptions become the error line
// and exit code; nothing escapes as an abort or a stack trace.
int run_tool(int argc, char** argv, const ToolInfo& info,
             const std::function<void(CLI::App&)>& define,
             const std::function<void(ToolContext&)>& body);

// Checks for numeric options, with short messages ("must be a number > 0, got -1"); unlike
// CLI11's PositiveNumber and Range they refuse nan and inf.
CLI::Validator positive_number();                  // finite, > 0
CLI::Validator non_negative_number();              // finite, >= 0
CLI::Validator number_between(double lo, double hi);  // finite, lo <= v <= hi

// `-o/--output PATH` (required; "-" for standard output).
CLI::Option* add_output_option(CLI::App& app, std::string& path, const std::string& what);

}  // namespace gs
