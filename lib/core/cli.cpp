#include "core/cli.h"

#include <unistd.h>

#include <cerrno>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <iostream>
#include <new>

#include "core/error.h"
#include "core/number.h"
#include "core/version.h"

namespace gs {

Progress::Progress(bool enabled, std::string label, size_t total)
    : enabled_(enabled && ::isatty(STDERR_FILENO)), label_(std::move(label)), total_(total) {}

Progress::~Progress() {
  if (enabled_ && last_percent_ >= 0) std::cerr << "\n";
}

void Progress::update(size_t done) {
  if (!enabled_ || total_ == 0) return;
  int percent = static_cast<int>(100 * std::min(done, total_) / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int width = 30;
  int filled = percent * width / 100;
  std::cerr << "\r" << label_ << " [" << std::string(filled, '#') << std::string(width - filled, ' ')
            << "] " << percent << "%" << std::flush;
}

void ToolContext::log(const std::string& line) const {
  if (!quiet_) std::cerr << tool_ << ": " << line << "\n";
}

Progress ToolContext::progress(const std::string& label, size_t total) const {
  return Progress(!quiet_, tool_ + ": " + label, total);
}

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
    app.set_version_flag("--version", name + " " + kVersion);
    bool quiet = false;
    app.add_flag("-q,--quiet", quiet, "No progress or log lines on stderr");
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
    ToolContext context(name, quiet);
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
