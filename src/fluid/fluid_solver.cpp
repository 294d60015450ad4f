// FluidSolver: maps, FE graph, boundary conditions and the nonlinear iteration.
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

#include "core/model.hpp"

namespace talus::fluid {

void kovasznay_exact(double re, double x, double y, double* vp) {
  const double pi = 3.14159265358979323846;
  const double lam = re / 2.0 - std::sqrt(re * re / 4.0 + 4.0 * pi * pi);
  vp[0] = 1.0 - std::exp(lam * x) * std::cos(2 * pi * y);
  vp[1] = lam / (2 * pi) * std::exp(lam * x) * std::sin(2 * pi * y);
  vp[2] = -0.5 * std::exp(2 * lam * x);
}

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

template <class V, class H>
V to_device(const std::string& label, const H& host) {
  V v(label, host.extent(0));
  Kokkos::deep_copy(v, host);
  return v;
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

void FluidSolver::setup_boundary_conditions() {
  const long long nn = mesh_.num_nodes();
  std::vector<char> mask(kDofs * nn, 0);
  std::vector<double> value(kDofs * nn, 0.0), traction(kDofs * nn, 0.0);
  const double re = cfg_.density / cfg_.viscosity;  // Kovasznay: U = L = 1
  has_pressure_level_ = false;
  for (const auto& bc : cfg_.bcs) {
    const int g = mesh_.group(bc.group);
    if (g < 0) {
      std::ostringstream msg;
      msg << "deck " << cfg_.deck_file << ": key 'fluid/bc/" << bc.group
          << "': no boundary group of that name in the mesh (have:";
      for (auto& n : mesh_.group_names) msg << " " << n;
      throw DeckError(msg.str() + ")");
    }
    auto nodes = mesh_.group_nodes(g);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (long long n : nodes)
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], mesh_.x[2 * n + d]);
        hi[d] = std::max(hi[d], mesh_.x[2 * n + d]);
      }
    const int along = (hi[0] - lo[0] >= hi[1] - lo[1]) ? 0 : 1;
    const int normal_axis = 1 - along;
    const double flat = 1e-9 * std::max(hi[along] - lo[along], 1e-300);
    auto require_flat = [&]() {
      if (hi[normal_axis] - lo[normal_axis] > flat)
        throw std::runtime_error("fluid/bc/" + bc.group +
                                 ": slip and pressure conditions need a straight boundary "
                                 "parallel to x or y");
    };
    for (long long n : nodes) {
      const double x = mesh_.x[2 * n], y = mesh_.x[2 * n + 1];
      switch (bc.type) {
        case BcType::NoSlip:
        case BcType::Velocity: {
          double v[3] = {0, 0, 0};
          if (bc.type == BcType::Velocity) {
            if (bc.profile == Profile::Uniform) {
              v[0] = bc.velocity[0];
              v[1] = bc.velocity[1];
            } else if (bc.profile == Profile::Parabolic) {
              const double s = mesh_.x[2 * n + along], l = hi[along] - lo[along];
              const double shape = 4.0 * (s - lo[along]) * (hi[along] - s) / (l * l);
              v[0] = bc.velocity[0] * shape;
              v[1] = bc.velocity[1] * shape;
            } else {
              kovasznay_exact(re, x, y, v);
            }
          }
          for (int c = 0; c < 2; ++c) {
            mask[kDofs * n + c] = 1;
            value[kDofs * n + c] = v[c];
          }
          break;
        }
        case BcType::Slip:
          require_flat();
          mask[kDofs * n + normal_axis] = 1;
          value[kDofs * n + normal_axis] = 0.0;
          break;
        case BcType::Pressure:
          require_flat();
          mask[kDofs * n + along] = 1;  // parallel inflow/outflow
          value[kDofs * n + along] = 0.0;
          // The pressure too, strongly: the weak traction alone leaves an O(h) PSPG
          // boundary layer in p (residual-based terms miss the P1 viscous term).
          mask[kDofs * n + 2] = 1;
          value[kDofs * n + 2] = bc.pressure;
          break;
        case BcType::Outflow:
          break;
      }
    }
    if (bc.type == BcType::Pressure || bc.type == BcType::Outflow) has_pressure_level_ = true;
    if (bc.type == BcType::Pressure && bc.pressure != 0.0) {
      // <w, p_bc n> on the edges of the group, n the outward normal.
      std::unordered_map<long long, long long> third;  // edge key -> opposite node
      auto key = [nn](long long a, long long b) { return std::min(a, b) * nn + std::max(a, b); };
      std::set<long long> wanted;
      const auto& ed = mesh_.group_edges[g];
      for (size_t k = 0; k + 1 < ed.size(); k += 2) wanted.insert(key(ed[k], ed[k + 1]));
      for (long long t = 0; t < mesh_.num_triangles(); ++t)
        for (int a = 0; a < 3; ++a) {
          long long k = key(mesh_.tri[3 * t + a], mesh_.tri[3 * t + (a + 1) % 3]);
          if (wanted.count(k)) third[k] = mesh_.tri[3 * t + (a + 2) % 3];
        }
      for (size_t k = 0; k + 1 < ed.size(); k += 2) {
        const long long a = ed[k], b = ed[k + 1], c = third.at(key(a, b));
        const double tx = mesh_.x[2 * b] - mesh_.x[2 * a],
                     ty = mesh_.x[2 * b + 1] - mesh_.x[2 * a + 1];
        const double len = std::hypot(tx, ty);
        double nx = ty / len, ny = -tx / len;
        const double cx = mesh_.x[2 * c] - mesh_.x[2 * a],
                     cy = mesh_.x[2 * c + 1] - mesh_.x[2 * a + 1];
        if (nx * cx + ny * cy > 0) {
          nx = -nx;
          ny = -ny;
        }
        for (long long m : {a, b}) {
          traction[kDofs * m + 0] += bc.pressure * nx * 0.5 * len;
          traction[kDofs * m + 1] += bc.pressure * ny * 0.5 * len;
        }
      }
    }
  }
  // Pressure level: pin the node nearest pin_point (one identity row, no dense row).
  const bool pin = cfg_.pin_mode == "on" || (cfg_.pin_mode == "auto" && !has_pressure_level_);
  pinned_node_ = -1;
  if (pin) {
    double best = std::numeric_limits<double>::infinity();
    for (long long n = 0; n < nn; ++n) {
      double d =
          std::hypot(mesh_.x[2 * n] - cfg_.pin_point[0], mesh_.x[2 * n + 1] - cfg_.pin_point[1]);
      if (d < best) {
        best = d;
        pinned_node_ = n;
      }
    }
    mask[kDofs * pinned_node_ + 2] = 1;
    value[kDofs * pinned_node_ + 2] = 0.0;
  }

  const size_t no = overlap_nodes_.size();
  Kokkos::View<int*, fdevice_t> dir("fluid::dirichlet", kDofs * no);
  auto hdir = Kokkos::create_mirror_view(dir);
  for (size_t i = 0; i < no; ++i)
    for (int c = 0; c < kDofs; ++c) hdir(kDofs * i + c) = mask[kDofs * overlap_nodes_[i] + c];
  Kokkos::deep_copy(dir, hdir);
  data_.dirichlet = dir;
  const long long nown = num_owned_nodes();
  std::vector<lo_t> dofs;
  std::vector<double> vals;
  Kokkos::View<double*, fdevice_t> tr("fluid::traction", kDofs * nown);
  auto htr = Kokkos::create_mirror_view(tr);
  dirichlet_owned_.assign(kDofs * nown, 0);
  dirichlet_value_.assign(kDofs * nown, 0.0);
  for (long long i = 0; i < nown; ++i)
    for (int c = 0; c < kDofs; ++c) {
      const long long gd = kDofs * (owned_begin_ + i) + c;
      htr(kDofs * i + c) = traction[gd];
      if (mask[gd]) {
        dofs.push_back(static_cast<lo_t>(kDofs * i + c));
        vals.push_back(value[gd]);
        dirichlet_owned_[kDofs * i + c] = 1;
        dirichlet_value_[kDofs * i + c] = value[gd];
      }
    }
  Kokkos::deep_copy(tr, htr);
  data_.traction = tr;
  Kokkos::View<lo_t*, Kokkos::HostSpace> hd(dofs.data(), dofs.size());
  Kokkos::View<double*, Kokkos::HostSpace> hv(vals.data(), vals.size());
  data_.bc_dofs = Kokkos::View<lo_t*, fdevice_t>("fluid::bc_dofs", dofs.size());
  data_.bc_values = Kokkos::View<double*, fdevice_t>("fluid::bc_values", vals.size());
  Kokkos::deep_copy(data_.bc_dofs, hd);
  Kokkos::deep_copy(data_.bc_values, hv);
  std::vector<lo_t> cols(dofs.size());
  auto colmap = graph_->getColMap();
  for (size_t k = 0; k < dofs.size(); ++k)
    cols[k] = colmap->getLocalElement(overlap_map_->getGlobalElement(dofs[k]));
  Kokkos::View<lo_t*, Kokkos::HostSpace> hcol(cols.data(), cols.size());
  data_.bc_cols = Kokkos::View<lo_t*, fdevice_t>("fluid::bc_cols", cols.size());
  Kokkos::deep_copy(data_.bc_cols, hcol);

  // Start from the boundary values.
  auto hx = x_->getLocalViewHost(Tpetra::Access::ReadWrite);
  for (size_t k = 0; k < dofs.size(); ++k) hx(dofs[k], 0) = vals[k];
}

