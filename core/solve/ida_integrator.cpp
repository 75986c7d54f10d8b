#include "core/solve/ida_integrator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/solve/ida_session.hpp"
#include "core/solve/progress.hpp"

namespace causeway::solve {
namespace {

constexpr int kDefaultIntervals = 500;
// A grid point this close to stop (in units of the interval) is stop itself.
constexpr double kGridMergeFraction = 1e-9;

void check_options(const IntegrationOptions& options) {
  if (!std::isfinite(options.start_time) || !std::isfinite(options.stop_time)) {
    throw ModelError(fmt::format("start time ({}) and stop time ({}) must be finite",
                                 options.start_time, options.stop_time));
  }
  if (options.stop_time < options.start_time) {
    throw ModelError(fmt::format("stop time ({}) is before start time ({})", options.stop_time,
                                 options.start_time));
  }
  if (!(options.interval >= 0)) {
    throw ModelError(fmt::format("output interval ({}) must not be negative", options.interval));
  }
  if (!(options.relative_tolerance > 0)) {
    throw ModelError(
        fmt::format("relative tolerance ({}) must be positive", options.relative_tolerance));
  }
  if (!(options.absolute_tolerance >= 0)) {
    throw ModelError(
        fmt::format("absolute tolerance ({}) must not be negative", options.absolute_tolerance));
  }
  if (!(options.max_step >= 0)) {
    throw ModelError(fmt::format("maximum step ({}) must not be negative", options.max_step));
  }
}

}  // namespace

OutputGrid output_grid(const IntegrationOptions& options) {
  check_options(options);
  OutputGrid grid;
  grid.start_time = options.start_time;
  grid.stop_time = options.stop_time;
  double range = options.stop_time - options.start_time;
  grid.interval = options.interval > 0 ? options.interval : range / kDefaultIntervals;
  if (range == 0) return grid;
  // Index of the last row: the first k with t_k >= stop - 1e-9 * interval.
  double last = std::ceil(range / grid.interval - kGridMergeFraction);
  grid.rows = static_cast<long>(std::max(1.0, last)) + 1;
  return grid;
}

IntegrationStats integrate(DaeProblem& problem, std::vector<double>& y, std::vector<double>& yp,
                           const IntegrationOptions& options, OutputSink& sink) {
  OutputGrid grid = output_grid(options);
  int size = problem.size();
  if (static_cast<int>(y.size()) != size || static_cast<int>(yp.size()) != size) {
    internal_error("integrate: y or yp does not match the problem size");
  }
  IntegrationStats stats;
  sink.write(grid.time(0), y.data(), yp.data());
  stats.output_rows = 1;
  if (grid.rows == 1) return stats;
  if (size == 0) {  // nothing to integrate; IDA rejects empty vectors
    for (long row = 1; row < grid.rows; ++row) sink.write(grid.time(row), y.data(), yp.data());
    stats.output_rows = static_cast<int>(grid.rows);
    return stats;
  }

  Progress progress(grid.start_time, grid.stop_time, options.progress);
  IdaSession session(problem, options);
  session.init(grid.start_time, y.data(), yp.data());
  for (long row = 1; row < grid.rows; ++row) {
    double time = grid.time(row);
    session.advance_to(time);
    sink.write(time, session.y(), session.yp());
    ++stats.output_rows;
    progress.update(time, session.steps());
  }
  progress.finish();
  std::copy(session.y(), session.y() + size, y.begin());
  std::copy(session.yp(), session.yp() + size, yp.begin());
  int rows = stats.output_rows;
  stats = session.stats();
  stats.output_rows = rows;
  return stats;
}

}  // namespace causeway::solve
