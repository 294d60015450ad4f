// Belos + Ifpack2, or KLU2 (fluid/direct_solver.hpp). Parameter sublists come straight
// from the deck; only missing keys get talus defaults.
#include "fluid/linear_solver.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_Time.hpp>
#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace talus::fluid {

using prec_t = Ifpack2::Preconditioner<scalar_t, lo_t, go_t, fnode_t>;
using row_t = Tpetra::RowMatrix<scalar_t, lo_t, go_t, fnode_t>;
using belos_t = Belos::SolverManager<scalar_t, mv_t, op_t>;
using problem_t = Belos::LinearProblem<scalar_t, mv_t, op_t>;

struct LinearSolver::Impl {
  FluidConfig cfg;
  Teuchos::RCP<crs_t> A;
  Teuchos::RCP<prec_t> prec;          // Ifpack2
  Teuchos::RCP<op_t> direct_prec;     // KLU2 preconditioning Belos (DirectPreconditioner)
  Teuchos::RCP<belos_t> krylov;
  Teuchos::RCP<Teuchos::ParameterList> belos_params;
  std::unique_ptr<DirectSolver> direct;  // KLU2: the rank that factors (0) only
  std::vector<int> direct_rows;          // the factored matrix's row offsets, as KLU2 reads them
  // More than one rank: the matrix is first gathered onto rank 0 (all rows there, the
  // identity column order), which KLU2 then factors (Amesos2's own gather of a matrix
  // with an arbitrary column map gave wrong solves in 13.2).
  Teuchos::RCP<const map_t> root_map;
  Teuchos::RCP<import_t> to_root;
  Teuchos::RCP<crs_t> A_root;
  Teuchos::RCP<const map_t> self_map;  // rank 0: all rows, MPI_COMM_SELF
  Teuchos::RCP<crs_t> A_self;
  bool initialized = false;
  double setup_seconds = 0;

  bool uses_direct() const { return cfg.solver == "klu2" || cfg.preconditioner == "KLU2"; }
  void factor();                                 // gathers A on rank 0 if needed, updates KLU2
  void factor_root();                            // rank 0 of several: A_root as A_self, factored
  void factor_local(const crs_t& M);
  void direct_solve(const mv_t& b, mv_t& x) const;  // x = (KLU2's factored matrix)^-1 b
};

namespace {
// The last KLU2 factorisation as Belos' right preconditioner; it lags the matrix by the
// set-ups since it was made, and GMRES makes up the difference.
class DirectPreconditioner : public op_t {
 public:
  using solve_t = std::function<void(const mv_t&, mv_t&)>;
  DirectPreconditioner(Teuchos::RCP<const crs_t> A, solve_t solve) : A_(A), solve_(std::move(solve)) {}
  Teuchos::RCP<const map_t> getDomainMap() const override { return A_->getDomainMap(); }
  Teuchos::RCP<const map_t> getRangeMap() const override { return A_->getRangeMap(); }
  void apply(const mv_t& X, mv_t& Y, Teuchos::ETransp mode, scalar_t alpha,
             scalar_t beta) const override {
    if (mode != Teuchos::NO_TRANS) throw std::logic_error("DirectPreconditioner: no transpose");
    mv_t Z(X.getMap(), 1);
    for (size_t j = 0; j < X.getNumVectors(); ++j) {
      solve_(*X.getVector(j), Z);
      Y.getVectorNonConst(j)->update(alpha, Z, beta);
    }
  }

 private:
  Teuchos::RCP<const crs_t> A_;
  solve_t solve_;
};
}  // namespace

LinearSolver::LinearSolver(const FluidConfig& cfg, Teuchos::RCP<crs_t> A) : impl_(new Impl) {
  impl_->cfg = cfg;
  impl_->A = A;
  if (impl_->uses_direct() && A->getComm()->getRank() == 0) {
    const bool lagged = cfg.solver != "klu2";
    impl_->direct.reset(
        new DirectSolver(lagged ? cfg.direct_lag : cfg.direct_refresh_every, lagged,
                         cfg.direct_ordering == "colamd" ? DirectOrdering::Colamd : DirectOrdering::Amd));
  }
  if (cfg.solver == "klu2") return;
  if (cfg.solver != "belos") throw std::runtime_error("fluid/solver: unknown '" + cfg.solver + "'");
  auto bp = Teuchos::rcp(new Teuchos::ParameterList(cfg.belos));
  bp->get("Maximum Iterations", 1000);
  bp->get("Convergence Tolerance", 1e-8);
  bp->get("Num Blocks", 300);
  if (cfg.verbose_solver) {
    bp->get("Verbosity", Belos::Errors + Belos::Warnings + Belos::StatusTestDetails);
    bp->get("Output Frequency", 10);
  }
  impl_->belos_params = bp;
  Belos::SolverFactory<scalar_t, mv_t, op_t> factory;
  impl_->krylov = factory.create(cfg.krylov, bp);
  if (cfg.preconditioner == "KLU2") {
    const Impl* I = impl_.get();
    impl_->direct_prec = Teuchos::rcp(
        new DirectPreconditioner(A, [I](const mv_t& b, mv_t& x) { I->direct_solve(b, x); }));
  }
}

