// FluidSolver: maps, FE graph and the nonlinear iteration (boundary conditions in
// fluid_bc.cpp, fields set from outside in fluid_fields.cpp, state and sampling in
// fluid_state.cpp).
#include "fluid/fluid_solver.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_Time.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/built.hpp"

namespace talus::fluid {

FluidSolver::FluidSolver(const FluidConfig& cfg, MPI_Comm comm)
    : FluidSolver(cfg, build_mesh(cfg.mesh, comm), comm) {}

FluidSolver::FluidSolver(const FluidConfig& cfg, Mesh mesh, MPI_Comm comm)
    : cfg_(cfg), comm_(comm), mesh_(std::move(mesh)) {
  ++built().fluid_solvers;
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &nranks_);
  if (static_cast<int>(mesh_.owned_begin.size()) != nranks_ + 1) partition_mesh(mesh_, nranks_);
  setup();
}

FluidSolver::~FluidSolver() = default;

namespace {

Teuchos::RCP<const map_t> dof_map(const std::vector<long long>& nodes,
                                  const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  std::vector<go_t> gids;
  gids.reserve(kDofs * nodes.size());
  for (long long n : nodes)
    for (int c = 0; c < kDofs; ++c) gids.push_back(kDofs * n + c);
  const auto inv = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  return Teuchos::rcp(new map_t(inv, Teuchos::ArrayView<const go_t>(gids), 0, comm));
}

}  // namespace

