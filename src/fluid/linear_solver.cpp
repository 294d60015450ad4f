// Belos + Ifpack2, or Amesos2 KLU2. Parameter sublists come straight from the deck;
// only missing keys get talus defaults.
#include "fluid/linear_solver.hpp"

#include <Amesos2.hpp>
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_Time.hpp>
#include <stdexcept>

namespace talus::fluid {

using prec_t = Ifpack2::Preconditioner<scalar_t, lo_t, go_t, fnode_t>;
using row_t = Tpetra::RowMatrix<scalar_t, lo_t, go_t, fnode_t>;
using belos_t = Belos::SolverManager<scalar_t, mv_t, op_t>;
using problem_t = Belos::LinearProblem<scalar_t, mv_t, op_t>;
using direct_t = Amesos2::Solver<crs_t, mv_t>;

struct LinearSolver::Impl {
  FluidConfig cfg;
  Teuchos::RCP<crs_t> A;
  Teuchos::RCP<prec_t> prec;
  Teuchos::RCP<belos_t> krylov;
  Teuchos::RCP<Teuchos::ParameterList> belos_params;
  Teuchos::RCP<direct_t> direct;
  bool direct_symbolic = false;
  bool initialized = false;
  double setup_seconds = 0;
};

LinearSolver::LinearSolver(const FluidConfig& cfg, Teuchos::RCP<crs_t> A) : impl_(new Impl) {
  impl_->cfg = cfg;
  impl_->A = A;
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
}

LinearSolver::~LinearSolver() = default;

double LinearSolver::last_setup_seconds() const { return impl_->setup_seconds; }

void LinearSolver::update() {
  Teuchos::Time timer("setup", true);
  auto& I = *impl_;
  if (I.cfg.solver == "klu2") {
    if (I.direct.is_null()) I.direct = Amesos2::create<crs_t, mv_t>("KLU2", I.A);
    if (!I.direct_symbolic) {
      I.direct->symbolicFactorization();
      I.direct_symbolic = true;
    }
    I.direct->numericFactorization();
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
  st.setup_seconds = I.setup_seconds;
  Teuchos::Time timer("solve", true);
  auto X = Teuchos::rcpFromRef(x);
  auto B = Teuchos::rcpFromRef(b);
  if (I.cfg.solver == "klu2") {
    I.direct->setX(X);
    I.direct->setB(B);
    I.direct->solve();
    st.iterations = 1;
  } else {
    auto problem = Teuchos::rcp(new problem_t(I.A, X, B));
    if (!I.prec.is_null()) problem->setRightPrec(I.prec);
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