void FluidSolver::refresh_porosity_overlap() {
  // Owned nodal fields -> overlap views, through a node-level import built on demand.
  static_assert(kDofs == 3, "three dofs per node");
  mv_t own(owned_map_, 1), ovl(overlap_map_, 1);
  {
    auto h = own.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (long long i = 0; i < num_owned_nodes(); ++i) {
      h(3 * i, 0) = porosity_owned_[i];
      h(3 * i + 1, 0) = source_owned_[2 * i];
      h(3 * i + 2, 0) = source_owned_[2 * i + 1];
    }
  }
  ovl.doImport(own, *importer_, Tpetra::INSERT);
  mv_t own2(owned_map_, 1), ovl2(overlap_map_, 1);
  {
    auto h = own2.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (long long i = 0; i < num_owned_nodes(); ++i) h(3 * i, 0) = porosity_old_owned_[i];
  }
  ovl2.doImport(own2, *importer_, Tpetra::INSERT);
  auto po = Kokkos::create_mirror_view(data_.porosity);
  auto pold = Kokkos::create_mirror_view(data_.porosity_old);
  auto so = Kokkos::create_mirror_view(data_.source);
  auto h = ovl.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto h2 = ovl2.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < overlap_nodes_.size(); ++i) {
    po(i) = h(3 * i, 0);
    so(i, 0) = h(3 * i + 1, 0);
    so(i, 1) = h(3 * i + 2, 0);
    pold(i) = h2(3 * i, 0);
  }
  Kokkos::deep_copy(data_.porosity, po);
  Kokkos::deep_copy(data_.porosity_old, pold);
  Kokkos::deep_copy(data_.source, so);
}