LinearSolver::~LinearSolver() = default;

DirectSolver* LinearSolver::direct() { return impl_->direct.get(); }
const DirectSolver* LinearSolver::direct() const { return impl_->direct.get(); }

void LinearSolver::Impl::factor() {
  if (A->getComm()->getSize() > 1) {
    if (root_map.is_null()) {
      const auto n = A->getRowMap()->getGlobalNumElements();
      const size_t mine = A->getComm()->getRank() == 0 ? n : 0;
      root_map = Teuchos::rcp(new map_t(n, mine, 0, A->getComm()));
      to_root = Teuchos::rcp(new import_t(A->getRowMap(), root_map));
    }
    A_root =
        Tpetra::importAndFillCompleteCrsMatrix<crs_t>(A, *to_root, root_map, root_map);
    // Rank 0 alone factors a copy on MPI_COMM_SELF, columns renumbered by global id; a
    // failure there (a singular matrix) is broadcast, so every rank throws, none waits.
    int failed = 0;
    std::string what;
    if (A->getComm()->getRank() == 0) {
      try {
        factor_root();
      } catch (const std::exception& e) {
        failed = 1;
        what = e.what();
      }
    }
    Teuchos::broadcast(*A->getComm(), 0, &failed);
    if (failed) throw std::runtime_error(what.empty() ? "KLU2: the factorisation failed on rank 0" : what);
    return;
  }
  factor_local(*A);
}

// KLU2 on a matrix of one rank (its rows sorted); the row offsets, int as KLU2 wants them,
// copied once: the pattern does not change.
void LinearSolver::Impl::factor_local(const crs_t& M) {
  auto lm = M.getLocalMatrixHost();
  const int n = static_cast<int>(lm.numRows());
  if (direct_rows.empty())
    direct_rows.assign(lm.graph.row_map.data(), lm.graph.row_map.data() + n + 1);
  direct->update(n, direct_rows.data(), lm.graph.entries.data(), lm.values.data());
}

// The gathered matrix (A_root) on rank 0 as a matrix of MPI_COMM_SELF (A_self), factored.
void LinearSolver::Impl::factor_root() {
  const auto n = root_map->getGlobalNumElements();
  if (self_map.is_null()) {
    auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    self_map = Teuchos::rcp(new map_t(n, 0, self));
  }
  auto lm = A_root->getLocalMatrixHost();
  auto colmap = A_root->getColMap();
  using rows_t = typename crs_t::local_graph_device_type::row_map_type::non_const_type;
  using cols_t = typename crs_t::local_graph_device_type::entries_type::non_const_type;
  using vals_t = typename crs_t::local_matrix_device_type::values_type::non_const_type;
  rows_t rows("fluid::self_rows", lm.graph.row_map.extent(0));
  cols_t cols("fluid::self_cols", lm.graph.entries.extent(0));
  vals_t vals("fluid::self_vals", lm.values.extent(0));
  auto hr = Kokkos::create_mirror_view(rows);
  auto hc = Kokkos::create_mirror_view(cols);
  auto hv = Kokkos::create_mirror_view(vals);
  for (size_t i = 0; i < hr.extent(0); ++i) hr(i) = lm.graph.row_map(i);
  for (size_t k = 0; k < hc.extent(0); ++k) {
    hc(k) = static_cast<lo_t>(colmap->getGlobalElement(lm.graph.entries(k)));
    hv(k) = lm.values(k);
  }
  // Sort each row by column (KLU2 expects sorted rows).
  for (size_t i = 0; i + 1 < hr.extent(0); ++i) {
    std::vector<std::pair<lo_t, double>> row;
    for (size_t k = hr(i); k < hr(i + 1); ++k) row.emplace_back(hc(k), hv(k));
    std::sort(row.begin(), row.end());
    for (size_t k = hr(i), j = 0; k < hr(i + 1); ++k, ++j) {
      hc(k) = row[j].first;
      hv(k) = row[j].second;
    }
  }
  Kokkos::deep_copy(rows, hr);
  Kokkos::deep_copy(cols, hc);
  Kokkos::deep_copy(vals, hv);
  A_self = Teuchos::rcp(new crs_t(self_map, self_map, rows, cols, vals));
  A_self->fillComplete(self_map, self_map);
  factor_local(*A_self);
}