void FluidSolver::setup() {
  tcomm_ = Teuchos::rcp(new Teuchos::MpiComm<int>(comm_));
  owned_begin_ = mesh_.owned_begin[rank_];
  owned_end_ = mesh_.owned_begin[rank_ + 1];
  const long long nt = mesh_.num_triangles();
  std::set<long long> ghosts;
  for (long long t = 0; t < nt; ++t) {
    if (mesh_.owner_of_triangle(t) != rank_) continue;
    elem_ids_.push_back(t);
    for (int a = 0; a < 3; ++a) {
      long long n = mesh_.tri[3 * t + a];
      if (n < owned_begin_ || n >= owned_end_) ghosts.insert(n);
    }
  }
  std::vector<long long> owned;
  for (long long n = owned_begin_; n < owned_end_; ++n) owned.push_back(n);
  overlap_nodes_ = owned;
  overlap_nodes_.insert(overlap_nodes_.end(), ghosts.begin(), ghosts.end());
  std::unordered_map<long long, lo_t> lid;
  for (size_t i = 0; i < overlap_nodes_.size(); ++i) lid[overlap_nodes_[i]] = static_cast<lo_t>(i);

  owned_map_ = dof_map(owned, tcomm_);
  overlap_map_ = dof_map(overlap_nodes_, tcomm_);
  importer_ = Teuchos::rcp(new import_t(owned_map_, overlap_map_));

  // FE graph: one 9 x 9 clique per owned element, built once.
  // Row lengths bound from the whole mesh: an owned row also receives the columns of
  // elements owned by other ranks. The column map is built by Tpetra for the same reason.
  std::vector<int> valence(mesh_.num_nodes(), 0);
  for (long long t = 0; t < nt; ++t)
    for (int a = 0; a < 3; ++a) valence[mesh_.tri[3 * t + a]] += 2;
  const int max_valence = *std::max_element(valence.begin(), valence.end());
  const size_t max_entries = kDofs * static_cast<size_t>(max_valence + 1);
  graph_ = Teuchos::rcp(new graph_t(owned_map_, overlap_map_, max_entries));
  Tpetra::beginAssembly(*graph_);
  for (long long t : elem_ids_) {
    go_t cols[9];
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < kDofs; ++c) cols[kDofs * a + c] = kDofs * mesh_.tri[3 * t + a] + c;
    for (int I = 0; I < 9; ++I) graph_->insertGlobalIndices(cols[I], 9, cols);
  }
  Tpetra::endAssembly(*graph_);
  A_ = Teuchos::rcp(new matrix_t(graph_));
  {
    auto lg = graph_->getLocalGraphDevice();  // owned rows: the graph is in owned mode
    using row_map_t = typename crs_t::local_graph_device_type::row_map_type::non_const_type;
    using entries_t = typename crs_t::local_graph_device_type::entries_type::non_const_type;
    row_map_t rows("fluid::rows", lg.row_map.extent(0));
    entries_t cols("fluid::cols", lg.entries.extent(0));
    Kokkos::deep_copy(rows, lg.row_map);
    Kokkos::deep_copy(cols, lg.entries);
    auto g = Teuchos::rcp(
        new Tpetra::CrsGraph<lo_t, go_t, fnode_t>(owned_map_, graph_->getColMap(), rows, cols));
    g->fillComplete(owned_map_, owned_map_);
    Ac_ = Teuchos::rcp(new crs_t(g));
    Ac_->fillComplete(owned_map_, owned_map_);
  }
  R_ = Teuchos::rcp(new femv_t(owned_map_, importer_, 2));
  x_ = Teuchos::rcp(new mv_t(owned_map_, 1));
  x_old_ = Teuchos::rcp(new mv_t(owned_map_, 1));
  rhs_ = Teuchos::rcp(new mv_t(owned_map_, 1));
  dx_ = Teuchos::rcp(new mv_t(owned_map_, 1));
  xo_ = Teuchos::rcp(new mv_t(overlap_map_, 1));
  xo_old_ = Teuchos::rcp(new mv_t(overlap_map_, 1));
  if (cfg_.projection == SubscaleProjection::Orthogonal) {
    proj_ = Teuchos::rcp(new femv_t(owned_map_, importer_, 1));
    proj_prev_ = Teuchos::rcp(new mv_t(owned_map_, 1));
    proj_o_ = Teuchos::rcp(new mv_t(overlap_map_, 1));
  }

  // Owned elements sorted by colour (deterministic sums, see assembly.hpp).
  {
    std::vector<long long> tn(3 * elem_ids_.size());
    for (size_t e = 0; e < elem_ids_.size(); ++e)
      for (int a = 0; a < 3; ++a) tn[3 * e + a] = mesh_.tri[3 * elem_ids_[e] + a];
    std::vector<int> colour;
    const int ncol = colour_elements(tn, colour);
    std::vector<long long> sorted;
    sorted.reserve(elem_ids_.size());
    colours_.assign(1, 0);
    for (int c = 0; c < ncol; ++c) {
      for (size_t e = 0; e < elem_ids_.size(); ++e)
        if (colour[e] == c) sorted.push_back(elem_ids_[e]);
      colours_.push_back(static_cast<int>(sorted.size()));
    }
    elem_ids_ = sorted;
  }

  // Element connectivity and node coordinates on the device.
  const size_t ne = elem_ids_.size(), no = overlap_nodes_.size();
  {
    Kokkos::View<lo_t* [3], fdevice_t> en("fluid::elem_nodes", ne);
    Kokkos::View<lo_t* [9], fdevice_t> ec("fluid::elem_cols", ne);
    auto hn = Kokkos::create_mirror_view(en);
    auto hc = Kokkos::create_mirror_view(ec);
    auto colmap = graph_->getColMap();
    for (size_t e = 0; e < ne; ++e)
      for (int a = 0; a < 3; ++a) {
        long long n = mesh_.tri[3 * elem_ids_[e] + a];
        hn(e, a) = lid[n];
        for (int c = 0; c < kDofs; ++c)
          hc(e, kDofs * a + c) = colmap->getLocalElement(kDofs * n + c);
      }
    Kokkos::deep_copy(en, hn);
    Kokkos::deep_copy(ec, hc);
    data_.elem_nodes = en;
    data_.elem_cols = ec;
    Kokkos::View<double* [2], fdevice_t> x("fluid::x", no);
    auto hx = Kokkos::create_mirror_view(x);
    for (size_t i = 0; i < no; ++i)
      for (int d = 0; d < 2; ++d) hx(i, d) = mesh_.x[2 * overlap_nodes_[i] + d];
    Kokkos::deep_copy(x, hx);
    data_.x = x;
  }
  data_.porosity = Kokkos::View<double*, fdevice_t>("fluid::porosity", no);
  data_.porosity_old = Kokkos::View<double*, fdevice_t>("fluid::porosity_old", no);
  data_.source = Kokkos::View<double* [2], fdevice_t>("fluid::source", no);
  data_.drag = Kokkos::View<double* [3], fdevice_t>("fluid::drag", no);
  data_.projection = Kokkos::View<double*, fdevice_t>("fluid::projection", kDofs * no);
  drag_owned_.assign(3 * num_owned_nodes(), 0.0);
  Kokkos::deep_copy(data_.porosity, 1.0);
  Kokkos::deep_copy(data_.porosity_old, 1.0);
  porosity_owned_.assign(num_owned_nodes(), 1.0);
  porosity_old_owned_ = porosity_owned_;
  source_owned_.assign(2 * num_owned_nodes(), 0.0);
  setup_boundary_conditions();
  linear_.reset(new LinearSolver(cfg_, Ac_));
}

AssemblyParams FluidSolver::assembly_params(double inv_dt, double inv_dt_pseudo,
                                            bool matrix) const {
  AssemblyParams prm;
  prm.rho = cfg_.density;
  prm.eta = cfg_.viscosity;
  prm.g[0] = cfg_.gravity[0];
  prm.g[1] = cfg_.gravity[1];
  prm.inv_dt = inv_dt;
  prm.inv_dt_pseudo = inv_dt_pseudo;
  prm.c_supg = cfg_.c_supg;
  prm.c_pspg = cfg_.c_pspg;
  prm.c_lsic = cfg_.c_lsic;
  prm.c_visc = cfg_.c_visc;
  prm.newton = cfg_.newton;
  prm.phase_pressure = cfg_.pressure_form == PressureForm::Phase;
  prm.conservative = cfg_.convection == Convection::Conservative;
  prm.orthogonal = cfg_.projection == SubscaleProjection::Orthogonal;
  prm.matrix = matrix;
  return prm;
}

