// Fluid-only cases: Poiseuille, Kovasznay, lid-driven cavity, Schafer-Turek cylinder,
// fluid at rest in a non-uniform porosity field.
#include "scenes/fluid_case.hpp"

#include <Teuchos_Time.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/comm.hpp"
#include "core/sections.hpp"
#include "fluid/fluid_output.hpp"
#include "kernels/fluid/p1.hpp"
#include "scenes/scenes.hpp"

namespace talus::fluid {

namespace {

// Ghia, Ghia & Shin (1982), Tables I and II.
const double kGhiaY[17] = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000,
                           0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547, 0.0};
const double kGhiaU100[17] = {1,        0.84123,  0.78871,  0.73722,  0.68717,  0.23151,
                              0.00332,  -0.13641, -0.20581, -0.21090, -0.15662, -0.10150,
                              -0.06434, -0.04775, -0.04192, -0.03717, 0};
const double kGhiaU1000[17] = {1,        0.65928,  0.57492,  0.51117,  0.46604,  0.33304,
                               0.18719,  0.05702,  -0.06080, -0.10648, -0.27805, -0.38289,
                               -0.29730, -0.22220, -0.20196, -0.18109, 0};
const double kGhiaX[17] = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5000,
                           0.2344, 0.2266, 0.1563, 0.0938, 0.0781, 0.0703, 0.0625, 0.0};
const double kGhiaV100[17] = {0,        -0.05906, -0.07391, -0.08864, -0.10313, -0.16914,
                              -0.22445, -0.24533, 0.05454,  0.17527,  0.17507,  0.16077,
                              0.12317,  0.10890,  0.10091,  0.09233,  0};
const double kGhiaV1000[17] = {0,        -0.21388, -0.27669, -0.33714, -0.39188, -0.51550,
                               -0.42665, -0.31966, 0.02526,  0.32235,  0.33075,  0.37095,
                               0.32627,  0.30353,  0.29012,  0.27485,  0};

// Dunavant degree-5 rule: barycentric points and weights (sum 1).
const double kQ7[7][4] = {
    {1.0 / 3, 1.0 / 3, 1.0 / 3, 0.225},
    {0.059715871789770, 0.470142064105115, 0.470142064105115, 0.132394152788506},
    {0.470142064105115, 0.059715871789770, 0.470142064105115, 0.132394152788506},
    {0.470142064105115, 0.470142064105115, 0.059715871789770, 0.132394152788506},
    {0.797426985353087, 0.101286507323456, 0.101286507323456, 0.125939180544827},
    {0.101286507323456, 0.797426985353087, 0.101286507323456, 0.125939180544827},
    {0.101286507323456, 0.101286507323456, 0.797426985353087, 0.125939180544827}};

}  // namespace

GhiaErrors ghia_errors(const FluidSolver& s, int re) {
  const double* uref = re == 1000 ? kGhiaU1000 : kGhiaU100;
  const double* vref = re == 1000 ? kGhiaV1000 : kGhiaV100;
  std::vector<double> pts;
  for (int k = 0; k < 17; ++k) {
    pts.push_back(0.5);
    pts.push_back(std::min(1.0, std::max(0.0, kGhiaY[k])));
  }
  for (int k = 0; k < 17; ++k) {
    pts.push_back(std::min(1.0, std::max(0.0, kGhiaX[k])));
    pts.push_back(0.5);
  }
  auto pv = s.sample(pts);
  GhiaErrors e;
  for (int k = 0; k < 17; ++k) {
    e.u = std::max(e.u, std::abs(pv.u[2 * k] - uref[k]));
    e.v = std::max(e.v, std::abs(pv.u[2 * (17 + k) + 1] - vref[k]));
  }
  return e;
}

