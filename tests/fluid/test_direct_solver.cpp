// KLU2 with kept pivots (fluid/direct_solver.hpp): every solve's residual recomputed from
// the matrix, the refresh schedule and its rcond guard, and a restored solver continuing
// bit for bit (against a control that shows fresh pivots would change the bits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "fluid/direct_solver.hpp"

using talus::fluid::DirectSolver;

namespace {

struct Crs {
  int n = 0;
  std::vector<int> rows{0}, cols;
  std::vector<double> vals;
  void add_row(const std::vector<std::pair<int, double>>& entries) {  // sorted columns
    for (auto [c, v] : entries) {
      cols.push_back(c);
      vals.push_back(v);
    }
    rows.push_back(static_cast<int>(cols.size()));
    ++n;
  }
};

// Tridiagonal, unsymmetric, the same pattern at every step k. Column i's diagonal is
// `diag(i)`; the off-diagonals vary with k so that every step's values differ.
template <class Diag>
Crs tridiagonal(int n, int k, Diag diag) {
  Crs a;
  for (int i = 0; i < n; ++i) {
    std::vector<std::pair<int, double>> e;
    if (i > 0) e.push_back({i - 1, 1.0 + 0.3 * std::sin(0.7 * i + k)});
    e.push_back({i, diag(i)});
    if (i + 1 < n) e.push_back({i + 1, -0.8 + 0.2 * std::cos(1.3 * i - k)});
    a.add_row(e);
  }
  return a;
}

std::vector<double> rhs(int n) {
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + std::sin(2.1 * i);
  return b;
}

// ||A x - b|| / ||b||, A applied from its CRS arrays.
double relative_residual(const Crs& a, const std::vector<double>& x, const std::vector<double>& b) {
  double r2 = 0, b2 = 0;
  for (int i = 0; i < a.n; ++i) {
    double s = -b[i];
    for (int k = a.rows[i]; k < a.rows[i + 1]; ++k) s += a.vals[k] * x[a.cols[k]];
    r2 += s * s;
    b2 += b[i] * b[i];
  }
  return std::sqrt(r2 / b2);
}

std::vector<double> solve(DirectSolver& s, const Crs& a) {
  s.update(a.n, a.rows.data(), a.cols.data(), a.vals.data());
  std::vector<double> x = rhs(a.n);
  s.solve(x.data());
  return x;
}

bool same_bits(const std::vector<double>& x, const std::vector<double>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
}

}  // namespace

// 25 factorisations, fresh pivots every 10: calls 1, 11 and 21 choose them, the other 22
// keep them, and every solve is as accurate as a direct solve should be.
TEST(DirectSolver, KeptPivotsSolveToRoundOffAndRefreshOnSchedule) {
  DirectSolver s(10, false);
  for (int k = 0; k < 25; ++k) {
    const Crs a = tridiagonal(60, k, [k](int i) { return 2.5 + 0.5 * std::sin(i * k); });
    EXPECT_LT(relative_residual(a, solve(s, a), rhs(a.n)), 1e-14) << "factorisation " << k;
  }
  EXPECT_EQ(s.stats().fresh, 3);
  EXPECT_EQ(s.stats().refactors, 22);
}

// Pivots chosen for a tiny diagonal (KLU2 then pivots off it) kept for a matrix whose
// entry in that place has become tiny, or zero: the guard chooses them again and the
// solve stays exact; with the stale pivots it would not (growth 1e10). KLU2 reads the
// rows as columns, so the tiny diagonal of row 0 makes it pivot on entry (0, 1).
TEST(DirectSolver, StalePivotsThatWouldLoseAccuracyAreChosenAgain) {
  for (double tiny : {1e-10, 0.0}) {
    DirectSolver s(1000, false);
    Crs a0 = tridiagonal(40, 0, [](int i) { return i == 0 ? 1e-6 : 3.0; });
    EXPECT_LT(relative_residual(a0, solve(s, a0), rhs(a0.n)), 1e-14);
    Crs a1 = tridiagonal(40, 1, [](int) { return 3.0; });
    a1.vals[a1.rows[0] + 1] = tiny;  // entry (0, 1): the pivot chosen for a0's row 0
    EXPECT_LT(relative_residual(a1, solve(s, a1), rhs(a1.n)), 1e-14) << "tiny " << tiny;
    EXPECT_EQ(s.stats().fresh, 2) << "tiny " << tiny;
    EXPECT_EQ(s.stats().refactors, 0) << "tiny " << tiny;
  }
}

