// FluidSolver's state read and written: gathers over the ranks, checkpoint state,
// point sampling, boundary forces and the bench hooks.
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

std::vector<double> FluidSolver::residual(bool steady) {
  xo_old_->doImport(*x_old_, *importer_, Tpetra::INSERT);
  assemble_system(steady ? 0.0 : 1.0 / cfg_.dt, 0.0, false);
  return gather_nodal(owned_values(*R_), kDofs);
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
