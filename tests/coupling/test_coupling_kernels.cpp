// Coupling kernels: porosity, the drag law, action-reaction, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "helpers.hpp"

using namespace talus;
using namespace talus::test;

namespace {

// Engine holding the given bodies (no walls); disk positions refreshed.
Engine engine_of(const std::vector<BodySpec>& b) {
  Engine e{EngineSettings{}};
  e.build(b, {});
  return e;
}

// n disks of radius r scattered over [lo, hi]^2, random velocities and spins.
std::vector<BodySpec> scattered(int n, double r, double lo, double hi) {
  Lcg rnd;
  std::vector<BodySpec> b;
  for (int i = 0; i < n; ++i) {
    BodySpec s = disk_body(lo + (hi - lo) * rnd(), lo + (hi - lo) * rnd(), r, 2500, 1 + i % 3);
    s.angle = 6.28 * rnd();
    s.vx = 0.2 * rnd() - 0.1;
    s.vy = 0.2 * rnd() - 0.1;
    s.omega = 10 * rnd() - 5;
    b.push_back(s);
  }
  return b;
}

// A fluid field with no symmetry: v linear, p quadratic.
std::vector<double> some_flow(const fluid::Mesh& m) {
  return nodal_solution(m, [](double x, double y, double* s) {
    s[0] = 0.1 + 0.2 * y;
    s[1] = -0.05 * x;
    s[2] = 3 * x - 5 * y + 2 * x * y;
  });
}

double solid_area(const Coupler& c) {
  auto phi = host(c.porosity);
  auto a = host(c.mesh().node_area);
  double s = 0;
  for (size_t n = 0; n < phi.extent(0); ++n) s += (1 - phi(n)) * a(n);
  return s;
}

// A host copy that owns its memory (host() returns the View itself on host spaces).
template <class V>
auto snapshot(const V& v) {
  auto h = Kokkos::create_mirror(Kokkos::HostSpace(), v);
  Kokkos::deep_copy(h, v);
  return h;
}

// du(i, out): the change of disk i's centre velocity from the body velocities v0 to v (host
// copies), recomputed from the positions.
template <class V0, class V1>
auto centre_velocity_change(const Engine& e, const V0& v0, const V1& v) {
  const auto x = host(e.disks.x);
  const auto q = host(e.bodies.q);
  const auto body = host(e.disks.body);
  return [=](int i, double du[2]) {
    const int b = body(i);
    const double rx = x(i, 0) - q(b, 0), ry = x(i, 1) - q(b, 1);
    du[0] = (v(b, 0) - v(b, 2) * ry) - (v0(b, 0) - v0(b, 2) * ry);
    du[1] = (v(b, 1) + v(b, 2) * rx) - (v0(b, 1) + v0(b, 2) * rx);
  };
}

}  // namespace

TEST(CouplingPorosity, LumpedAreasTileTheDomain) {
  Coupler c(grid_mesh(7, 5, 1.4, 1.0), CouplingParams{});
  auto a = host(c.mesh().node_area);
  double s = 0;
  for (size_t n = 0; n < a.extent(0); ++n) s += a(n);
  EXPECT_NEAR(s, 1.4, 1e-14);
}

TEST(CouplingPorosity, SolidAreaIsRecovered) {
  const auto mesh = grid_mesh(10, 10, 1.0, 1.0);
  Coupler c(mesh, CouplingParams{});
  Engine e = engine_of(scattered(60, 0.004, 0.02, 0.98));
  const auto st = c.update(some_flow(mesh), e.bodies, e.disks);
  EXPECT_EQ(st.outside, 0);
  EXPECT_EQ(st.clamped, 0);
  double disks = 0;
  auto r = host(e.disks.radius);
  for (int i = 0; i < e.disks.n; ++i) disks += M_PI * r(i) * r(i);
  std::printf("solid area: disks %.15e, nodes %.15e, rel %.1e\n", disks, solid_area(c),
              solid_area(c) / disks - 1);
  EXPECT_NEAR(solid_area(c), disks, 1e-14 * disks);
}