// A solver restored from another's pivot values and count continues with the same bits;
// the control, a solver that chooses its pivots afresh at the restart, does not.
TEST(DirectSolver, RestoredPivotsContinueBitForBit) {
  // Step 0: small diagonals, so KLU2 pivots off them; later steps: large diagonals, which
  // fresh pivots would take instead.
  auto matrix = [](int k) {
    return tridiagonal(50, k, [k](int i) { return k == 0 && i % 3 == 0 ? 1e-5 : 2.0 + 0.1 * i; });
  };
  const int stop = 4, steps = 9;
  DirectSolver whole(6, false);
  std::vector<std::vector<double>> x(steps);
  std::vector<double> pivots;
  int age = 0;
  for (int k = 0; k < steps; ++k) {
    x[k] = solve(whole, matrix(k));
    EXPECT_LT(relative_residual(matrix(k), x[k], rhs(50)), 1e-13) << "step " << k;
    if (k == stop - 1) {
      pivots = whole.pivot_values();
      age = whole.since_fresh();
    }
  }
  ASSERT_EQ(whole.stats().fresh, 2);  // steps 0 and 6
  ASSERT_EQ(age, stop);
  DirectSolver resumed(6, false), control(6, false);
  resumed.restore(pivots, age);
  for (int k = stop; k < steps; ++k) {
    EXPECT_TRUE(same_bits(solve(resumed, matrix(k)), x[k])) << "step " << k;
    if (k == stop) EXPECT_FALSE(same_bits(solve(control, matrix(k)), x[k])) << "the control has the same bits";
  }
  EXPECT_EQ(resumed.stats().fresh, 1);  // step 6, as the whole run; the rebuild is not counted
}

// Both fill-reducing orderings (fluid/direct/ordering) on a 2D grid operator, the pattern
// of a P1 mesh: each solves to round-off, the fill reported lies between the matrix's own
// entries and a dense LU's, and the two orderings give different factors (the option
// reaches KLU2: on the tanks COLAMD's fill is 1.2-1.6x AMD's, docs/coupling.md).
TEST(DirectSolver, EachOrderingSolvesAndReportsItsFill) {
  const int m = 24, n = m * m;
  Crs a;
  for (int i = 0; i < n; ++i) {
    const int x = i % m, y = i / m;
    std::vector<std::pair<int, double>> e;
    if (y > 0) e.push_back({i - m, -1.0});
    if (x > 0) e.push_back({i - 1, -1.2});
    e.push_back({i, 4.5 + 0.1 * std::sin(1.7 * i)});
    if (x + 1 < m) e.push_back({i + 1, -0.8});
    if (y + 1 < m) e.push_back({i + m, -1.0});
    a.add_row(e);
  }
  long long fill[2];
  int k = 0;
  for (auto ord : {talus::fluid::DirectOrdering::Amd, talus::fluid::DirectOrdering::Colamd}) {
    DirectSolver s(10, false, ord);
    EXPECT_LT(relative_residual(a, solve(s, a), rhs(a.n)), 1e-13);
    EXPECT_EQ(s.stats().matrix_nonzeros, (long long)a.vals.size());
    EXPECT_GE(s.stats().lu_nonzeros, (long long)a.vals.size());
    EXPECT_LE(s.stats().lu_nonzeros, (long long)n * n);
    fill[k++] = s.stats().lu_nonzeros;
  }
  EXPECT_NE(fill[0], fill[1]);
}
