// KLU2 as Amesos2 includes it (its function map wraps the templated sources in namespace
// KLU2), plus the two parts Amesos2 leaves out: klu_refactor and klu_rcond.
#include "fluid/direct_solver.hpp"

#include <Amesos2_KLU2_FunctionMap.hpp>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace KLU2 {
namespace refactor {
// klu2_refactor.hpp passes NULL for klu_scale's Int* argument, which the template cannot
// deduce (13.2 never instantiates it): this overload takes it.
inline int klu_scale(int scale, int n, int* Ap, int* Ai, double* Ax, double* Rs, int* W,
                     klu_common<double, int>* c) {
  return KLU2::klu_scale<double, int>(scale, n, Ap, Ai, Ax, Rs, W, c);
}
// In its own namespace: klu2_ext.hpp declares klu_refactor with Entry Ax[] while the
// definition takes double Ax[], so the two would be ambiguous for Entry = double.
#include "klu2_refactor.hpp"
}  // namespace refactor
#include "klu2_diagnostics.hpp"
}  // namespace KLU2

namespace talus::fluid {

namespace {
constexpr double kRcondDrop = 1e-2;  // refreshed when rcond falls below this share of the fresh one
}

struct DirectSolver::Klu {
  KLU2::klu_common<double, int> common;
  KLU2::klu_symbolic<double, int>* symbolic = nullptr;
  KLU2::klu_numeric<double, int>* numeric = nullptr;
};

DirectSolver::DirectSolver(int refresh_every, bool lagged, DirectOrdering ordering)
    : klu_(nullptr), refresh_every_(refresh_every), lagged_(lagged) {
  if (refresh_every_ < 1) throw std::invalid_argument("DirectSolver: refresh_every < 1");
  klu_ = new Klu;
  KLU2::klu_defaults<double, int>(&klu_->common);
  klu_->common.ordering = ordering == DirectOrdering::Colamd ? 1 : 0;
}

DirectSolver::~DirectSolver() {
  if (klu_->numeric) KLU2::klu_free_numeric<double, int>(&klu_->numeric, &klu_->common);
  if (klu_->symbolic) KLU2::klu_free_symbolic<double, int>(&klu_->symbolic, &klu_->common);
  delete klu_;
}

void DirectSolver::restore(std::vector<double> pivot_values, int since_fresh) {
  pivot_values_ = std::move(pivot_values);
  since_fresh_ = since_fresh;
  // Due for fresh pivots anyway: nothing to rebuild.
  pending_restore_ = !pivot_values_.empty() && since_fresh_ < refresh_every_;
}

void DirectSolver::fresh(const double* vals) {
  if (klu_->numeric) KLU2::klu_free_numeric<double, int>(&klu_->numeric, &klu_->common);
  klu_->numeric = KLU2::klu_factor<double, int>(row_ptr_.data(), cols_.data(),
                                                const_cast<double*>(vals), klu_->symbolic,
                                                &klu_->common);
  if (!klu_->numeric)
    throw std::runtime_error("KLU2: factorisation failed (status " +
                             std::to_string(klu_->common.status) + "): singular fluid matrix");
  KLU2::klu_rcond<double, int>(klu_->symbolic, klu_->numeric, &klu_->common);
  rcond_fresh_ = klu_->common.rcond;
  ++stats_.fresh;
  // lnz and unz both count the diagonal: once here.
  stats_.lu_nonzeros = (long long)klu_->numeric->lnz + klu_->numeric->unz - n_ + klu_->numeric->nzoff;
}

void DirectSolver::update(int n, const int* row_ptr, const int* cols, const double* vals) {
  if (!klu_->symbolic) {
    if (static_cast<long long>(row_ptr[n]) > std::numeric_limits<int>::max())
      throw std::runtime_error("KLU2: more than 2^31 matrix entries");
    n_ = n;
    row_ptr_.assign(row_ptr, row_ptr + n + 1);
    cols_.assign(cols, cols + row_ptr[n]);
    stats_.matrix_nonzeros = row_ptr[n];
    klu_->symbolic = KLU2::klu_analyze<double, int>(n, row_ptr_.data(), cols_.data(), &klu_->common);
    if (!klu_->symbolic) throw std::runtime_error("KLU2: symbolic analysis failed");
  } else if (n != n_ || row_ptr[n] != row_ptr_[n]) {
    throw std::logic_error("DirectSolver::update: the matrix pattern changed");
  }
  const size_t nnz = static_cast<size_t>(row_ptr_[n]);
  if (pending_restore_) {  // the pivots the interrupted run was using
    if (pivot_values_.size() != nnz)
      throw std::runtime_error("DirectSolver::restore: pivot values of another matrix");
    fresh(pivot_values_.data());
    --stats_.fresh;  // a rebuild, not a new choice of pivots
    pending_restore_ = false;
  }
  bool refresh = !klu_->numeric || since_fresh_ >= refresh_every_;
  if (!refresh && lagged_) {
    ++stats_.kept;
  } else if (!refresh) {
    const int ok = KLU2::refactor::klu_refactor<double, int>(
        row_ptr_.data(), cols_.data(), const_cast<double*>(vals), klu_->symbolic, klu_->numeric,
        &klu_->common);
    if (ok) KLU2::klu_rcond<double, int>(klu_->symbolic, klu_->numeric, &klu_->common);
    // Pivots chosen for other values may have become small: choose them again.
    refresh = !ok || !(klu_->common.rcond >= kRcondDrop * rcond_fresh_);
    if (!refresh) ++stats_.refactors;
  }
  if (refresh) {
    fresh(vals);
    pivot_values_.assign(vals, vals + nnz);
    since_fresh_ = 0;
  }
  ++since_fresh_;
}

void DirectSolver::solve(double* b) const {
  if (!klu_->numeric) throw std::logic_error("DirectSolver::solve before update");
  // KLU2 factored the transpose (it read the rows as columns): solve with its transpose.
  KLU2::klu_tsolve<double, int>(klu_->symbolic, klu_->numeric, n_, 1, b, &klu_->common);
}

}  // namespace talus::fluid
