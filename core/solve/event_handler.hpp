#pragma once
// What the integrator does at an event instant: hand the event to the model
// (discrete iteration, reinit), restart IDA from consistent values, repeat
// while relations keep changing, write the rows just before and after, and
// stop a model that chatters (too many events in a vanishing interval).
#include <deque>
#include <vector>

#include "core/solve/dae_problem.hpp"
#include "core/solve/ida_integrator.hpp"
#include "core/solve/ida_session.hpp"

namespace causeway::solve {

class EventHandler {
 public:
  EventHandler(DaeProblem& problem, IdaSession& session, const IntegrationOptions& options,
               OutputSink& sink, IntegrationStats& stats);
  // `roots_found`: IDA's root information, or nullptr for a time event.
  // `next_time`: the next output time, to size IDA's restart.
  void handle(double t, const std::vector<int>* roots_found, double next_time);

 private:
  void check_chattering(double t, const std::vector<int>* roots_found);
  [[noreturn]] void chattering(double t, int events, double interval, const std::string& relation);

  DaeProblem& problem_;
  IdaSession& session_;
  const IntegrationOptions& options_;
  OutputSink& sink_;
  IntegrationStats& stats_;
  std::vector<bool> differential_;                              // per unknown
  std::vector<double> y_, yp_, left_yp_, event_yp_, y_before_;  // buffers of handle()
  std::deque<double> recent_times_;
  std::deque<std::vector<int>> recent_roots_;  // the root functions that fired, per event
};

}  // namespace causeway::solve