KovasznayErrors kovasznay_errors(const FluidSolver& s, double re) {
  const auto sol = s.gather_solution();
  const Mesh& m = s.mesh();
  double area = 0, pmean_h = 0, pmean_ex = 0;
  double eu = 0, eh1 = 0, ep = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (long long t = 0; t < m.num_triangles(); ++t) {
      const long long* n = &m.tri[3 * t];
      const double xs[3][2] = {{m.x[2 * n[0]], m.x[2 * n[0] + 1]},
                               {m.x[2 * n[1]], m.x[2 * n[1] + 1]},
                               {m.x[2 * n[2]], m.x[2 * n[2] + 1]}};
      double b[3][2], G[2][2] = {{0, 0}, {0, 0}};
      const double A = 0.5 * std::abs(p1_gradients(xs, b));
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) G[i][j] += sol[kDofs * n[a] + i] * b[a][j];
      for (const auto& q : kQ7) {
        double x = 0, y = 0, u[2] = {0, 0}, p = 0;
        for (int a = 0; a < 3; ++a) {
          x += q[a] * xs[a][0];
          y += q[a] * xs[a][1];
          u[0] += q[a] * sol[kDofs * n[a]];
          u[1] += q[a] * sol[kDofs * n[a] + 1];
          p += q[a] * sol[kDofs * n[a] + 2];
        }
        double ex[3];
        kovasznay_exact(re, x, y, ex);
        const double w = q[3] * A;
        if (pass == 0) {
          area += w;
          pmean_h += w * p;
          pmean_ex += w * ex[2];
          continue;
        }
        // Exact gradient by central differences (smooth, step 1e-6).
        const double hstep = 1e-6;
        double exx[3], exm[3], eyp[3], eym[3];
        kovasznay_exact(re, x + hstep, y, exx);
        kovasznay_exact(re, x - hstep, y, exm);
        kovasznay_exact(re, x, y + hstep, eyp);
        kovasznay_exact(re, x, y - hstep, eym);
        for (int i = 0; i < 2; ++i) {
          eu += w * (u[i] - ex[i]) * (u[i] - ex[i]);
          const double gx = (exx[i] - exm[i]) / (2 * hstep), gy = (eyp[i] - eym[i]) / (2 * hstep);
          eh1 += w * ((G[i][0] - gx) * (G[i][0] - gx) + (G[i][1] - gy) * (G[i][1] - gy));
        }
        const double dp = (p - pmean_h) - (ex[2] - pmean_ex);
        ep += w * dp * dp;
      }
    }
    if (pass == 0) {
      pmean_h /= area;
      pmean_ex /= area;
    }
  }
  return {std::sqrt(eu), std::sqrt(eh1), std::sqrt(ep)};
}

CylinderCoefficients cylinder_coefficients(const FluidSolver& s, double u_mean, double diameter,
                                           const double center[2], double radius) {
  double F[2];
  s.boundary_force("cylinder", F);
  const double rho = s.config().density;
  const double scale = 2.0 / (rho * u_mean * u_mean * diameter);
  auto pv = s.sample({center[0] - radius, center[1], center[0] + radius, center[1]});
  return {scale * F[0], scale * F[1], pv.p[0] - pv.p[1]};
}

RestErrors rest_errors(const FluidSolver& s) {
  const auto sol = s.gather_solution();
  const Mesh& m = s.mesh();
  const auto& c = s.config();
  RestErrors e;
  const double p0 = sol[2], x0 = m.x[0], y0 = m.x[1];
  for (long long n = 0; n < m.num_nodes(); ++n) {
    const double vx = sol[kDofs * n], vy = sol[kDofs * n + 1];
    e.max_velocity = std::max(e.max_velocity, std::hypot(vx, vy));
    const double ph =
        p0 + c.density * (c.gravity[0] * (m.x[2 * n] - x0) + c.gravity[1] * (m.x[2 * n + 1] - y0));
    e.max_pressure_error = std::max(e.max_pressure_error, std::abs(sol[kDofs * n + 2] - ph));
  }
  return e;
}

namespace {

// A fluid-only case reads the fluid section alone.
[[maybe_unused]] const bool unread =
    register_unread_sections("fluid", {"physics", "nscd", "column", "scene/bodies", "scene/walls"});

void log_line(Output* out, int rank, const std::string& line) {
  if (out)
    out->log(line);
  else if (rank == 0)
    std::printf("%s\n", line.c_str());
}

std::string stats_line(const char* what, double t, const NonlinearStats& st) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "fluid %s t=%.6g: %d %s iterations, %d linear iterations, |R| %.3e -> %.3e%s", what,
                t, st.iterations, "nonlinear", st.linear_iterations, st.residual0, st.residual,
                st.converged ? "" : " (NOT CONVERGED)");
  return buf;
}

}  // namespace