void FluidSolver::set_porosity(const std::vector<double>& phi) {
  if (static_cast<long long>(phi.size()) != num_owned_nodes())
    throw std::invalid_argument("FluidSolver::set_porosity: one value per owned node");
  for (double p : phi)
    if (!(p > 0.0 && p <= 1.0))
      throw std::invalid_argument("FluidSolver::set_porosity: porosity must be in (0, 1]");
  porosity_owned_ = phi;
  if (time_ == 0.0) porosity_old_owned_ = phi;  // no jump before the first step
  refresh_porosity_overlap();
}

void FluidSolver::set_porosity(const std::function<double(double, double)>& phi) {
  std::vector<double> v(num_owned_nodes());
  for (long long i = 0; i < num_owned_nodes(); ++i)
    v[i] = phi(mesh_.x[2 * (owned_begin_ + i)], mesh_.x[2 * (owned_begin_ + i) + 1]);
  set_porosity(v);
}

void FluidSolver::set_drag(const std::vector<double>& K, const std::vector<double>& u_grain) {
  if (static_cast<long long>(K.size()) != num_owned_nodes() ||
      static_cast<long long>(u_grain.size()) != 2 * num_owned_nodes())
    throw std::invalid_argument("FluidSolver::set_drag: K per owned node, u_grain 2 per node");
  mv_t own(owned_map_, 1), ovl(overlap_map_, 1);
  {
    auto h = own.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (long long i = 0; i < num_owned_nodes(); ++i) {
      if (K[i] < 0.0) throw std::invalid_argument("FluidSolver::set_drag: K must be >= 0");
      h(3 * i, 0) = drag_owned_[3 * i] = K[i];
      h(3 * i + 1, 0) = drag_owned_[3 * i + 1] = u_grain[2 * i];
      h(3 * i + 2, 0) = drag_owned_[3 * i + 2] = u_grain[2 * i + 1];
    }
  }
  ovl.doImport(own, *importer_, Tpetra::INSERT);
  auto hd = Kokkos::create_mirror_view(data_.drag);
  auto h = ovl.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < overlap_nodes_.size(); ++i)
    for (int c = 0; c < 3; ++c) hd(i, c) = h(3 * i + c, 0);
  Kokkos::deep_copy(data_.drag, hd);
}

