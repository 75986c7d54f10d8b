#include "core/solve/klu_solver.hpp"

#include <fmt/format.h>
#include <klu.h>

#include <algorithm>
#include <cmath>
#include <new>

#include "core/common/error.hpp"

namespace causeway::solve {

struct KluSolver::Klu {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;

  ~Klu() {
    if (numeric != nullptr) klu_free_numeric(&numeric, &common);
    if (symbolic != nullptr) klu_free_symbolic(&symbolic, &common);
  }
};

namespace {

const char* klu_status_name(int status) {
  switch (status) {
    case KLU_OK:
      return "KLU_OK";
    case KLU_SINGULAR:
      return "KLU_SINGULAR";
    case KLU_OUT_OF_MEMORY:
      return "KLU_OUT_OF_MEMORY";
    case KLU_INVALID:
      return "KLU_INVALID";
    case KLU_TOO_LARGE:
      return "KLU_TOO_LARGE";
    default:
      return "unknown KLU status";
  }
}

// KLU fails (other than by singularity) only on memory exhaustion or on input
// that breaks its contract, which the pattern check in the constructor rules out.
[[noreturn]] void klu_failed(const char* call, int status) {
  if (status == KLU_OUT_OF_MEMORY) throw std::bad_alloc();
  internal_error(fmt::format("{} failed: {} ({})", call, klu_status_name(status), status));
}

}  // namespace

KluSolver::KluSolver(const SparsityPattern& pattern, Ordering ordering)
    : column_starts_(pattern.column_starts),
      row_indices_(pattern.row_indices),
      values_(pattern.row_indices.size()),
      klu_(std::make_unique<Klu>()) {
  if (static_cast<int>(column_starts_.size()) != pattern.size + 1 ||
      column_starts_.back() != pattern.nonzeros()) {
    internal_error("KluSolver: inconsistent CSC pattern");
  }
  klu_defaults(&klu_->common);
  klu_->common.ordering = static_cast<int>(ordering);
  // A zero pivot is reported through status and rcond, not by aborting, so
  // the caller can name the singular columns.
  klu_->common.halt_if_singular = 0;
  if (pattern.size == 0) return;
  klu_->symbolic =
      klu_analyze(pattern.size, column_starts_.data(), row_indices_.data(), &klu_->common);
  if (klu_->symbolic == nullptr) {
    klu_failed("klu_analyze", klu_->common.status);
  }
}

KluSolver::~KluSolver() = default;

bool KluSolver::factor(const double* values) {
  if (column_starts_.size() == 1) return true;  // 0×0
  std::copy(values, values + values_.size(), values_.begin());
  if (klu_->symbolic->structural_rank >= 0 && klu_->symbolic->structural_rank < klu_->symbolic->n) {
    failure_ = fmt::format("singular Jacobian: structurally singular (structural rank {} of {})",
                           klu_->symbolic->structural_rank, klu_->symbolic->n);
    rcond_ = 0;
    zero_pivot_ = true;
    return false;
  }
  if (klu_->numeric == nullptr) return factor_fresh();
  int ok = klu_refactor(column_starts_.data(), row_indices_.data(), values_.data(), klu_->symbolic,
                        klu_->numeric, &klu_->common);
  // Pivots chosen for earlier values may be poor for these; retry with pivoting.
  if (ok == 0 || !pivots_acceptable() || rcond_ < kRefactorRcond) return factor_fresh();
  return true;
}

bool KluSolver::factor_with_new_pivots(const double* values) {
  if (column_starts_.size() == 1 || klu_->numeric == nullptr) return factor(values);
  std::copy(values, values + values_.size(), values_.begin());
  return factor_fresh();
}

bool KluSolver::factor_fresh() {
  if (klu_->numeric != nullptr) klu_free_numeric(&klu_->numeric, &klu_->common);
  klu_->numeric = klu_factor(column_starts_.data(), row_indices_.data(), values_.data(),
                             klu_->symbolic, &klu_->common);
  if (klu_->numeric == nullptr) {
    klu_failed("klu_factor", klu_->common.status);
  }
  return pivots_acceptable();
}

bool KluSolver::pivots_acceptable() {
  bool zero_pivot = klu_->common.status == KLU_SINGULAR;
  zero_pivot_ = zero_pivot;
  klu_rcond(klu_->symbolic, klu_->numeric, &klu_->common);
  rcond_ = std::isfinite(klu_->common.rcond) ? klu_->common.rcond : 0.0;
  if (!zero_pivot && rcond_ >= kSingularRcond) {
    failure_.clear();
    return true;
  }
  failure_ = zero_pivot
                 ? "singular Jacobian: zero pivot"
                 : fmt::format("singular Jacobian: reciprocal condition estimate {:.1e}", rcond_);
  return false;
}

void KluSolver::solve(double* rhs) {
  if (column_starts_.size() == 1) return;
  if (klu_->numeric == nullptr) internal_error("KluSolver::solve before factor");
  int n = klu_->symbolic->n;
  if (klu_solve(klu_->symbolic, klu_->numeric, n, 1, rhs, &klu_->common) == 0) {
    klu_failed("klu_solve", klu_->common.status);
  }
}

std::vector<int> KluSolver::singular_columns() const {
  std::vector<int> columns;
  if (klu_->numeric == nullptr) return columns;
  int n = klu_->symbolic->n;
  const double* diagonal = static_cast<const double*>(klu_->numeric->Udiag);
  double largest = 0;
  for (int k = 0; k < n; ++k) largest = std::max(largest, std::abs(diagonal[k]));
  // Pivot k of U belongs to column Q[k] of A (KLU keeps the column order of
  // its preordering and pivots rows only).
  for (int k = 0; k < n; ++k) {
    double magnitude = std::abs(diagonal[k]);
    if (!(magnitude > kSingularRcond * largest)) columns.push_back(klu_->symbolic->Q[k]);
  }
  std::sort(columns.begin(), columns.end());
  return columns;
}

}  // namespace causeway::solve
