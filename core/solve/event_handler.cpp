#include "core/solve/event_handler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/solve/solver_error.hpp"

namespace causeway::solve {

EventHandler::EventHandler(DaeProblem& problem, IdaSession& session,
                           const IntegrationOptions& options, OutputSink& sink,
                           IntegrationStats& stats)
    : problem_(problem), session_(session), options_(options), sink_(sink), stats_(stats) {}

void EventHandler::handle(double t, const std::vector<int>* roots_found, double next_time) {
  const int n = problem_.size();
  std::vector<double> y(session_.y(), session_.y() + n), yp(session_.yp(), session_.yp() + n);
  if (options_.event_rows) {  // the left limit
    sink_.write(t, y.data(), yp.data());
    ++stats_.output_rows;
  }
  const int* roots = roots_found ? roots_found->data() : nullptr;
  // Relations that flip again after every re-initialization at the same
  // instant are the limit case of chattering: events in a zero interval.
  const int limit = std::max(2, options_.max_events_in_vanishing_interval);
  for (int iteration = 0;; ++iteration) {
    if (iteration == limit) chattering(t, limit, 0.0, problem_.changed_relation());
    problem_.handle_event(t, y.data(), yp.data(), roots);
    roots = nullptr;
    session_.restart_consistent(t, y.data(), yp.data(), next_time);
    if (!problem_.relations_changed(t, y.data(), yp.data())) break;
  }
  ++stats_.events;
  if (options_.event_rows) {  // the right limit
    sink_.write(t, y.data(), yp.data());
    ++stats_.output_rows;
  }
  check_chattering(t, roots_found);
}

void EventHandler::check_chattering(double t, const std::vector<int>* roots_found) {
  std::vector<int> fired;
  if (roots_found)
    for (std::size_t k = 0; k < roots_found->size(); ++k)
      if ((*roots_found)[k] != 0) fired.push_back(static_cast<int>(k));
  recent_times_.push_back(t);
  recent_roots_.push_back(std::move(fired));
  const std::size_t limit = static_cast<std::size_t>(std::max(2, options_.max_events_in_vanishing_interval));
  if (recent_times_.size() > limit) {
    recent_times_.pop_front();
    recent_roots_.pop_front();
  }
  if (recent_times_.size() < limit) return;
  // "Vanishing": far below anything the output grid or the tolerances resolve.
  double span = options_.stop_time - options_.start_time;
  double vanishing = 1e-10 * std::max(span, 1e-6) + 1e-14 * std::abs(t);
  if (recent_times_.back() - recent_times_.front() > vanishing) return;

  std::map<int, int> count;
  for (const auto& roots : recent_roots_)
    for (int k : roots) ++count[k];
  int culprit = -1, most = 0;
  for (const auto& [k, c] : count)
    if (c > most) culprit = k, most = c;
  chattering(t, static_cast<int>(limit), recent_times_.back() - recent_times_.front(),
             culprit >= 0 ? problem_.root_name(culprit) : "a time event");
}

void EventHandler::chattering(double t, int events, double interval, const std::string& relation) {
  throw SolverError(
      t, fmt::format("chattering: {} events within {:.3g} s, caused by {}; add hysteresis (for "
                     "instance Blocks.Logical.Hysteresis) or wrap the relation in noEvent(...) if "
                     "it needs no event (--max-events changes the limit)",
                     events, interval, relation.empty() ? "a relation" : relation));
}

}  // namespace causeway::solve