TEST(CouplingPorosity, DiskOnANodeAndAtACentroid) {
  const auto mesh = grid_mesh(4, 4, 1.0, 1.0);
  Coupler c(mesh, CouplingParams{});
  const double r = 0.05, a = M_PI * r * r, h = 0.25;
  // Node (2, 2) at (0.5, 0.5): i + j even, 4 triangles, lumped area 4 (h^2/2)/3.
  Engine e = engine_of({disk_body(0.5, 0.5, r)});
  c.update(some_flow(mesh), e.bodies, e.disks);
  auto phi = host(c.porosity);
  const int node = 2 * 5 + 2;
  EXPECT_NEAR(phi(node), 1 - a / (4 * h * h / 6), 1e-14);
  for (int n = 0; n < 25; ++n) {
    if (n != node) {
      EXPECT_NEAR(phi(n), 1.0, 1e-15) << n;
    }
  }
  // Centroid of the lower-left triangle of cell (0, 0) (nodes 0, 1, 5): a third each.
  Engine f = engine_of({disk_body(h / 3, h / 3, r)});
  c.update(some_flow(mesh), f.bodies, f.disks);
  phi = host(c.porosity);
  auto na = host(c.mesh().node_area);
  for (int n : {0, 1, 5}) EXPECT_NEAR(phi(n), 1 - a / 3 / na(n), 1e-14) << n;
}

TEST(CouplingPorosity, ClampsAndCountsAndSkipsOutsideDisks) {
  const auto mesh = grid_mesh(4, 4, 1.0, 1.0);
  CouplingParams p;
  p.phi_min = 0.3;
  Coupler c(mesh, p);
  std::vector<BodySpec> b(40, disk_body(0.26, 0.24, 0.03));
  b.push_back(disk_body(1.5, 0.5, 0.03));  // outside the mesh
  Engine e = engine_of(b);
  const auto st = c.update(some_flow(mesh), e.bodies, e.disks);
  EXPECT_EQ(st.outside, 1);
  EXPECT_GT(st.clamped, 0);
  auto phi = host(c.porosity);
  int at_min = 0;
  for (size_t n = 0; n < phi.extent(0); ++n) {
    EXPECT_GE(phi(n), 0.3);
    at_min += phi(n) == 0.3;
  }
  EXPECT_EQ(at_min, st.clamped);
  auto f = host(e.disks.force);
  EXPECT_EQ(f(40, 0), 0.0);
  EXPECT_EQ(f(40, 1), 0.0);
}

// Hand values: A) d = 2 mm, rho = 1000, eta = 1e-3, phi = 0.8, w = (0.05, 0): Re = 80,
// C = (0.63 + 4.8/8.94427)^2 = 1.361087, g = 0.8^-1.8 = 1.494301,
// f = g (1/2) rho C d |w| w = 5.084683e-3 N/m. B) d = 1 mm, eta = 1e-2, phi = 0.6,
// w = (0.003, -0.004): Re = 0.3, C = 88.23899, g = 2.508001, |f| = 2.766297e-3 along w.
TEST(CouplingDrag, HandValuesAtTwoReynoldsNumbers) {
  double f[2];
  drag_force(1000, 1e-3, 2e-3, 0.8, 0.05, 0.0, f);
  EXPECT_NEAR(f[0], 5.084683254612759e-3, 1e-13 * 5.08e-3);
  EXPECT_EQ(f[1], 0.0);
  drag_force(1000, 1e-2, 1e-3, 0.6, 0.003, -0.004, f);
  EXPECT_NEAR(f[0], 1.6597761708438488e-3, 1e-13 * 1.66e-3);
  EXPECT_NEAR(f[1], -2.213034894458465e-3, 1e-13 * 2.21e-3);
}

TEST(CouplingDrag, Limits) {
  double f[2];
  drag_force(1000, 1e-3, 1e-3, 0.7, 0.0, 0.0, f);  // at rest: no force, no NaN
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
  // Re -> 0: C|w| -> 23.04 eta/(d rho phi), f -> 11.52 eta phi^-2.8 w (linear, Stokes-like).
  const double w = 1e-12;
  drag_force(1000, 1e-3, 1e-3, 0.7, 0.0, w, f);
  EXPECT_NEAR(f[1] / w, 11.52e-3 * std::pow(0.7, -2.8), 1e-4 * 0.03);
  // Re -> infinity: C -> 0.63^2 (Re = 1e12 here: 4.8/sqrt(Re) = 4.8e-6).
  const double big = 1e3;
  drag_force(1000, 1e-9, 1.0, 1.0, big, 0.0, f);
  EXPECT_NEAR(f[0] / (0.5 * 1000 * big * big), 0.63 * 0.63, 1e-5);
}

