// Grains that leave the domain (column/open_end: they run off the floor's far end and
// fall): removed once their centre is below y_out, counted, their mass and their energy
// (ep_scale E_p + E_k at removal) kept in the balance, so E_d stays the dissipated energy.
#include <sstream>

#include "scenes/column/column.hpp"

namespace talus {

void remove_fallen(Simulation& sim, double y_out, std::vector<double>& x_ref, std::vector<double>& y_ref) {
  Engine& e = sim.engine;
  auto q = e.bodies.q;
  auto flags = e.bodies.flags;
  int below = 0;
  Kokkos::parallel_reduce("Simulation::remove_fallen", range_t(0, e.bodies.n),
                          KOKKOS_LAMBDA(int k, int& n) { n += !(flags(k) & kFixed) && q(k, 1) < y_out; }, below);
  if (below == 0) return;  // every step but a few
  auto H = Kokkos::HostSpace();
  auto hq = Kokkos::create_mirror_view_and_copy(H, q);
  auto hv = Kokkos::create_mirror_view_and_copy(H, e.bodies.v);
  auto m = Kokkos::create_mirror_view_and_copy(H, e.bodies.mass);
  auto I = Kokkos::create_mirror_view_and_copy(H, e.bodies.inertia);
  auto hf = Kokkos::create_mirror_view_and_copy(H, flags);
  std::vector<char> gone(e.bodies.n, 0);
  std::vector<double> xr, yr;
  double mass = 0;
  for (int k = 0; k < e.bodies.n; ++k) {
    gone[k] = !(hf(k) & kFixed) && hq(k, 1) < y_out;
    if (!gone[k]) {
      if (size_t(k) < x_ref.size()) {
        xr.push_back(x_ref[k]);
        yr.push_back(y_ref[k]);
      }
      continue;
    }
    const double ep = -m(k) * (e.settings.gx * hq(k, 0) + e.settings.gy * hq(k, 1));
    const double ek = 0.5 * m(k) * (hv(k, 0) * hv(k, 0) + hv(k, 1) * hv(k, 1)) + 0.5 * I(k) * hv(k, 2) * hv(k, 2);
    sim.removed_energy += sim.energy.scale * ep + ek;
    mass += m(k);
  }
  if (x_ref.size() == gone.size()) {
    x_ref = xr;
    y_ref = yr;
  }
  e.remove_bodies(gone);
  sim.removed += below;
  sim.removed_mass += mass;
  std::ostringstream os;
  os << "removed " << below << " grain(s) that left the domain (centre below y = " << y_out << " m) at t = "
     << sim.time << " s; " << sim.removed << " so far, " << sim.removed_mass << " kg";
  sim.out.log(os.str());
}

}  // namespace talus
