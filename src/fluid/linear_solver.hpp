#pragma once
// Linear solves of the fluid: Belos (GMRES by default) preconditioned by Ifpack2, both
// configured by the deck's sublists, or KLU2 (direct, on one rank: DirectSolver).
// The matrix keeps its graph for the whole run: symbolic set-up happens once, the
// numeric set-up after every assembly (update()).
#include <Teuchos_RCP.hpp>
#include <memory>
#include <string>

#include "fluid/direct_solver.hpp"
#include "fluid/fluid_config.hpp"
#include "kernels/fluid/tpetra_types.hpp"

namespace talus {
struct Deck;
}

namespace talus::fluid {

struct SolveStats {
  int iterations = 0;       // Krylov iterations (1 for a direct solve)
  double achieved_tol = 0;  // relative residual reported by Belos, 0 for KLU2
  bool converged = true;
  double setup_seconds = 0;
  double solve_seconds = 0;
};

// Throws DeckError for a fluid section a run would fail on: sizes at 0, an unreadable mesh
// file, fluid/krylov, fluid/belos or fluid/ifpack2 that Belos or Ifpack2 refuse
// (src/fluid/solver_check.cpp); called when a deck is loaded.
void check_fluid(const Deck& deck);

class LinearSolver {
 public:
  LinearSolver(const FluidConfig& cfg, Teuchos::RCP<crs_t> A);
  ~LinearSolver();
  void update();  // numeric factorisation / preconditioner after the values changed
  SolveStats solve(const mv_t& b, mv_t& x);  // x: initial guess in, solution out
  // KLU2 on the rank that factors (its pivots are part of a checkpoint); null otherwise.
  DirectSolver* direct();
  const DirectSolver* direct() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace talus::fluid
