#pragma once
// KluSolver behind SUNDIALS' generic linear solver interface, for IDA's
// iteration matrix. Unlike SUNLinSol_KLU, which repeats the symbolic
// analysis (ordering) after every IDAReInit, the analysis is made once per
// run: an event that switches the model changes the values of the matrix,
// not its pattern. After each (re)initialization the pivots are chosen anew
// (the values may have jumped); within a continuous stretch they are reused
// (klu_refactor) while they stay well conditioned.
//
// The callbacks never throw into SUNDIALS: an exception's message is kept
// for the SolverError and the call returns an unrecoverable failure.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <string>

#include "core/solve/klu_solver.hpp"

namespace causeway::solve {

class KluLinearSolver {
 public:
  KluLinearSolver(SUNContext context, const SparsityPattern& pattern);
  ~KluLinearSolver();
  KluLinearSolver(const KluLinearSolver&) = delete;
  KluLinearSolver& operator=(const KluLinearSolver&) = delete;

  // For IDASetLinearSolver; owned by this object, which must outlive IDA's use of it.
  SUNLinearSolver get() const { return solver_; }
  // What the last failing setup or solve threw, for messages (empty if none).
  const std::string& failure() const { return failure_; }

 private:
  static KluLinearSolver& self(SUNLinearSolver solver);
  static SUNLinearSolver_Type type(SUNLinearSolver);
  static SUNLinearSolver_ID id(SUNLinearSolver);
  static int initialize(SUNLinearSolver solver);
  static int setup(SUNLinearSolver solver, SUNMatrix matrix) noexcept;
  static int solve(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype) noexcept;
  static int free(SUNLinearSolver solver);

  KluSolver lu_;
  bool new_pivots_ = true;
  std::string failure_;
  SUNLinearSolver solver_ = nullptr;
};

}  // namespace causeway::solve