void FluidSolver::assemble_system(double inv_dt, double inv_dt_pseudo, bool matrix) {
  const AssemblyParams prm = assembly_params(inv_dt, inv_dt_pseudo, matrix);
  xo_->doImport(*x_, *importer_, Tpetra::INSERT);
  assemble(data_, colours_, prm, *xo_, *xo_old_, matrix ? A_.get() : nullptr, *R_);
  if (matrix) {
    auto src = A_->getLocalMatrixDevice().values;
    auto dst = Ac_->getLocalMatrixDevice().values;
    Kokkos::deep_copy(dst, src);
  }
}

double FluidSolver::update_projection(double inv_dt, double* norm) {
  xo_->doImport(*x_, *importer_, Tpetra::INSERT);
  project_residual(data_, colours_, assembly_params(inv_dt, 0.0, false), *xo_, *xo_old_, *proj_);
  proj_o_->doImport(*proj_, *importer_, Tpetra::INSERT);
  Kokkos::deep_copy(
      data_.projection,
      Kokkos::subview(proj_o_->getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0));
  Teuchos::Array<double> n(1);
  proj_->norm2(n());
  *norm = n[0];
  proj_prev_->update(1.0, *proj_, -1.0);  // new - old
  proj_prev_->norm2(n());
  proj_prev_->assign(*proj_);
  return n[0];
}

double FluidSolver::residual_norm() const {
  Teuchos::Array<double> n(2);
  R_->norm2(n());
  return n[0];
}

NonlinearStats FluidSolver::nonlinear_solve(double inv_dt, bool steady) {
  NonlinearStats st;
  xo_old_->doImport(*x_old_, *importer_, Tpetra::INSERT);
  const bool ptc = steady && cfg_.pseudo_dt > 0.0;
  const bool oss = cfg_.projection == SubscaleProjection::Orthogonal;
  for (int it = 0;; ++it) {
    // Pseudo-transient continuation (switched evolution relaxation): the pseudo step
    // grows as the residual falls, so the last iterations are plain Newton.
    const double inv_pseudo =
        ptc ? (it == 0 ? 1.0 / cfg_.pseudo_dt : st.residual / (cfg_.pseudo_dt * st.residual0))
            : 0.0;
    Teuchos::Time ta("assembly", true);
    // Orthogonal subscales: the projection follows the iterate (fixed within a Newton
    // step), so the converged state solves the OSS equations; both must have settled.
    double pi_norm = 0.0;
    const double dpi = oss ? update_projection(inv_dt, &pi_norm) : 0.0;
    // A time step's Jacobian changes little between its iterations: with reuse its first
    // Jacobian, with its factorisation or preconditioner, serves them all (a chord
    // iteration, for KLU2 and Belos alike), so the later iterations assemble the residual
    // alone: the same Newton counts on the collapses measured, 0.72x the step with Belos
    // (docs/coupling.md). Every step starts from a fresh Jacobian.
    const bool new_jacobian = it == 0 || steady || !cfg_.reuse_factorisation;
    assemble_system(inv_dt, inv_pseudo, new_jacobian);
    const double r = residual_norm();
    ta.stop();
    st.assembly_seconds += ta.totalElapsedTime();
    st.elements_assembled += num_elements_owned();
    if (it == 0) st.residual0 = r;
    st.residual = r;
    st.projection_change = dpi;
    st.iterations = it;
    const bool settled = dpi <= cfg_.nl_atol || dpi <= cfg_.nl_rtol * pi_norm;
    if ((r <= cfg_.nl_atol || r <= cfg_.nl_rtol * st.residual0) && settled) {
      st.converged = true;
      break;
    }
    if (it >= cfg_.nl_max_iterations) break;
    rhs_->update(-1.0, *R_->getVector(0), 0.0);
    dx_->putScalar(0.0);
    if (new_jacobian) {
      linear_->update();
      ++st.setups;
    }
    SolveStats ls = linear_->solve(*rhs_, *dx_);
    st.linear_iterations += ls.iterations;
    st.solve_seconds += ls.setup_seconds + ls.solve_seconds;
    st.linear_setup_seconds += ls.setup_seconds;
    st.linear_solve_seconds += ls.solve_seconds;
    st.achieved_tol = ls.achieved_tol;
    if (cfg_.verbose_solver && rank_ == 0) {
      std::printf(
          "fluid: it %d |R| %.3e |dPi| %.3e linear %d its (tol %.2e) setup %.3f s solve %.3f s\n",
          it, r, dpi, ls.iterations, ls.achieved_tol, ls.setup_seconds, ls.solve_seconds);
    }
    x_->update(1.0, *dx_, 1.0);
  }
  // R_ now holds the residual at the final state (reactions for boundary_force).
  stats_ = st;
  return st;
}

NonlinearStats FluidSolver::step(double dt) {
  x_old_->assign(*x_);
  NonlinearStats st = nonlinear_solve(1.0 / dt, false);
  time_ += dt;
  porosity_old_owned_ = porosity_owned_;
  refresh_porosity_overlap();
  return st;
}

NonlinearStats FluidSolver::solve_steady() {
  x_old_->assign(*x_);
  return nonlinear_solve(0.0, true);
}

}  // namespace talus::fluid