void FluidSolver::set_momentum_source(const std::vector<double>& f) {
  if (static_cast<long long>(f.size()) != 2 * num_owned_nodes())
    throw std::invalid_argument("FluidSolver::set_momentum_source: two values per owned node");
  source_owned_ = f;
  refresh_porosity_overlap();
}

void FluidSolver::set_momentum_source(const std::function<void(double, double, double*)>& f) {
  std::vector<double> v(2 * num_owned_nodes());
  for (long long i = 0; i < num_owned_nodes(); ++i)
    f(mesh_.x[2 * (owned_begin_ + i)], mesh_.x[2 * (owned_begin_ + i) + 1], &v[2 * i]);
  set_momentum_source(v);
}

void FluidSolver::set_state(const std::function<void(double, double, double*)>& vp) {
  auto hx = x_->getLocalViewHost(Tpetra::Access::ReadWrite);
  for (long long i = 0; i < num_owned_nodes(); ++i) {
    double v[3];
    vp(mesh_.x[2 * (owned_begin_ + i)], mesh_.x[2 * (owned_begin_ + i) + 1], v);
    for (int c = 0; c < kDofs; ++c)
      hx(kDofs * i + c, 0) =
          dirichlet_owned_[kDofs * i + c] ? dirichlet_value_[kDofs * i + c] : v[c];
  }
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

namespace {
std::vector<double> owned_values(const mv_t& v) {
  auto h = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<double> out(h.extent(0));
  for (size_t i = 0; i < out.size(); ++i) out[i] = h(i, 0);
  return out;
}
void set_owned_values(mv_t& v, const double* first) {
  auto h = v.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (size_t i = 0; i < h.extent(0); ++i) h(i, 0) = first[i];
}
}  // namespace

std::vector<double> FluidSolver::gather_nodal(const std::vector<double>& mine, int per_node) const {
  std::vector<int> counts(nranks_), displs(nranks_);
  for (int r = 0; r < nranks_; ++r) {
    counts[r] = static_cast<int>(per_node * (mesh_.owned_begin[r + 1] - mesh_.owned_begin[r]));
    displs[r] = static_cast<int>(per_node * mesh_.owned_begin[r]);
  }
  std::vector<double> all(per_node * mesh_.num_nodes());
  MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
                 displs.data(), MPI_DOUBLE, comm_);
  return all;
}

