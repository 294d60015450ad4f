// FCLIB local-problem export (see fclib.hpp).
#include "io/fclib.hpp"

#include <cstdio>
#include <map>
#include <vector>

#include "grains/engine.hpp"
#include "io/h5.hpp"

namespace talus {

namespace {
// Rows (n, t) of the map from body velocity (vx, vy, omega) to the contact's
// relative velocity, for one side of a contact.
struct Jac {
  double g[2][3];
};
Jac jacobian(double nx, double ny, double rx, double ry, double sign) {
  const double tx = -ny, ty = nx;
  return {{{sign * nx, sign * ny, sign * (rx * ny - ry * nx)}, {sign * tx, sign * ty, sign * (rx * ty - ry * tx)}}};
}
}  // namespace

void write_fclib(const std::string& path, const Engine& e, double dt) {
  const auto& c = e.contacts;
  auto H = Kokkos::HostSpace();
  auto cb = Kokkos::create_mirror_view_and_copy(H, c.body);
  auto nrm = Kokkos::create_mirror_view_and_copy(H, c.normal);
  auto aa = Kokkos::create_mirror_view_and_copy(H, c.arm_a);
  auto ab = Kokkos::create_mirror_view_and_copy(H, c.arm_b);
  auto gap = Kokkos::create_mirror_view_and_copy(H, c.gap);
  auto mu = Kokkos::create_mirror_view_and_copy(H, c.mu);
  auto R = Kokkos::create_mirror_view_and_copy(H, c.impulse);
  const auto hb = host_copy(e.bodies);
  const auto& vf = hb.v_free;
  const auto &im = hb.inv_mass, &ii = hb.inv_inertia;
  const int nc = c.n;
  // Jacobian blocks per (contact, body).
  std::map<int, std::vector<std::pair<int, Jac>>> by_body;
  std::vector<std::vector<std::pair<int, Jac>>> by_contact(nc);
  for (int k = 0; k < nc; ++k)
    for (int side = 0; side < 2; ++side) {
      int b = cb(k, side);
      if (b < 0) continue;
      Jac j = side ? jacobian(nrm(k, 0), nrm(k, 1), ab(k, 0), ab(k, 1), 1.0)
                   : jacobian(nrm(k, 0), nrm(k, 1), aa(k, 0), aa(k, 1), -1.0);
      by_body[b].push_back({k, j});
      by_contact[k].push_back({b, j});
    }
  // W = sum over shared bodies of G_k M^-1 G_l^T, assembled by columns (CSC).
  std::vector<std::map<int, double>> cols(2 * nc);
  for (const auto& [b, list] : by_body) {
    const double minv[3] = {im(b), im(b), ii(b)};
    for (const auto& [k, jk] : list)
      for (const auto& [l, jl] : list)
        for (int p = 0; p < 2; ++p)
          for (int q = 0; q < 2; ++q) {
            double w = 0;
            for (int a = 0; a < 3; ++a) w += jk.g[p][a] * minv[a] * jl.g[q][a];
            cols[2 * l + q][2 * k + p] += w;
          }
  }
  std::vector<int> colptr{0}, rows;
  std::vector<double> vals;
  for (const auto& col : cols) {
    for (const auto& [r, v] : col) {
      rows.push_back(r);
      vals.push_back(v);
    }
    colptr.push_back(int(rows.size()));
  }
  std::vector<double> q(2 * nc), r(2 * nc), u(2 * nc), mus(nc);
  for (int k = 0; k < nc; ++k) {
    for (const auto& [b, j] : by_contact[k])
      for (int p = 0; p < 2; ++p)
        for (int a = 0; a < 3; ++a) q[2 * k + p] += j.g[p][a] * vf(b, a);
    if (gap(k) > 0) q[2 * k] += gap(k) / dt;  // gap prediction, as in the solver
    r[2 * k] = R(k, 0);
    r[2 * k + 1] = R(k, 1);
    mus[k] = mu(k);
  }
  u = q;
  for (int col = 0; col < 2 * nc; ++col)
    for (int e2 = colptr[col]; e2 < colptr[col + 1]; ++e2) u[rows[e2]] += vals[e2] * r[col];
  h5::write_atomic(path, [&](h5::File& f) {
    int dim = 2, m = 2 * nc, n = 2 * nc, nz = -1, nzmax = int(vals.size());
    f.group("fclib_local");
    f.group("fclib_local/W");
    f.group("fclib_local/vectors");
    f.group("fclib_local/info");
    f.group("solution");
    f.write("fclib_local/spacedim", &dim, {1});
    f.write("fclib_local/W/m", &m, {1});
    f.write("fclib_local/W/n", &n, {1});
    f.write("fclib_local/W/nz", &nz, {1});
    f.write("fclib_local/W/nzmax", &nzmax, {1});
    f.write("fclib_local/W/p", colptr.data(), {colptr.size()});
    f.write("fclib_local/W/i", rows.data(), {rows.size()});
    f.write("fclib_local/W/x", vals.data(), {vals.size()});
    f.write("fclib_local/vectors/q", q.data(), {q.size()});
    f.write("fclib_local/vectors/mu", mus.data(), {mus.size()});
    f.write("solution/r", r.data(), {r.size()});
    f.write("solution/u", u.data(), {u.size()});
    f.attr("talus_dt", dt);
  });
}

}  // namespace talus