TEST(CouplingForces, PressureGradientOfALinearField) {
  const auto mesh = grid_mesh(6, 6, 1.0, 1.0);
  Coupler c(mesh, CouplingParams{});
  Engine e = engine_of(scattered(10, 0.01, 0.05, 0.95));
  auto sol = nodal_solution(mesh, [](double x, double y, double* s) {
    s[0] = s[1] = 0;
    s[2] = 4 * x - 7 * y;
  });
  c.update(sol, e.bodies, e.disks);
  auto pf = host(c.pressure_force);
  auto r = host(e.disks.radius);
  for (int i = 0; i < e.disks.n; ++i) {
    const double v = M_PI * r(i) * r(i);
    EXPECT_NEAR(pf(i, 0), -4 * v, 1e-12 * v);
    EXPECT_NEAR(pf(i, 1), 7 * v, 1e-12 * v);
  }
}

TEST(CouplingForces, ReactionBalancesDiskForces) {
  const auto mesh = grid_mesh(12, 9, 1.2, 0.9);
  for (auto form : {fluid::PressureForm::Total, fluid::PressureForm::Phase}) {
    CouplingParams p;
    p.pressure_form = form;
    p.implicit_drag = false;  // the whole reaction through the source
    Coupler c(mesh, p);
    Engine e = engine_of(scattered(200, 0.003, 0.01, 0.89));
    c.update(some_flow(mesh), e.bodies, e.disks);
    auto f = host(e.disks.force);
    auto drag = host(c.drag);
    auto s = host(c.source);
    auto a = host(c.mesh().node_area);
    double fd[2] = {0, 0}, fn[2] = {0, 0}, scale = 0;
    for (int i = 0; i < e.disks.n; ++i)
      for (int k = 0; k < 2; ++k) {
        fd[k] += form == fluid::PressureForm::Total ? f(i, k) : drag(i, k);
        scale += std::fabs(f(i, k));
      }
    for (size_t n = 0; n < a.extent(0); ++n)
      for (int k = 0; k < 2; ++k) fn[k] += s(n, k) * a(n);
    std::printf("reaction (%s): sum f_i (%.6e, %.6e), sum s_n A_n + sum f_i (%.1e, %.1e)\n",
                form == fluid::PressureForm::Total ? "total" : "phase", fd[0], fd[1], fn[0] + fd[0],
                fn[1] + fd[1]);
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(fn[k], -fd[k], 1e-14 * scale) << k;
  }
}

// Semi-implicit drag: the source keeps only the pressure share, and the nodal drag
// coefficient and k-weighted grain velocity carry the disks' totals exactly:
// sum_n A_n K_n = sum_i k_i and sum_n A_n K_n U_n = sum_i k_i u_i.
TEST(CouplingForces, ImplicitDragCarriesTheDiskCoefficients) {
  const auto mesh = grid_mesh(12, 9, 1.2, 0.9);
  Coupler c(mesh, CouplingParams{});
  ASSERT_TRUE(c.params.implicit_drag);
  Engine e = engine_of(scattered(200, 0.003, 0.01, 0.89));
  // Give the grains a velocity so that U is not trivially zero.
  auto v = Kokkos::create_mirror_view(e.bodies.v);
  for (int k = 0; k < e.bodies.n; ++k) {
    v(k, 0) = 0.01 * std::sin(k);
    v(k, 1) = -0.02 + 0.005 * std::cos(3.0 * k);
    v(k, 2) = 0.3 * std::sin(2.0 * k);
  }
  Kokkos::deep_copy(e.bodies.v, v);
  c.update(some_flow(mesh), e.bodies, e.disks);
  auto K = host(c.drag_K);
  auto U = host(c.drag_U);
  auto k = host(c.disk_drag.k);
  auto u = host(c.disk_drag.u);
  auto pf = host(c.pressure_force);
  auto s = host(c.source);
  auto a = host(c.mesh().node_area);
  double sk = 0, sku[2] = {0, 0}, nk = 0, nku[2] = {0, 0}, sp[2] = {0, 0}, ns[2] = {0, 0};
  for (int i = 0; i < e.disks.n; ++i) {
    sk += k(i);
    for (int d = 0; d < 2; ++d) {
      sku[d] += k(i) * u(i, d);
      sp[d] += pf(i, d);
    }
  }
  for (size_t n = 0; n < a.extent(0); ++n) {
    nk += a(n) * K(n);
    for (int d = 0; d < 2; ++d) {
      nku[d] += a(n) * K(n) * U(n, d);
      ns[d] += a(n) * s(n, d);
    }
  }
  ASSERT_GT(sk, 0.0);
  EXPECT_NEAR(nk, sk, 1e-13 * sk);
  for (int d = 0; d < 2; ++d) {
    EXPECT_NEAR(nku[d], sku[d], 1e-13 * sk * 0.05) << d;
    EXPECT_NEAR(ns[d], -sp[d], 1e-13 * (std::fabs(sp[0]) + std::fabs(sp[1]))) << d;
  }
}

