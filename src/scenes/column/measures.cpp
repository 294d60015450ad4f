// Measures of a column on a host copy of the state (paper sections III-V): the settling
// and rest criteria, the front, the heights, the fabric, the deposit profile, and the
// collapse's summary from the series and the final state.
#include <algorithm>
#include <cmath>
#include <utility>

#include "coupling/immersed.hpp"
#include "scenes/column/column.hpp"

namespace talus {

// E_k / (M g d): the settling and rest criterion, independent of the scale.
double relative_ke(const Engine& e, double d) {
  auto en = energies(e);
  double g = std::hypot(e.settings.gx, e.settings.gy);
  return en.mass > 0 ? en.ek() / (en.mass * g * d) : 0.0;
}

// Mass-weighted mean height of the grain centres along gravity, E_p / (M g).
double mean_height(const Engine& e) {
  auto en = energies(e);
  double g = std::hypot(e.settings.gx, e.settings.gy);
  return en.mass > 0 ? en.ep / (en.mass * g) : 0.0;
}

double front_position(const HostState& s, double w) {
  if (s.body_x.empty()) return 0;
  double xmax = *std::max_element(s.body_x.begin(), s.body_x.end());
  int nb = std::max(1, int(std::ceil(std::max(xmax, 0.0) / w)) + 1);
  std::vector<int> count(nb, 0);
  auto bin_of = [&](double x) { return std::clamp(int(x / w), 0, nb - 1); };
  for (double x : s.body_x) count[bin_of(x)]++;
  int front = 0;
  for (int i = nb - 1; i >= 0; --i)
    if (count[i] >= 2 && (i == 0 || count[i - 1] > 0)) {
      front = i;
      break;
    }
  double L = 0;
  for (size_t i = 0; i < s.disk_x.size(); ++i)
    if (bin_of(s.body_x[s.disk_body[i]]) <= front) L = std::max(L, s.disk_x[i] + s.disk_r[i]);
  return L;
}

double wall_height(const HostState& s, double width) {
  double h = 0;
  for (size_t i = 0; i < s.disk_x.size(); ++i)
    if (s.disk_x[i] < width) h = std::max(h, s.disk_y[i] + s.disk_r[i]);
  return h;
}

Fabric fabric(const HostState& s, const std::vector<char>& mask, int bins) {
  Fabric f;
  f.histogram.assign(bins, 0.0);
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t k = 0; k < s.body_angle.size(); ++k) {
    if (!mask.empty() && !mask[k]) continue;
    double c = std::cos(s.body_angle[k]), sn = std::sin(s.body_angle[k]);
    sxx += c * c;
    sxy += c * sn;
    syy += sn * sn;
    // Orientation of a line is defined modulo 180 degrees: fold into [-90, 90).
    double deg = std::remainder(s.body_angle[k] * 180.0 / M_PI, 180.0);
    if (deg >= 90) deg -= 180;
    int b = std::clamp(int((deg + 90.0) / 180.0 * bins), 0, bins - 1);
    f.histogram[b] += 1;
    ++f.count;
  }
  if (f.count == 0) return f;
  sxx /= f.count;
  sxy /= f.count;
  syy /= f.count;
  double dev = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);  // (S1 - S2) / 2
  f.anisotropy = 2.0 * (2.0 * dev);  // S1 - S2 = 2 dev
  f.theta_star = 0.5 * std::atan2(2 * sxy, sxx - syy) * 180.0 / M_PI;
  if (f.theta_star <= -90) f.theta_star += 180;
  for (auto& h : f.histogram) h /= f.count;
  return f;
}

std::vector<double> profile(const HostState& s, double x1, int bins) {
  std::vector<double> h(bins, 0.0);
  for (size_t i = 0; i < s.disk_x.size(); ++i) {
    if (s.disk_x[i] < 0 || s.disk_x[i] >= x1) continue;
    int b = std::min(bins - 1, int(s.disk_x[i] / x1 * bins));
    h[b] = std::max(h[b], s.disk_y[i] + s.disk_r[i]);
  }
  return h;
}

void record_column_series(ColumnRun& run) {
  Simulation& sim = run.sim;
  const bool immersed = sim.deck.has("fluid");
  sim.extra_columns = {"front", "height", "theta_star", "anisotropy", "moving"};
  if (immersed) sim.extra_columns.push_back("ekf");
  sim.extra_values = [&run, immersed]() -> std::vector<double> {
    const Simulation& sim = run.sim;
    const bool collapse = sim.stage == kCollapse;
    auto s = host_state(sim.engine);
    std::vector<char> mask(s.body_x.size(), 0);
    int moving = 0;
    if (collapse && run.x_release.size() == s.body_x.size())
      for (size_t k = 0; k < s.body_x.size(); ++k)
        moving += mask[k] = std::hypot(s.body_x[k] - run.x_release[k], s.body_y[k] - run.y_release[k]) > run.col.d;
    auto f = fabric(s, collapse ? mask : std::vector<char>(), 4);
    const double w = run.col.mean_length;
    std::vector<double> row{front_position(s, w), wall_height(s, w), f.theta_star, f.anisotropy, double(moving)};
    if (immersed) row.push_back(run.fluid ? run.fluid->kinetic_energy() : 0.0);
    return row;
  };
}

