#pragma once
// Small builders shared by the coupling tests: a structured triangle mesh built by hand
// (no gmsh) and grain engines from lists of disks.
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <vector>

#include "coupling/coupler.hpp"
#include "grains/engine.hpp"
#include "fluid/mesh.hpp"

namespace talus::test {

// nx x ny squares on [x0, x0 + lx] x [y0, y0 + ly], each cut along a diagonal that
// alternates cell by cell (so interior nodes see 4 or 8 triangles).
inline fluid::Mesh grid_mesh(int nx, int ny, double lx, double ly, double x0 = 0, double y0 = 0) {
  fluid::Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      m.x.push_back(x0 + lx * i / nx);
      m.x.push_back(y0 + ly * j / ny);
    }
  auto id = [&](int i, int j) { return (long long)(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const long long a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const std::vector<long long> t = (i + j) % 2 ? std::vector<long long>{a, b, c, a, c, d}
                                                   : std::vector<long long>{a, b, d, b, c, d};
      m.tri.insert(m.tri.end(), t.begin(), t.end());
    }
  m.owned_begin = {0, m.num_nodes()};
  return m;
}

// Deterministic pseudo-random numbers in [0, 1) (same on every platform).
struct Lcg {
  std::uint64_t s = 12345;
  double operator()() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

inline BodySpec disk_body(double x, double y, double r, double rho = 2500, int n = 1) {
  BodySpec b;
  b.x = x;
  b.y = y;
  b.radii.assign(n, r);
  b.density = rho;
  return b;
}

// Fluid solution vector (vx, vy, p per node) from functions of the node position.
template <class F>
std::vector<double> nodal_solution(const fluid::Mesh& m, F&& f) {
  std::vector<double> s(3 * m.num_nodes());
  for (long long n = 0; n < m.num_nodes(); ++n) f(m.x[2 * n], m.x[2 * n + 1], &s[3 * n]);
  return s;
}

template <class V>
auto host(const V& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

}  // namespace talus::test
