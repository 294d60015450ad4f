// Diagnostics of a column collapse on a host copy of the state.
#include "sim/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace talus {

Energies energies(const Engine& e) {
  auto H = Kokkos::HostSpace();
  auto q = Kokkos::create_mirror_view_and_copy(H, e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(H, e.bodies.v);
  auto m = Kokkos::create_mirror_view_and_copy(H, e.bodies.mass);
  auto I = Kokkos::create_mirror_view_and_copy(H, e.bodies.inertia);
  auto flags = Kokkos::create_mirror_view_and_copy(H, e.bodies.flags);
  const double gx = e.settings.gx, gy = e.settings.gy;
  Energies en;
  for (int k = 0; k < e.bodies.n; ++k) {
    if (flags(k) & kFixed) continue;
    en.ep -= m(k) * (gx * q(k, 0) + gy * q(k, 1));
    en.ekx += 0.5 * m(k) * v(k, 0) * v(k, 0);
    en.eky += 0.5 * m(k) * v(k, 1) * v(k, 1);
    en.ekr += 0.5 * I(k) * v(k, 2) * v(k, 2);
    en.mass += m(k);
  }
  return en;
}

std::string state_hash(const Engine& e) {
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  unsigned long long h = 1469598103934665603ull;
  auto mix = [&](const double* p, size_t n) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (int k = 0; k < e.bodies.n; ++k)
    for (int c = 0; c < 3; ++c) {
      mix(&q(k, c), 1);
      mix(&v(k, c), 1);
    }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

HostState host_state(const Engine& e) {
  HostState s;
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.x);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.radius);
  auto body = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.disks.body);
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  for (int i = 0; i < e.disks.n; ++i) {
    s.dx.push_back(x(i, 0));
    s.dy.push_back(x(i, 1));
    s.dr.push_back(r(i));
    s.dbody.push_back(body(i));
  }
  for (int k = 0; k < e.bodies.n; ++k) {
    s.bx.push_back(q(k, 0));
    s.by.push_back(q(k, 1));
    s.ang.push_back(q(k, 2));
    s.speed.push_back(std::hypot(v(k, 0), v(k, 1)));
  }
  return s;
}

double front_position(const HostState& s, double w) {
  if (s.bx.empty()) return 0;
  double xmax = *std::max_element(s.bx.begin(), s.bx.end());
  int nb = std::max(1, int(std::ceil(std::max(xmax, 0.0) / w)) + 1);
  std::vector<int> count(nb, 0);
  auto bin_of = [&](double x) { return std::clamp(int(x / w), 0, nb - 1); };
  for (double x : s.bx) count[bin_of(x)]++;
  int front = 0;
  for (int i = nb - 1; i >= 0; --i)
    if (count[i] >= 2 && (i == 0 || count[i - 1] > 0)) {
      front = i;
      break;
    }
  double L = 0;
  for (size_t i = 0; i < s.dx.size(); ++i)
    if (bin_of(s.bx[s.dbody[i]]) <= front) L = std::max(L, s.dx[i] + s.dr[i]);
  return L;
}

double wall_height(const HostState& s, double width) {
  double h = 0;
  for (size_t i = 0; i < s.dx.size(); ++i)
    if (s.dx[i] < width) h = std::max(h, s.dy[i] + s.dr[i]);
  return h;
}

Fabric fabric(const HostState& s, const std::vector<char>& mask, int bins) {
  Fabric f;
  f.histogram.assign(bins, 0.0);
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t k = 0; k < s.ang.size(); ++k) {
    if (!mask.empty() && !mask[k]) continue;
    double c = std::cos(s.ang[k]), sn = std::sin(s.ang[k]);
    sxx += c * c;
    sxy += c * sn;
    syy += sn * sn;
    // Orientation of a line is defined modulo 180 degrees: fold into [-90, 90).
    double deg = std::remainder(s.ang[k] * 180.0 / M_PI, 180.0);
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
  for (size_t i = 0; i < s.dx.size(); ++i) {
    if (s.dx[i] < 0 || s.dx[i] >= x1) continue;
    int b = std::min(bins - 1, int(s.dx[i] / x1 * bins));
    h[b] = std::max(h[b], s.dy[i] + s.dr[i]);
  }
  return h;
}

}  // namespace talus
