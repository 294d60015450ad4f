// FluidSolver's boundary conditions: the Dirichlet dofs and values of each group's kind
// (Kovasznay's exact flow among them).
#include "fluid/fluid_solver.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_Time.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "core/deck.hpp"


namespace talus::fluid {

void kovasznay_exact(double re, double x, double y, double* vp) {
  const double pi = 3.14159265358979323846;
  const double lam = re / 2.0 - std::sqrt(re * re / 4.0 + 4.0 * pi * pi);
  vp[0] = 1.0 - std::exp(lam * x) * std::cos(2 * pi * y);
  vp[1] = lam / (2 * pi) * std::exp(lam * x) * std::sin(2 * pi * y);
  vp[2] = -0.5 * std::exp(2 * lam * x);
}

// The edges of boundary group g with their length and outward unit normal (away from the
// triangle that holds the edge).
void FluidSolver::for_each_outward_edge(
    int g, const std::function<void(long long, long long, double, double, double)>& fn) const {
  const long long nn = mesh_.num_nodes();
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
    const double tx = mesh_.x[2 * b] - mesh_.x[2 * a], ty = mesh_.x[2 * b + 1] - mesh_.x[2 * a + 1];
    const double len = std::hypot(tx, ty);
    double nx = ty / len, ny = -tx / len;
    const double cx = mesh_.x[2 * c] - mesh_.x[2 * a], cy = mesh_.x[2 * c + 1] - mesh_.x[2 * a + 1];
    if (nx * cx + ny * cy > 0) {
      nx = -nx;
      ny = -ny;
    }
    fn(a, b, len, nx, ny);
  }
}

void FluidSolver::setup_boundary_conditions() {
  const long long nn = mesh_.num_nodes();
  std::vector<char> mask(kDofs * nn, 0);
  std::vector<double> value(kDofs * nn, 0.0), traction(kDofs * nn, 0.0);
  std::vector<double> backflow(2 * nn, 0.0);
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
    const bool open = bc.type == BcType::Pressure || bc.type == BcType::Outflow;
    if ((bc.type == BcType::Pressure && bc.pressure != 0.0) || (open && bc.backflow > 0.0))
      for_each_outward_edge(g, [&](long long a, long long b, double len, double nx, double ny) {
        for (long long m : {a, b}) {
          if (bc.type == BcType::Pressure) {  // <w, p_bc n>
            traction[kDofs * m + 0] += bc.pressure * nx * 0.5 * len;
            traction[kDofs * m + 1] += bc.pressure * ny * 0.5 * len;
          }
          if (open) {  // lumped <w, beta rho (u.n)_- v>: the node's share of the edge
            backflow[2 * m + 0] += bc.backflow * nx * 0.5 * len;
            backflow[2 * m + 1] += bc.backflow * ny * 0.5 * len;
          }
        }
      });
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
  Kokkos::View<double* [2], fdevice_t> bf("fluid::backflow", nown);
  Kokkos::View<lo_t* [2], fdevice_t> bfc("fluid::backflow_cols", nown);
  auto hbf = Kokkos::create_mirror_view(bf);
  auto hbfc = Kokkos::create_mirror_view(bfc);
  auto cmap = graph_->getColMap();
  for (long long i = 0; i < nown; ++i)
    for (int c = 0; c < 2; ++c) {
      hbf(i, c) = backflow[2 * (owned_begin_ + i) + c];
      hbfc(i, c) = cmap->getLocalElement(overlap_map_->getGlobalElement(kDofs * i + c));
    }
  Kokkos::deep_copy(bf, hbf);
  Kokkos::deep_copy(bfc, hbfc);
  data_.backflow = bf;
  data_.backflow_cols = bfc;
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

}  // namespace talus::fluid