// Between two exchanges the drag follows the grains: the refreshed force of a disk is the
// exchange's with k_i (u_ex - u_now) added, k_i and the fluid held. Checked against the disk
// velocities recomputed on the host from the bodies, and against a fresh exchange at the new
// velocities (the exact drag): the law's tangent lies between k and 2 k (f = k(|w|) w, k
// growing at most like |w|), so refreshing with k removes at least half of what holding the
// exchange's force gets wrong (measured: 0.32 of it is left, at |w| ~ 0.1 m/s, Re ~ 600).
TEST(CouplingForces, RefreshedDragFollowsTheGrainVelocity) {
  const auto mesh = grid_mesh(12, 9, 1.2, 0.9);
  Coupler c(mesh, CouplingParams{});
  Engine e = engine_of(scattered(200, 0.003, 0.01, 0.89));
  const auto flow = some_flow(mesh);
  c.update(flow, e.bodies, e.disks);
  const auto held = snapshot(e.disks.force);  // copies: host() aliases on host spaces
  ASSERT_TRUE(c.refresh(e.bodies, e.disks));
  const auto same = snapshot(e.disks.force);
  for (int i = 0; i < e.disks.n; ++i)
    for (int d = 0; d < 2; ++d) ASSERT_EQ(same(i, d), held(i, d)) << i;  // velocities unchanged
  const auto v0 = snapshot(e.bodies.v);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  for (int k = 0; k < e.bodies.n; ++k) {
    v(k, 0) += 0.002 * std::sin(k);
    v(k, 1) += -0.003 + 0.001 * std::cos(3.0 * k);
    v(k, 2) += 0.2 * std::sin(2.0 * k);
  }
  Kokkos::deep_copy(e.bodies.v, v);
  ASSERT_TRUE(c.refresh(e.bodies, e.disks));
  const auto refreshed = snapshot(e.disks.force);
  const auto k = snapshot(c.disk_drag.k);
  const auto change = centre_velocity_change(e, v0, v);
  double err_refreshed = 0, err_held = 0, scale = 0;
  Coupler fresh(mesh, CouplingParams{});
  fresh.update(flow, e.bodies, e.disks);
  const auto exact = host(e.disks.force);
  for (int i = 0; i < e.disks.n; ++i) {
    double du[2];
    change(i, du);
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(refreshed(i, d), held(i, d) - k(i) * du[d], 1e-12 * (std::fabs(held(i, d)) + k(i) * 0.01)) << i;
      err_refreshed += std::pow(refreshed(i, d) - exact(i, d), 2);
      err_held += std::pow(held(i, d) - exact(i, d), 2);
      scale += std::pow(exact(i, d), 2);
    }
  }
  ASSERT_GT(err_held, 1e-6 * scale);  // the velocities changed the drag
  EXPECT_LT(std::sqrt(err_refreshed), 0.5 * std::sqrt(err_held));
  // Disks that changed (grains removed) are not refreshed from the old exchange.
  Engine fewer = engine_of(scattered(150, 0.003, 0.01, 0.89));
  EXPECT_FALSE(c.refresh(fewer.bodies, fewer.disks));
}