std::vector<double> FluidSolver::gather_solution() const { return gather_nodal(owned_values(*x_), kDofs); }

std::vector<double> FluidSolver::gather_porosity() const { return gather_nodal(porosity_owned_, 1); }

FluidSolver::State FluidSolver::gather_state() const {
  State s;
  s.time = time_;
  s.solution = gather_solution();
  s.porosity = gather_porosity();
  s.porosity_old = gather_nodal(porosity_old_owned_, 1);
  if (!proj_prev_.is_null()) s.projection = gather_nodal(owned_values(*proj_prev_), kDofs);
  if (const DirectSolver* d = linear_->direct()) {
    s.pivot_values = d->pivot_values();
    s.pivot_age = d->since_fresh();
  }
  return s;
}

void FluidSolver::restore_state(const State& s) {
  const size_t nn = static_cast<size_t>(mesh_.num_nodes());
  const bool oss = !proj_prev_.is_null();
  if (s.solution.size() != kDofs * nn || s.porosity.size() != nn || s.porosity_old.size() != nn ||
      s.projection.size() != (oss ? kDofs * nn : 0))
    throw std::invalid_argument("FluidSolver::restore_state: fields of another mesh or subscale projection");
  time_ = s.time;
  porosity_owned_.assign(s.porosity.begin() + owned_begin_, s.porosity.begin() + owned_end_);
  porosity_old_owned_.assign(s.porosity_old.begin() + owned_begin_, s.porosity_old.begin() + owned_end_);
  refresh_porosity_overlap();
  set_owned_values(*x_, s.solution.data() + kDofs * owned_begin_);
  if (oss) set_owned_values(*proj_prev_, s.projection.data() + kDofs * owned_begin_);
  // Without pivots (Belos, an older checkpoint) KLU2 chooses them afresh: the run continues,
  // not bit for bit.
  if (DirectSolver* d = linear_->direct()) d->restore(s.pivot_values, s.pivot_age);
}

PointValues FluidSolver::sample(const std::vector<double>& points) const {
  const auto sol = gather_solution();
  const auto phi = gather_porosity();
  const size_t np = points.size() / 2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PointValues out;
  out.u.assign(2 * np, nan);
  out.p.assign(np, nan);
  out.grad_p.assign(2 * np, nan);
  out.porosity.assign(np, nan);
  // Uniform bins over the bounding box; each triangle goes in every bin its box touches.
  const long long nt = mesh_.num_triangles();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (long long n = 0; n < mesh_.num_nodes(); ++n)
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], mesh_.x[2 * n + d]);
      hi[d] = std::max(hi[d], mesh_.x[2 * n + d]);
    }
  const int nb = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(nt) / 2.0)));
  const double bw[2] = {(hi[0] - lo[0]) / nb * (1 + 1e-12), (hi[1] - lo[1]) / nb * (1 + 1e-12)};
  std::vector<std::vector<long long>> bins(static_cast<size_t>(nb) * nb);
  auto bin_of = [&](double v, int d) {
    return std::min(nb - 1, std::max(0, static_cast<int>((v - lo[d]) / bw[d])));
  };
  for (long long t = 0; t < nt; ++t) {
    double tl[2] = {1e300, 1e300}, th[2] = {-1e300, -1e300};
    for (int a = 0; a < 3; ++a)
      for (int d = 0; d < 2; ++d) {
        tl[d] = std::min(tl[d], mesh_.x[2 * mesh_.tri[3 * t + a] + d]);
        th[d] = std::max(th[d], mesh_.x[2 * mesh_.tri[3 * t + a] + d]);
      }
    for (int i = bin_of(tl[0], 0); i <= bin_of(th[0], 0); ++i)
      for (int j = bin_of(tl[1], 1); j <= bin_of(th[1], 1); ++j) bins[i * nb + j].push_back(t);
  }
  for (size_t k = 0; k < np; ++k) {
    const double px = points[2 * k], py = points[2 * k + 1];
    if (px < lo[0] - 1e-12 || px > hi[0] + 1e-12 || py < lo[1] - 1e-12 || py > hi[1] + 1e-12)
      continue;
    for (long long t : bins[bin_of(px, 0) * nb + bin_of(py, 1)]) {
      const long long* n = &mesh_.tri[3 * t];
      const double* x0 = &mesh_.x[2 * n[0]];
      const double* x1 = &mesh_.x[2 * n[1]];
      const double* x2 = &mesh_.x[2 * n[2]];
      const double xs[3][2] = {{x0[0], x0[1]}, {x1[0], x1[1]}, {x2[0], x2[1]}};
      double b[3][2];
      const double det = p1_gradients(xs, b);
      // Weights by Cramer's rule (p1_barycentric rounds differently: the probes keep their bits).
      const double l1 = ((px - x0[0]) * (x2[1] - x0[1]) - (x2[0] - x0[0]) * (py - x0[1])) / det;
      const double l2 = ((x1[0] - x0[0]) * (py - x0[1]) - (px - x0[0]) * (x1[1] - x0[1])) / det;
      const double l0 = 1.0 - l1 - l2, eps = -1e-10;
      if (l0 < eps || l1 < eps || l2 < eps) continue;
      const double lam[3] = {l0, l1, l2};
      out.u[2 * k] = out.u[2 * k + 1] = out.p[k] = out.porosity[k] = 0.0;
      out.grad_p[2 * k] = out.grad_p[2 * k + 1] = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double bx = b[a][0], by = b[a][1];
        out.u[2 * k] += lam[a] * sol[kDofs * n[a]];
        out.u[2 * k + 1] += lam[a] * sol[kDofs * n[a] + 1];
        out.p[k] += lam[a] * sol[kDofs * n[a] + 2];
        out.porosity[k] += lam[a] * phi[n[a]];
        out.grad_p[2 * k] += bx * sol[kDofs * n[a] + 2];
        out.grad_p[2 * k + 1] += by * sol[kDofs * n[a] + 2];
      }
      break;
    }
  }
  return out;
}

