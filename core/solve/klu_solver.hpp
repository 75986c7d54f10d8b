#pragma once
// Sparse LU of a square matrix of fixed pattern with KLU (Davis & Palamadai
// Natarajan, ACM TOMS 37(3), 2010): the symbolic analysis is done once per
// pattern, the first factorization chooses pivots, later ones reuse them
// (klu_refactor) and fall back to a fresh factorization when the reused pivots
// give a poorly conditioned U (klu_rcond below kRefactorRcond, the threshold
// SUNDIALS' own KLU module uses), or when the caller asks for new pivots.
#include <memory>
#include <string>
#include <vector>

#include "core/solve/dae_problem.hpp"

namespace causeway::solve {

class KluSolver {
 public:
  // KLU's fill-reducing orderings (klu_common.ordering).
  enum class Ordering { Amd = 0, Colamd = 1 };
  // Runs klu_analyze on the pattern (rows ascending within each column).
  explicit KluSolver(const SparsityPattern& pattern, Ordering ordering = Ordering::Amd);
  ~KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  // Factors the matrix with these values (in pattern order). Returns false when
  // the matrix is singular: a zero pivot, or a reciprocal condition estimate
  // (klu_rcond) below kSingularRcond. failure() then says why.
  bool factor(const double* values);
  // As factor(), with pivots chosen anew by partial pivoting (no symbolic
  // analysis): for values that changed discontinuously since the last factor().
  bool factor_with_new_pivots(const double* values);
  // Whether the last failed factor() met an exactly zero pivot (rather than a
  // merely poor condition estimate).
  bool zero_pivot() const { return zero_pivot_; }
  // Overwrites rhs with the solution of A x = rhs, A from the last factor().
  void solve(double* rhs);

  // min|U(k,k)| / max|U(k,k)| of the last factorization.
  double rcond() const { return rcond_; }
  const std::string& failure() const { return failure_; }
  // Columns (unknowns) of A whose pivot in U is zero or negligible, after a
  // factor() that returned false.
  std::vector<int> singular_columns() const;

  static constexpr double kSingularRcond = 1e-14;
  // Reused pivots whose klu_rcond falls below this are chosen again:
  // unit roundoff^(2/3).
  static constexpr double kRefactorRcond = 3.7e-11;

 private:
  struct Klu;  // the KLU objects, kept out of this header
  bool factor_fresh();
  bool pivots_acceptable();

  std::vector<int> column_starts_;
  std::vector<int> row_indices_;
  std::vector<double> values_;
  std::unique_ptr<Klu> klu_;
  double rcond_ = 0;
  bool zero_pivot_ = false;
  std::string failure_;
};

}  // namespace causeway::solve
