#pragma once
// Trilinos' KLU2 (the sparse LU that Amesos2 wraps) on one rank's whole matrix, called
// directly so that a factorisation can be *redone with the pivots of an earlier one*
// (klu_refactor): 4x cheaper than a fresh klu_factor on the a = 1 tank, 1.6x on the
// a = 4-8 ones, while Amesos2's numericFactorization always factors afresh. Two modes:
// - exact (fluid/solver klu2): every update() factors the new values, with the pivots
//   kept; they are chosen afresh every `refresh_every` updates, and at once when the
//   new factorisation's pivot quality has dropped (rcond below 1e-2 of the fresh one's);
// - lagged (KLU2 preconditioning Belos): a fresh factorisation every `refresh_every`
//   updates; the updates between keep it, and the Krylov iterations make up the rest.
// Restarts stay bit for bit: the values of the last fresh factorisation and the updates
// since it are part of the fluid state; restore() factors those values again, which gives
// the same pivots and LU, so every later solve has the same bits.
#include <vector>

namespace talus::fluid {

struct DirectStats {
  long fresh = 0;      // klu_factor calls (pivots chosen)
  long refactors = 0;  // klu_refactor calls (pivots kept; exact mode)
  long kept = 0;       // updates that kept the last factorisation (lagged mode)
  long long matrix_nonzeros = 0;  // entries of the matrix factored
  long long lu_nonzeros = 0;      // entries of L, U and the off-diagonal blocks (the fill)
};

// KLU2's fill-reducing ordering of the matrix (klu_common.ordering).
enum class DirectOrdering { Amd, Colamd };

class DirectSolver {
 public:
  DirectSolver(int refresh_every, bool lagged, DirectOrdering ordering = DirectOrdering::Amd);
  ~DirectSolver();
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  // CRS arrays of the matrix (the pattern must stay the same for the whole run). KLU2
  // reads them as the compressed columns of the transpose; solve() accounts for that.
  void update(int n, const int* row_ptr, const int* cols, const double* vals);
  void solve(double* b) const;  // b overwritten by (the factored matrix)^-1 b

  // Restart state: the values of the last fresh factorisation, and the update() calls
  // made since it (including it).
  const std::vector<double>& pivot_values() const { return pivot_values_; }
  int since_fresh() const { return since_fresh_; }
  void restore(std::vector<double> pivot_values, int since_fresh);

  const DirectStats& stats() const { return stats_; }

 private:
  struct Klu;
  Klu* klu_;
  int refresh_every_;
  bool lagged_;
  int n_ = 0;
  std::vector<int> row_ptr_, cols_;  // copies: KLU2 takes non-const pointers
  std::vector<double> pivot_values_;
  int since_fresh_ = 0;
  double rcond_fresh_ = 0;
  bool pending_restore_ = false;
  DirectStats stats_;
  void fresh(const double* vals);
};

}  // namespace talus::fluid
