#pragma once
// One IDA integration of a DaeProblem: owns the SUNDIALS context, the state
// vectors, the sparse iteration matrix, the KLU linear solver
// (klu_linear_solver.hpp: one symbolic analysis for the whole run) and the
// IDA memory, and frees them in reverse order. init() starts from a
// consistent point; restart_consistent() restarts after an event changed the
// model (consistent_restart.hpp). IDA's counters, which IDAReInit resets, are
// summed over the restarts.
//
// Every SUNDIALS call is checked and a failing flag is named in a SolverError.
// The C callbacks never let an exception cross into SUNDIALS: they store its
// message and return -1 (unrecoverable); a residual or Jacobian that cannot be
// evaluated, or is not finite, returns 1 so that IDA retries with a smaller step.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/solve/dae_problem.hpp"
#include "core/solve/ida_integrator.hpp"

namespace causeway::solve {

class IdaSession {
 public:
  // Tolerances, max_step and stop_time are taken from options; problem must
  // outlive the session and have at least one unknown.
  IdaSession(DaeProblem& problem, const IntegrationOptions& options);
  ~IdaSession();
  IdaSession(const IdaSession&) = delete;
  IdaSession& operator=(const IdaSession&) = delete;

  // Starts integrating at t0 from (y, yp), consistent except perhaps for the
  // derivatives of the algebraic unknowns, which are computed (d/dt F = 0);
  // `next_time` (the first output) sets the time scale. Call once.
  void init(double t0, const double* y, const double* yp,
            double next_time = std::numeric_limits<double>::quiet_NaN());
  // Restarts at t0 from a new consistent (y, yp), keeping the statistics.
  void reinit(double t0, const double* y, const double* yp);
  // IDA never steps past this time.
  void set_stop_time(double stop_time);

  // Integrates to t_out (IDA_NORMAL: IDA may step beyond and interpolates).
  // Returns the time reached. Throws SolverError naming the IDA flag, the time
  // of failure and the unknowns with the largest weighted local errors.
  double advance_to(double t_out);

  // As advance_to, but also stops at a root of the problem's zero-crossing
  // functions or at the stop time; says which.
  enum class Stop { Output, Root, StopTime };
  struct Advance {
    double time = 0;
    Stop stop = Stop::Output;
    std::vector<int> roots_found;  // per root function: +1 up, -1 down, 0 (Stop::Root only)
  };
  Advance advance(double t_out);
  // After an event changed the model or y: restart at t from y with the
  // states kept, the algebraic unknowns and the derivatives made consistent
  // (Newton on [y_a; y'_d] with the matrix [dF/dy_a | dF/dy'_d]; IDACalcIC
  // when that fails), y'_a from d/dt F = 0, and a first step sized from y''.
  // `next_time` (the next output or event) sets the time scale.
  void restart_consistent(double t, double* y, double* yp, double next_time);

  // Records the continuous model around (t, y, yp) (ConsistentRestart::
  // record_model, with the time scale of `next_time`); model_changed() then
  // says whether it differs there now, bit for bit: an event that changed
  // nothing continuous (a root that only confirms a relation, a sample() that
  // changes no held value) needs no restart, and IDA goes on with its history.
  void record_model(double t, const double* y, const double* yp, double next_time);
  bool model_changed(double t, const double* y, const double* yp, double next_time);

  const double* y() const;   // state at the last time reached
  const double* yp() const;  // its derivative
  double current_time() const;
  long steps() const;
  IntegrationStats stats() const;  // output_rows is left 0

  static constexpr long kMaxStepsPerOutput = 100000;
  static constexpr std::size_t kSuspects = 5;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace causeway::solve