// fluid/grain_pressure: refreshed: between two exchanges a disk's force follows its velocity
// with the pore fluid's response k_i / phi_i^2 (kernels/coupling/forces.hpp refresh_drag),
// phi_i the porosity interpolated at the disk, recomputed here from the nodal porosity and
// the disk's element weights; off, the coefficient is k_i itself, to the bit.
TEST(CouplingForces, RefreshedPoreResponseIsTheDragOverPhiSquared) {
  const auto mesh = grid_mesh(12, 9, 1.2, 0.9);
  CouplingParams p;
  p.pore_response = true;
  Coupler c(mesh, p), off(mesh, CouplingParams{});
  // A dense patch: porosities well below 1, so k / phi^2 and k differ.
  Engine e = engine_of(scattered(1500, 0.006, 0.2, 0.7));
  const auto flow = some_flow(mesh);
  c.update(flow, e.bodies, e.disks);
  const auto held = snapshot(e.disks.force);
  off.update(flow, e.bodies, e.disks);
  const auto k = snapshot(c.disk_drag.k), kr = snapshot(c.disk_drag.kr), kr_off = snapshot(off.disk_drag.kr);
  const auto phi_n = host(c.porosity);
  const auto elem = host(c.location.elem);
  const auto w = host(c.location.weight);
  const auto tri = host(c.mesh().tri);
  const auto v0 = snapshot(e.bodies.v);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  for (int b = 0; b < e.bodies.n; ++b) {
    v(b, 0) += 0.002 * std::sin(b);
    v(b, 1) += -0.003;
    v(b, 2) += 0.1 * std::cos(b);
  }
  Kokkos::deep_copy(e.bodies.v, v);
  ASSERT_TRUE(c.refresh(e.bodies, e.disks));
  const auto refreshed = snapshot(e.disks.force);
  const auto change = centre_velocity_change(e, v0, v);
  double lowest = 1;
  int inside = 0;
  for (int i = 0; i < e.disks.n; ++i) {
    ASSERT_EQ(kr_off(i), k(i)) << i;
    if (elem(i) < 0) continue;
    ++inside;
    double phi = 0;
    for (int a = 0; a < 3; ++a) phi += w(i, a) * phi_n(tri(elem(i), a));
    lowest = std::min(lowest, phi);
    ASSERT_NEAR(kr(i), k(i) / (phi * phi), 1e-12 * kr(i)) << i;
    double du[2];
    change(i, du);
    for (int d = 0; d < 2; ++d)
      EXPECT_NEAR(refreshed(i, d), held(i, d) - kr(i) * du[d], 1e-12 * (std::fabs(held(i, d)) + kr(i) * 0.01)) << i;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_LT(lowest, 0.8);  // the patch is dense enough for the factor to matter
}

// Determinism: the printed hash of every output must not change with the thread count
// (compared across runs by tests/coupling/threads.cmake); in-process, the gathers agree
// with a sequential host sum in the same order.
TEST(CouplingDeterminism, HashOfAllOutputs) {
  const auto mesh = grid_mesh(24, 24, 1.0, 1.0);
  Coupler c(mesh, CouplingParams{});
  Engine e = engine_of(scattered(3000, 0.003, 0.0, 1.0));
  c.update(some_flow(mesh), e.bodies, e.disks);
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](double v) {
    unsigned char b[8];
    std::memcpy(b, &v, 8);
    for (unsigned char x : b) h = (h ^ x) * 1099511628211ULL;
  };
  auto phi = host(c.porosity);
  auto s = host(c.source);
  auto f = host(e.disks.force);
  for (size_t n = 0; n < phi.extent(0); ++n) mix(phi(n)), mix(s(n, 0)), mix(s(n, 1));
  for (int i = 0; i < e.disks.n; ++i) mix(f(i, 0)), mix(f(i, 1));
  std::printf("coupling_hash %016llx\n", (unsigned long long)h);
  // Sequential reference of the porosity: node -> its elements ascending -> their disks
  // ascending, from the located disks.
  auto elem = host(c.location.elem);
  auto w = host(c.location.weight);
  auto r = host(e.disks.radius);
  auto na = host(c.mesh().node_area);
  std::vector<double> solid(mesh.num_nodes(), 0.0);
  std::vector<std::vector<int>> in_elem(mesh.num_triangles());
  for (int i = 0; i < e.disks.n; ++i)
    if (elem(i) >= 0) in_elem[elem(i)].push_back(i);
  for (long long t = 0; t < mesh.num_triangles(); ++t)
    for (int i : in_elem[t])
      for (int k = 0; k < 3; ++k) solid[mesh.tri[3 * t + k]] += w(i, k) * M_PI * r(i) * r(i);
  for (long long n = 0; n < mesh.num_nodes(); ++n)
    EXPECT_NEAR(phi(n), std::max(0.2, 1 - solid[n] / na(n)), 1e-14) << n;
}
