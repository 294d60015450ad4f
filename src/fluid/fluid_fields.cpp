// FluidSolver's fields set from outside: porosity, drag, momentum source (the coupling's
// setters) and a prescribed state.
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



namespace talus::fluid {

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

}  // namespace talus::fluid
