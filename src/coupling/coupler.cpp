// Fluid-grain coupling, host side (see coupler.hpp).
#include "coupling/coupler.hpp"

#include <cmath>
#include <stdexcept>

#include "fluid/fluid_solver.hpp"
#include "kernels/fluid/p1.hpp"
#include "core/built.hpp"

namespace talus {

Coupler::Coupler(const fluid::Mesh& mesh, const CouplingParams& p) : params(p) {
  ++built().couplers;
  const int nn = int(mesh.num_nodes()), nt = int(mesh.num_triangles());
  if (nn == 0 || nt == 0) throw std::invalid_argument("Coupler: empty mesh");
  if (!(p.phi_min > 0 && p.phi_min <= 1))
    throw std::invalid_argument("Coupler: phi_min must be in (0, 1]");  // drag divides by phi
  mesh_.n_nodes = nn;
  mesh_.n_tri = nt;
  mesh_.x = vec2_v("Coupling::x", nn);
  mesh_.tri = tri_v("Coupling::tri", nt);
  auto x = Kokkos::create_mirror_view(mesh_.x);
  auto tri = Kokkos::create_mirror_view(mesh_.tri);
  for (int n = 0; n < nn; ++n) {
    x(n, 0) = mesh.x[2 * n];
    x(n, 1) = mesh.x[2 * n + 1];
  }
  double area = 0;
  for (int e = 0; e < nt; ++e) {
    int a = int(mesh.tri[3 * e]), b = int(mesh.tri[3 * e + 1]), c = int(mesh.tri[3 * e + 2]);
    const double xe[3][2] = {{x(a, 0), x(a, 1)}, {x(b, 0), x(b, 1)}, {x(c, 0), x(c, 1)}};
    double grad[3][2];
    const double j = p1_gradients(xe, grad);
    if (j < 0) std::swap(b, c);  // the kernels want counter-clockwise elements
    tri(e, 0) = a;
    tri(e, 1) = b;
    tri(e, 2) = c;
    area += 0.5 * std::fabs(j);
  }
  Kokkos::deep_copy(mesh_.x, x);
  Kokkos::deep_copy(mesh_.tri, tri);
  mesh_geometry(mesh_);
  // Bins about one right-triangle leg wide: a few elements per cell on any mesh.
  build_mesh_search(mesh_, std::sqrt(2.0 * area / nt));
  porosity = real_v("Coupling::porosity", nn);
  source = vec2_v("Coupling::source", nn);
  drag_K = real_v("Coupling::drag_K", nn);
  drag_U = vec2_v("Coupling::drag_U", nn);
  fluid_.v = vec2_v("Coupling::v", nn);
  fluid_.p = real_v("Coupling::p", nn);
  fluid_.phi = porosity;
}

CouplingStats Coupler::update(const std::vector<double>& solution, const Bodies& b,
                              const Disks& d) {
  const int nn = mesh_.n_nodes;
  if (solution.size() != size_t(3 * nn))
    throw std::invalid_argument("Coupler::update: solution needs 3 values per node");
  auto v = Kokkos::create_mirror_view(fluid_.v);
  auto p = Kokkos::create_mirror_view(fluid_.p);
  for (int n = 0; n < nn; ++n) {
    v(n, 0) = solution[3 * n];
    v(n, 1) = solution[3 * n + 1];
    p(n) = solution[3 * n + 2];
  }
  Kokkos::deep_copy(fluid_.v, v);
  Kokkos::deep_copy(fluid_.p, p);
  if (int(drag.extent(0)) != d.n) {
    drag = vec2_v("Coupling::drag", d.n);
    pressure_force = vec2_v("Coupling::pressure_force", d.n);
    phi_disk = real_v("Coupling::phi_disk", d.n);
  }
  CouplingStats st;
  st.outside = locate_disks(mesh_, d, location);
  st.clamped = talus::porosity(mesh_, d, location, params.phi_min, porosity);
  if (int(disk_drag.k.extent(0)) != d.n) {
    disk_drag.k = real_v("Coupling::disk_k", d.n);
    disk_drag.u = vec2_v("Coupling::disk_u", d.n);
    disk_drag.kr = real_v("Coupling::disk_kr", d.n);
  }
  disk_forces(mesh_, b, d, location, fluid_, FluidProps{params.rho, params.eta, params.pore_response}, drag,
              pressure_force, phi_disk, disk_drag);
  add_forces(drag, pressure_force, d.force);
  if (int(exchange_force.extent(0)) != d.n) exchange_force = vec2_v("Coupling::exchange_force", d.n);
  Kokkos::deep_copy(exchange_force, d.force);
  // Total form: the grains' +V_d grad p goes back to the fluid; phase form: already in it.
  const double c1 = params.implicit_drag ? 0.0 : 1.0;
  const double c2 = params.pressure_form == fluid::PressureForm::Total ? 1.0 : 0.0;
  reaction(mesh_, location, drag, c1, pressure_force, c2, source);
  if (params.implicit_drag) drag_to_nodes(mesh_, location, disk_drag, drag_K, drag_U);
  Kokkos::fence();
  return st;
}

bool Coupler::refresh(const Bodies& b, const Disks& d) {
  if (int(exchange_force.extent(0)) != d.n || int(disk_drag.k.extent(0)) != d.n) return false;
  refresh_drag(b, d, exchange_force, disk_drag);
  return true;
}

CouplingStats Coupler::exchange(fluid::FluidSolver& solver, const Bodies& b, const Disks& d) {
  params.pressure_form = solver.config().pressure_form;
  CouplingStats st = update(solver.gather_solution(), b, d);
  solver.set_porosity(porosity_owned(solver.owned_begin(), solver.num_owned_nodes()));
  solver.set_momentum_source(source_owned(solver.owned_begin(), solver.num_owned_nodes()));
  if (params.implicit_drag)
    solver.set_drag(drag_coefficient_owned(solver.owned_begin(), solver.num_owned_nodes()),
                    grain_velocity_owned(solver.owned_begin(), solver.num_owned_nodes()));
  return st;
}

namespace {
// Rows [begin, begin + count) of a nodal View (1 or 2 components), flattened on the host.
template <class V>
std::vector<double> owned_slice(const V& v, long long begin, long long count) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<double> out;
  out.reserve(V::rank == 1 ? count : 2 * count);
  for (long long i = begin; i < begin + count; ++i) {
    if constexpr (V::rank == 1) {
      out.push_back(h(i));
    } else {
      out.push_back(h(i, 0));
      out.push_back(h(i, 1));
    }
  }
  return out;
}
}  // namespace

std::vector<double> Coupler::porosity_owned(long long begin, long long count) const {
  return owned_slice(porosity, begin, count);
}
std::vector<double> Coupler::source_owned(long long begin, long long count) const {
  return owned_slice(source, begin, count);
}
std::vector<double> Coupler::drag_coefficient_owned(long long begin, long long count) const {
  return owned_slice(drag_K, begin, count);
}
std::vector<double> Coupler::grain_velocity_owned(long long begin, long long count) const {
  return owned_slice(drag_U, begin, count);
}

}  // namespace talus
