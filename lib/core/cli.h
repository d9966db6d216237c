#pragma once
// The one way a gsearch tool behaves: options parsed by CLI11 into the tool's own struct, one
// library call, outputs written atomically; --help with an example, --version, --quiet; errors as
// one line "<tool>: error: <where>: <what>" with exit code 1 (bad data, failure) or 2 (usage).
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

#include <CLI/CLI.hpp>

#include "core/progress.h"

namespace gs {

struct ToolInfo {
  const char* name;     // "gs-sweep"
  const char* summary;  // one sentence
  const char* example;  // a typical command line
};

// How a tool shows the progress of its long stages on stderr (docs/formats.md, "Progress"):
// bar   — a bar with percent and ETA redrawn in place (stderr is a terminal), cleared when done;
// lines — "gs-fly: flying: 40% (ETA 1 min 2 s)" at every 10 %, only once the stage has run for a
//         second (stderr is a file or a pipe: make and CI logs get a few lines from long stages,
//         none from quick ones, so one-line error messages stay one line);
// none  — --progress none, or --quiet alone.
// --progress auto|bar|lines|none chooses; without it GS_PROGRESS does, and without either it is
// auto, or none with --quiet. So Makefile.pipeline's "--quiet --progress auto" keeps the log lines
// out of the make's output but shows the progress of the long stages.
enum class ProgressStyle { none, bar, lines };

// One stage's progress. update() may be called from several threads at once: it draws under a
// mutex, at most ten times a second. Neither movable nor copyable (the sink points at it).
class Progress {
 public:
  Progress(ProgressStyle style, std::string label);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();
  void update(size_t done, size_t total);
  // A sink for the library (core/progress.h) that updates this; valid while this lives.
  ProgressSink sink();
  // Clears the bar (or prints the final 100 % line); idempotent. The destructor calls it, so an
  // error line that follows starts on a line of its own.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  void draw_bar(int percent, double elapsed, double eta);

  std::mutex mutex_;
  ProgressStyle style_;
  std::string label_;
  Clock::time_point start_;
  std::atomic<int64_t> next_draw_ns_{0};  // steady-clock time before which update() does nothing
  int last_decile_ = -1;                  // lines: the last 10 % step printed
  bool drawn_ = false;                    // bar: something is on the line
  bool complete_ = false;                 // done == total was reported
  bool finished_ = false;
  bool started_ = false;                  // a report has come in (start_ is when)
};

// "12 s", "1 min 40 s", "2 h 05 min": durations in progress lines.
std::string format_duration(double seconds);

class ToolContext {
 public:
  ToolContext(std::string tool, bool quiet, ProgressStyle progress)
      : tool_(std::move(tool)), quiet_(quiet), progress_(progress) {}
  const std::string& tool() const { return tool_; }
  bool quiet() const { return quiet_; }
  // Informational line on stderr, prefixed with the tool name; silent with --quiet.
  void log(const std::string& line) const;
  // The progress of one stage, "gs-fly: flying"; nothing is drawn with --quiet.
  Progress progress(const std::string& label) const;
  ProgressStyle progress_style() const { return progress_; }

 private:
  std::string tool_;
  bool quiet_;
  ProgressStyle progress_;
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
