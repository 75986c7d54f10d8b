#include "core/solve/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

namespace causeway::solve {
namespace {

constexpr double kQuietSeconds = 1.0;
constexpr double kMinSecondsBetweenUpdates = 0.25;

double fraction_done(double time, double start_time, double stop_time) {
  if (stop_time <= start_time) return 1.0;
  return std::clamp((time - start_time) / (stop_time - start_time), 0.0, 1.0);
}

}  // namespace

std::string progress_line(double time, double start_time, double stop_time, long steps,
                          double elapsed_seconds) {
  // The small offset keeps 0.45 * 100 = 44.999... from showing as 44%.
  int percent = static_cast<int>(100.0 * fraction_done(time, start_time, stop_time) + 1e-6);
  return fmt::format("simulating: {}% (t = {:.1e} of {:.1e} s), {} steps, {:.1f} s elapsed",
                     percent, time, stop_time, steps, elapsed_seconds);
}

Progress::Progress(double start_time, double stop_time, bool enabled, std::FILE* stream)
    : start_time_(start_time),
      stop_time_(stop_time),
      enabled_(enabled && stream != nullptr),
      stream_(stream),
      terminal_(enabled_ && isatty(fileno(stream)) == 1) {}

Progress::~Progress() { finish(); }

void Progress::update(double time, long steps) {
  if (!enabled_) return;
  Clock::time_point now = Clock::now();
  double elapsed = std::chrono::duration<double>(now - started_).count();
  if (elapsed < kQuietSeconds) return;
  if (printed_ &&
      std::chrono::duration<double>(now - last_print_).count() < kMinSecondsBetweenUpdates) {
    return;
  }
  std::string line = progress_line(time, start_time_, stop_time_, steps, elapsed);
  if (terminal_) {
    // Trailing spaces erase the rest of a longer previous line.
    fmt::print(stream_, "\r{:<78}", line);
  } else {
    int decile = static_cast<int>(10.0 * fraction_done(time, start_time_, stop_time_));
    if (decile == last_decile_) return;
    last_decile_ = decile;
    fmt::print(stream_, "{}\n", line);
  }
  std::fflush(stream_);
  last_print_ = now;
  printed_ = true;
}

void Progress::finish() {
  if (!enabled_) return;
  if (printed_ && terminal_) {
    std::fputc('\n', stream_);
    std::fflush(stream_);
  }
  enabled_ = false;
}

}  // namespace causeway::solve