void LinearSolver::Impl::direct_solve(const mv_t& b, mv_t& x) const {
  if (root_map.is_null() != (A->getComm()->getSize() == 1))
    throw std::logic_error("LinearSolver: KLU2 solve before the first set-up");
  if (root_map.is_null()) {
    x.assign(b);
    auto hx = x.getLocalViewHost(Tpetra::Access::ReadWrite);
    direct->solve(hx.data());
  } else {
    mv_t Xr(root_map, 1);
    Xr.doImport(b, *to_root, Tpetra::INSERT);
    if (A->getComm()->getRank() == 0) {
      auto hx = Xr.getLocalViewHost(Tpetra::Access::ReadWrite);
      direct->solve(hx.data());
    }
    x.doExport(Xr, *to_root, Tpetra::INSERT);
  }
}

void LinearSolver::update() {
  Teuchos::Time timer("setup", true);
  auto& I = *impl_;
  if (I.uses_direct()) {
    I.factor();
  } else if (I.cfg.preconditioner != "NONE" && I.cfg.preconditioner != "none") {
    if (I.prec.is_null()) {
      Teuchos::RCP<const row_t> rowA = I.A;
      I.prec = Ifpack2::Factory::create<row_t>(I.cfg.preconditioner, rowA);
      Teuchos::ParameterList pl(I.cfg.ifpack2);
      if (I.cfg.preconditioner == "RILUK") {
        pl.get("fact: iluk level-of-fill", 1);
      } else if (I.cfg.preconditioner == "SCHWARZ") {
        pl.get("schwarz: inner preconditioner name", std::string("RILUK"));
        pl.get("schwarz: overlap level", 1);
        pl.get("schwarz: use reordering", false);
        if (!pl.isSublist("schwarz: inner preconditioner parameters"))
          pl.sublist("schwarz: inner preconditioner parameters").set("fact: iluk level-of-fill", 1);
      }
      I.prec->setParameters(pl);
    }
    if (!I.initialized) {
      I.prec->initialize();
      I.initialized = true;
    }
    I.prec->compute();
  }
  timer.stop();
  I.setup_seconds = timer.totalElapsedTime();
}

SolveStats LinearSolver::solve(const mv_t& b, mv_t& x) {
  auto& I = *impl_;
  SolveStats st;
  st.setup_seconds = I.setup_seconds;  // counted once: a reused set-up costs nothing more
  I.setup_seconds = 0;
  Teuchos::Time timer("solve", true);
  auto X = Teuchos::rcpFromRef(x);
  auto B = Teuchos::rcpFromRef(b);
  if (I.cfg.solver == "klu2") {
    I.direct_solve(b, x);
    st.iterations = 1;
    // Relative residual of the direct solve, reported like Belos' achieved tolerance.
    mv_t r(b.getMap(), 1);
    I.A->apply(x, r);
    r.update(1.0, b, -1.0);
    Teuchos::Array<double> nr(1), nb(1);
    r.norm2(nr());
    b.norm2(nb());
    st.achieved_tol = nb[0] > 0 ? nr[0] / nb[0] : 0.0;
  } else {
    auto problem = Teuchos::rcp(new problem_t(I.A, X, B));
    if (!I.prec.is_null()) problem->setRightPrec(I.prec);
    if (!I.direct_prec.is_null()) problem->setRightPrec(I.direct_prec);
    problem->setProblem();
    I.krylov->setProblem(problem);
    Belos::ReturnType rc = I.krylov->solve();
    st.iterations = I.krylov->getNumIters();
    st.achieved_tol = I.krylov->achievedTol();
    st.converged = (rc == Belos::Converged);
  }
  timer.stop();
  st.solve_seconds = timer.totalElapsedTime();
  return st;
}

}  // namespace talus::fluid