void FluidSolver::boundary_force(const std::string& group, double F[2]) const {
  const int g = mesh_.group(group);
  if (g < 0) throw std::runtime_error("boundary_force: no group '" + group + "'");
  double local[2] = {0, 0};
  auto h = R_->getLocalViewHost(Tpetra::Access::ReadOnly);
  for (long long n : mesh_.group_nodes(g)) {
    if (n < owned_begin_ || n >= owned_end_) continue;
    const long long i = n - owned_begin_;
    local[0] += h(kDofs * i, 1);
    local[1] += h(kDofs * i + 1, 1);
  }
  MPI_Allreduce(local, F, 2, MPI_DOUBLE, MPI_SUM, comm_);
  // The residual at a Dirichlet node is the traction (sigma - p I) n the fluid would need
  // there (n out of the fluid); the body feels the opposite.
  F[0] = -F[0];
  F[1] = -F[1];
}

std::vector<double> FluidSolver::apply_jacobian(const std::vector<double>& x, bool steady) {
  xo_old_->doImport(*x_old_, *importer_, Tpetra::INSERT);
  assemble_system(steady ? 0.0 : 1.0 / cfg_.dt, 0.0, true);
  mv_t in(owned_map_, 1), out(owned_map_, 1);
  set_owned_values(in, x.data() + kDofs * owned_begin_);
  Ac_->apply(in, out);
  return gather_nodal(owned_values(out), kDofs);
}

double FluidSolver::time_assembly(bool matrix, int repeats) {
  xo_old_->doImport(*x_old_, *importer_, Tpetra::INSERT);
  MPI_Barrier(comm_);
  Teuchos::Time t("assembly", true);
  for (int k = 0; k < repeats; ++k) assemble_system(cfg_.steady ? 0.0 : 1.0 / cfg_.dt, 0.0, matrix);
  MPI_Barrier(comm_);
  t.stop();
  return t.totalElapsedTime() / repeats;
}

}  // namespace talus::fluid
