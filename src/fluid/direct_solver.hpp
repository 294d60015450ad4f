#pragma once
// Trilinos' KLU2 (the sparse LU that Amesos2 wraps) on one rank's whole matrix, called
// directly so that a factorisation can be *redone with the pivots of an earlier one*
// (klu_refactor): 4x cheaper than a fresh klu_factor on the tank matrices, which is all
// that Amesos2's numericFactorization does. The pivots are refreshed every
// `refresh_every` factorisations, and at once when the new one's pivot quality has
// dropped (rcond below 1e-2 of the last fresh one).
//
// Restarts stay bit for bit: the values of the last fresh factorisation and the count
// since it are part of the fluid state; restore() factors those values again, which
// gives the same pivots and LU, so every later refactorisation has the same bits.
#include <vector>

namespace talus::fluid {

struct DirectStats {
  long fresh = 0;      // klu_factor calls (pivots chosen)
  long refactors = 0;  // klu_refactor calls (pivots kept)
};

class DirectSolver {
 public:
  explicit DirectSolver(int refresh_every);
  ~DirectSolver();
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  // CRS arrays of the matrix (the pattern must stay the same for the whole run). KLU2
  // reads them as the compressed columns of the transpose; solve() accounts for that.
  void factor(int n, const int* row_ptr, const int* cols, const double* vals);
  void solve(double* b) const;  // b overwritten by A^-1 b

  // Restart state: the values of the last fresh factorisation, and how many factor()
  // calls have been made since it (including it).
  const std::vector<double>& pivot_values() const { return pivot_values_; }
  int since_fresh() const { return since_fresh_; }
  void restore(std::vector<double> pivot_values, int since_fresh);

  const DirectStats& stats() const { return stats_; }

 private:
  struct Klu;
  Klu* klu_;
  int refresh_every_;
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
