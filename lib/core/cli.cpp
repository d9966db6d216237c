#include "core/cli.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <new>

#include "core/error.h"
#include "core/number.h"
#include "core/version_info.h"

namespace gs {

namespace {

int terminal_columns() {
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

// The progress style (see cli.h): --progress, else GS_PROGRESS, else none with --quiet and auto
// without. An unknown GS_PROGRESS is a usage error rather than ignored, so that a typo does not
// leave a CI log full of bars.
ProgressStyle progress_style(bool quiet, const std::string& flag) {
  std::string value = flag;
  if (value.empty()) {
    const char* env = std::getenv("GS_PROGRESS");
    value = env ? env : "";
    if (value.empty() && quiet) return ProgressStyle::none;
    if (value != "" && value != "auto" && value != "bar" && value != "lines" && value != "none")
      throw UsageError("GS_PROGRESS: must be auto, bar, lines or none, got \"" + value + "\"");
  }
  if (value == "none") return ProgressStyle::none;
  if (value == "bar") return ProgressStyle::bar;
  if (value == "lines") return ProgressStyle::lines;
  return ::isatty(STDERR_FILENO) ? ProgressStyle::bar : ProgressStyle::lines;
}

}  // namespace

std::string format_duration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char text[48];
  if (s < 60)
    std::snprintf(text, sizeof text, "%lld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%lld min %02lld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
  return text;
}

Progress::Progress(ProgressStyle style, std::string label)
    : style_(style), label_(std::move(label)), start_(Clock::now()) {}

Progress::~Progress() { finish(); }

ProgressSink Progress::sink() {
  if (style_ == ProgressStyle::none) return {};
  return [this](size_t done, size_t total) { update(done, total); };
}

void Progress::update(size_t done, size_t total) {
  if (style_ == ProgressStyle::none || total == 0) return;
  const Clock::time_point now = Clock::now();
  const int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count();
  const bool complete = done >= total;
  // Workers report often; most reports end here, without taking the lock.
  if (!complete && now_ns < next_draw_ns_.load(std::memory_order_relaxed)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || complete_) return;
  // The clock starts at the first report, not when the bar was made: reading the inputs between
  // the two would otherwise count as work and spoil the ETA.
  if (!started_) {
    started_ = true;
    start_ = now;
  }
  next_draw_ns_.store(now_ns + 100'000'000, std::memory_order_relaxed);  // ten draws a second
  const double fraction = complete ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  const int percent = static_cast<int>(100 * fraction);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // Linear extrapolation, once there is something to extrapolate from.
  const double eta = fraction >= 0.01 && elapsed >= 0.5 ? elapsed * (1 - fraction) / fraction : -1;
  complete_ = complete;
  if (style_ == ProgressStyle::bar) {
    draw_bar(percent, elapsed, eta);
    return;
  }
  const int decile = percent / 10;
  // Nothing at 0 %: a line says how far a stage has got, and the first one is at 10 %.
  if (decile <= last_decile_ || decile == 0 || elapsed < 1.0) return;
  last_decile_ = decile;
  std::string line = label_ + ": " + std::to_string(decile * 10) + "%";
  if (complete)
    line += " (" + format_duration(elapsed) + ")";
  else if (eta >= 0)
    line += " (ETA " + format_duration(eta) + ")";
  std::cerr << line << "\n" << std::flush;
}

void Progress::draw_bar(int percent, double elapsed, double eta) {
  std::string tail = " " + std::to_string(percent) + "%";
  if (eta >= 0) tail += " ETA " + format_duration(eta);
  // The line must stay shorter than the terminal, or "\r" would redraw only its last row.
  const int room = terminal_columns() - 1 - static_cast<int>(label_.size() + tail.size()) - 3;
  const int width = std::min(30, room);
  std::string line = "\r" + label_;
  if (width >= 10) {
    const int filled = percent * width / 100;
    line += " [" + std::string(filled, '#') + std::string(width - filled, ' ') + "]";
  }
  line += tail + "\033[K";
  std::cerr << line << std::flush;
  drawn_ = true;
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  // The bar goes once the work is done: what stays on the terminal are the tools' own lines.
  if (style_ == ProgressStyle::bar && drawn_) std::cerr << "\r\033[K" << std::flush;
}

void ToolContext::log(const std::string& line) const {
  if (!quiet_) std::cerr << tool_ << ": " << line << "\n";
}

Progress ToolContext::progress(const std::string& label) const { return Progress(progress_, tool_ + ": " + label); }

namespace {

CLI::Validator number_check(const std::string& name, const std::string& rule,
                            std::function<bool(double)> accept) {
  return CLI::Validator(
      [rule, accept](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(begin, &end);
        const bool parsed = end != begin && *end == '\0' && errno != ERANGE;
        if (parsed && std::isfinite(v) && accept(v)) return "";
        return "must be a number " + rule + ", got " + text;
      },
      "", name);
}

}  // namespace

CLI::Validator positive_number() {
  return number_check("POSITIVE", "> 0", [](double v) { return v > 0; });
}

CLI::Validator non_negative_number() {
  return number_check("NONNEGATIVE", ">= 0", [](double v) { return v >= 0; });
}

CLI::Validator number_between(double lo, double hi) {
  return number_check("RANGE", "from " + shortest(lo) + " to " + shortest(hi),
                      [lo, hi](double v) { return v >= lo && v <= hi; });
}

CLI::Option* add_output_option(CLI::App& app, std::string& path, const std::string& what) {
  return app.add_option("-o,--output", path, what + " (\"-\" for standard output)")->required();
}

int run_tool(int argc, char** argv, const ToolInfo& info,
             const std::function<void(CLI::App&)>& define,
             const std::function<void(ToolContext&)>& body) {
  // Numbers are written and parsed the C way whatever the user's locale says.
  std::setlocale(LC_ALL, "C");
  std::ios::sync_with_stdio(true);
  const std::string name = info.name;
  auto error_line = [&](const std::string& what) { std::cerr << name << ": error: " << what << "\n"; };
  try {
    CLI::App app(std::string(info.summary), name);
    app.footer(std::string("Example:\n  ") + info.example +
               "\n\nExit status: 0 ok, 1 bad data or failure, 2 usage.");
    app.set_version_flag("--version", [name] { return version_text(name); },
                         "Print the version, the git commit and the library versions, and exit");
    bool quiet = false;
    app.add_flag("-q,--quiet", quiet, "No log lines on stderr, and no progress unless --progress or GS_PROGRESS asks");
    std::string progress;
    app.add_option("--progress", progress,
                   "Progress of long stages on stderr: auto (a bar on a terminal, else a line per 10 % once a "
                   "stage has run 1 s), bar, lines or none; default: $GS_PROGRESS, else auto (none with --quiet)")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}));
    define(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      std::cout << app.help();
      return 0;
    } catch (const CLI::CallForAllHelp& e) {
      std::cout << app.help("", CLI::AppFormatMode::All);
      return 0;
    } catch (const CLI::CallForVersion& e) {
      std::cout << e.what() << "\n";
      return 0;
    } catch (const CLI::ParseError& e) {
      error_line(std::string(e.what()) + " (see " + name + " --help)");
      return 2;
    }
    ToolContext context(name, quiet, progress_style(quiet, progress));
    body(context);
    return 0;
  } catch (const UsageError& e) {
    error_line(std::string(e.what()) + " (see " + name + " --help)");
    return 2;
  } catch (const Error& e) {
    error_line(e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    error_line("out of memory");
    return 1;
  } catch (const std::exception& e) {
    error_line(std::string("internal error: ") + e.what());
    return 1;
  }
}

}  // namespace gs