namespace {

// From the series' collapse rows: t_r, when the front first came within d/2 of its final
// Lf, and U_fr, its mean speed between 30 % and 70 % of the runout.
std::pair<double, double> front_times(const Series& ser, double t_release, double L0, double Lf, double d) {
  const auto& names = ser.names();
  auto col_of = [&](const std::string& n) { return size_t(std::find(names.begin(), names.end(), n) - names.begin()); };
  size_t ct = col_of("time"), cf = col_of("front"), cs = col_of("stage");
  std::vector<double> t, L;
  for (size_t i = 0; i < ser.rows(); ++i)
    if (ser.row_at(i)[cs] == kCollapse) {
      t.push_back(ser.row_at(i)[ct] - t_release);
      L.push_back(ser.row_at(i)[cf]);
    }
  double t_r = t.empty() ? 0 : t.back(), t30 = -1, t70 = -1;
  for (size_t i = 0; i < t.size(); ++i) {
    if (L[i] >= Lf - 0.5 * d) {
      t_r = t[i];
      break;
    }
  }
  for (size_t i = 0; i < t.size(); ++i) {
    double frac = (L[i] - L0) / std::max(Lf - L0, 1e-300);
    if (t30 < 0 && frac >= 0.3) t30 = t[i];
    if (t70 < 0 && frac >= 0.7) t70 = t[i];
  }
  return {t_r, (t30 >= 0 && t70 > t30) ? 0.4 * (Lf - L0) / (t70 - t30) : 0.0};
}

}  // namespace

Runout summarise_collapse(const ColumnRun& run) {
  Simulation& sim = run.sim;
  const Deck& deck = sim.deck;
  const Column& col = run.col;
  const double d = col.d, t_release = sim.stage_marks[kRelease], H0 = sim.stage_marks[kH0];
  const double tau = run.tau, g_star = run.g_star;
  auto& sm = sim.out.summary();
  auto fin = host_state(sim.engine);
  double Lf = front_position(fin, col.mean_length), Hf = wall_height(fin, col.mean_length);
  const auto [t_r, U_fr] = front_times(sim.out.series(), t_release, col.L0, Lf, d);
  auto en = energies(sim.engine);
  std::vector<char> mask(fin.body_x.size(), 0);
  for (size_t k = 0; k < fin.body_x.size() && k < run.x_release.size(); ++k)
    mask[k] = std::hypot(fin.body_x[k] - run.x_release[k], fin.body_y[k] - run.y_release[k]) > d;
  const int bins = deck.integer("column/fabric_bins");
  auto fab = fabric(fin, mask, bins);
  const int pbins = deck.integer("column/profile_bins");
  double x1 = std::max(Lf, col.L0) * 1.1;
  auto prof = profile(fin, x1, pbins);
  std::vector<double> px(pbins);
  for (int i = 0; i < pbins; ++i) px[i] = (i + 0.5) * x1 / pbins;
  sm.set("column.L0", col.L0);
  sm.set("column.H0", H0);
  sm.set("column.aspect_ratio", H0 / col.L0);
  sm.set("column.aspect_ratio_target", deck.num("column/aspect_ratio"));
  sm.set("column.tau", tau);
  sm.set("column.mean_grain_length", col.mean_length);
  sm.set("sample.porosity", sim.stage_marks[kPorosity]);
  sm.set("sample.grains", double(fin.body_x.size() + sim.removed));
  sm.set("collapse.t_release", t_release);
  sm.set("collapse.Lf", Lf);
  sm.set("collapse.runout", (Lf - col.L0) / col.L0);
  sm.set("collapse.Hf", Hf);
  sm.set("collapse.Hf_over_H0", Hf / H0);
  sm.set("collapse.t_r", t_r);
  sm.set("collapse.t_r_over_tau", t_r / tau);
  sm.set("collapse.t_f", sim.time - t_release);
  sm.set("collapse.t_f_over_tau", (sim.time - t_release) / tau);
  sm.set("collapse.stepping_seconds", sim.stepping_seconds - run.wall0);  // this invocation's
  sm.set("collapse.at_rest", run.result == Simulation::Result::Condition ? 1.0 : 0.0);
  sm.set("collapse.U_fr", U_fr);
  sm.set("collapse.Ek_fr", 0.5 * en.mass * U_fr * U_fr);
  sm.set("fabric.theta_star", fab.theta_star);
  sm.set("fabric.anisotropy", fab.anisotropy);
  sm.set("fabric.moving_grains", double(fab.count));
  sm.set("fabric.bins", double(bins));
  sm.set_array("fabric.histogram", fab.histogram);
  sm.set_array("profile.x", px);
  sm.set_array("profile.h", prof);
  if (run.fluid) {
    run.fluid->summarise(sm, sim.stepping_seconds - run.wall0);
    sm.set("column.g_star", g_star);
  }
  return {Lf, Hf};
}

}  // namespace talus