void run_case(const FluidConfig& cfg, Output* out, MPI_Comm comm) {
  Teuchos::Time wall("fluid case", true);
  FluidSolver s(cfg, comm);
  const int rank = s.rank();
  if (cfg.porosity_base != 1.0 || cfg.porosity_amplitude != 0.0) {
    const double pi = 3.14159265358979323846;
    const double b = cfg.porosity_base, a = cfg.porosity_amplitude, l = cfg.porosity_wavelength;
    s.set_porosity([=](double x, double y) {
      return b + a * std::sin(2 * pi * x / l) * std::cos(2 * pi * y / l);
    });
  }
  {
    std::ostringstream msg;
    msg << "fluid: case " << cfg.case_name << ", " << s.mesh().num_nodes() << " nodes, "
        << s.mesh().num_triangles() << " triangles, solver " << cfg.solver;
    log_line(out, rank, msg.str());
  }
  std::unique_ptr<SnapshotWriter> writer;
  if (out) {
    writer.reset(new SnapshotWriter(*out));
    if (!cfg.steady) writer->write(s, 0.0);  // steady: the converged state only
  }
  long long nl_its = 0, lin_its = 0, steps = 0;
  bool converged = true;
  double assembly_s = 0, solve_s = 0;
  long long elements = 0;
  auto account = [&](const NonlinearStats& st) {
    nl_its += st.iterations;
    lin_its += st.linear_iterations;
    converged = converged && st.converged;
    assembly_s += st.assembly_seconds;
    solve_s += st.solve_seconds;
    elements += st.elements_assembled;
  };
  if (cfg.steady) {
    auto st = s.solve_steady();
    account(st);
    log_line(out, rank, stats_line("steady", 0.0, st));
    if (writer) writer->write(s, 0.0);
  } else {
    const int nsteps = std::max(1, static_cast<int>(std::ceil(cfg.end_time / cfg.dt - 1e-9)));
    for (int k = 1; k <= nsteps; ++k) {
      auto st = s.step(cfg.dt);
      account(st);
      ++steps;
      log_line(out, rank, stats_line("step", s.time(), st));
      if (writer && ((cfg.output_every > 0 && k % cfg.output_every == 0) || k == nsteps))
        writer->write(s, s.time());
    }
  }
  if (!out) return;
  Summary& sum = out->summary();
  sum.set("fluid.case", cfg.case_name);
  sum.set("fluid.nodes", static_cast<double>(s.mesh().num_nodes()));
  sum.set("fluid.triangles", static_cast<double>(s.mesh().num_triangles()));
  sum.set("fluid.steps", static_cast<double>(steps));
  sum.set("fluid.nonlinear_iterations", static_cast<double>(nl_its));
  sum.set("fluid.linear_iterations", static_cast<double>(lin_its));
  sum.set("fluid.converged", converged ? 1.0 : 0.0);
  sum.set("fluid.assembly_seconds", assembly_s);
  sum.set("fluid.solve_seconds", solve_s);
  if (const auto* d = s.direct_stats()) {
    sum.set("fluid.klu_matrix_nonzeros", double(d->matrix_nonzeros));
    sum.set("fluid.klu_lu_nonzeros", double(d->lu_nonzeros));
  }
  if (assembly_s > 0) sum.set("fluid.assembly_elements_per_second", elements / assembly_s);
  const double re = cfg.density / cfg.viscosity;
  if (cfg.case_name == "cavity") {
    const int ire = static_cast<int>(std::lround(re));
    if (ire == 100 || ire == 1000) {
      auto e = ghia_errors(s, ire);
      sum.set("fluid.ghia.re", ire);
      sum.set("fluid.ghia.u_error", e.u);
      sum.set("fluid.ghia.v_error", e.v);
      char buf[128];
      std::snprintf(buf, sizeof buf, "fluid: cavity Re %d, Ghia max error u %.4f v %.4f", ire, e.u,
                    e.v);
      log_line(out, rank, buf);
    }
  } else if (cfg.case_name == "kovasznay") {
    auto e = kovasznay_errors(s, re);
    sum.set("fluid.kovasznay.u_l2", e.u_l2);
    sum.set("fluid.kovasznay.u_h1", e.u_h1);
    sum.set("fluid.kovasznay.p_l2", e.p_l2);
  } else if (cfg.case_name == "cylinder") {
    double um = 0;
    for (const auto& bc : cfg.bcs)
      if (bc.group == "inlet") um = bc.velocity[0];
    auto c = cylinder_coefficients(s, 2.0 * um / 3.0, 2.0 * cfg.mesh.cylinder_radius,
                                   cfg.mesh.cylinder_center, cfg.mesh.cylinder_radius);
    sum.set("fluid.cylinder.cd", c.cd);
    sum.set("fluid.cylinder.cl", c.cl);
    sum.set("fluid.cylinder.dp", c.dp);
    char buf[128];
    std::snprintf(buf, sizeof buf, "fluid: cylinder C_D %.5f C_L %.5f dp %.5f", c.cd, c.cl, c.dp);
    log_line(out, rank, buf);
  } else if (cfg.case_name == "rest") {
    auto e = rest_errors(s);
    sum.set("fluid.rest.max_velocity", e.max_velocity);
    sum.set("fluid.rest.max_pressure_error", e.max_pressure_error);
  } else if (cfg.case_name == "poiseuille") {
    // Pressure-driven channel along x between the "left" and "right" groups.
    double pin = 0, pout = 0;
    for (const auto& bc : cfg.bcs) {
      if (bc.group == "left") pin = bc.pressure;
      if (bc.group == "right") pout = bc.pressure;
    }
    const double L = cfg.mesh.size[0], H = cfg.mesh.size[1], y0 = cfg.mesh.origin[1];
    const double G = (pin - pout) / L, umax = G * H * H / (8 * cfg.viscosity);
    const auto sol = s.gather_solution();
    double err = 0;
    for (long long n = 0; n < s.mesh().num_nodes(); ++n) {
      const double y = s.mesh().x[2 * n + 1] - y0;
      const double ue = G * y * (H - y) / (2 * cfg.viscosity);
      err = std::max({err, std::abs(sol[kDofs * n] - ue), std::abs(sol[kDofs * n + 1])});
    }
    sum.set("fluid.poiseuille.u_max", umax);
    sum.set("fluid.poiseuille.max_error", err / umax);
  }
  wall.stop();
  sum.set("fluid.wall_seconds", wall.totalElapsedTime());
}

void run_case(const Deck& deck, Output& out) {
  run_case(config_from_deck(deck), &out, run_comm());
}

}  // namespace talus::fluid
