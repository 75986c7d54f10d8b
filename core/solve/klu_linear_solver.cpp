#include "core/solve/klu_linear_solver.hpp"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <exception>

#include "core/solve/solver_error.hpp"

namespace causeway::solve {

KluLinearSolver::KluLinearSolver(SUNContext context, const SparsityPattern& pattern)
    : lu_(pattern, KluSolver::Ordering::Colamd) {  // SUNLinSol_KLU's default
  solver_ = SUNLinSolNewEmpty(context);
  if (solver_ == nullptr) throw SolverError(0.0, "SUNLinSolNewEmpty failed (out of memory)");
  solver_->content = this;
  solver_->ops->gettype = &type;
  solver_->ops->getid = &id;
  solver_->ops->initialize = &initialize;
  solver_->ops->setup = &setup;
  solver_->ops->solve = &solve;
  solver_->ops->free = &free;
}

KluLinearSolver::~KluLinearSolver() { SUNLinSolFree(solver_); }

KluLinearSolver& KluLinearSolver::self(SUNLinearSolver solver) {
  return *static_cast<KluLinearSolver*>(solver->content);
}

SUNLinearSolver_Type KluLinearSolver::type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }

SUNLinearSolver_ID KluLinearSolver::id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

// IDA calls this after IDAInit and every IDAReInit.
int KluLinearSolver::initialize(SUNLinearSolver solver) {
  self(solver).new_pivots_ = true;
  return SUNLS_SUCCESS;
}

int KluLinearSolver::setup(SUNLinearSolver solver, SUNMatrix matrix) noexcept {
  KluLinearSolver& s = self(solver);
  try {
    const double* values = SUNSparseMatrix_Data(matrix);
    const bool ok = s.new_pivots_ ? s.lu_.factor_with_new_pivots(values) : s.lu_.factor(values);
    s.new_pivots_ = false;
    // A poor condition estimate alone is left to IDA's convergence test, as
    // SUNLinSol_KLU does; a zero pivot makes IDA retry with a smaller step.
    if (!ok && s.lu_.zero_pivot()) {
      s.new_pivots_ = true;
      return SUNLS_PACKAGE_FAIL_REC;
    }
    return SUNLS_SUCCESS;
  } catch (const std::exception& error) {
    s.failure_ = std::string("LU factorization threw: ") + error.what();
  } catch (...) {
    s.failure_ = "LU factorization threw an unknown exception";
  }
  return SUNLS_PACKAGE_FAIL_UNREC;
}

int KluLinearSolver::solve(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b,
                           realtype) noexcept {
  KluLinearSolver& s = self(solver);
  try {
    N_VScale(1.0, b, x);
    s.lu_.solve(N_VGetArrayPointer(x));
    return SUNLS_SUCCESS;
  } catch (const std::exception& error) {
    s.failure_ = std::string("LU solve threw: ") + error.what();
  } catch (...) {
    s.failure_ = "LU solve threw an unknown exception";
  }
  return SUNLS_PACKAGE_FAIL_UNREC;
}

// SUNLinSolFree's hook: the KluSolver is a member of this object.
int KluLinearSolver::free(SUNLinearSolver solver) {
  if (solver == nullptr) return SUNLS_SUCCESS;
  solver->content = nullptr;
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

}  // namespace causeway::solve
