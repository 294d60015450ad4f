// Benchmark windows as text (window.hpp).
#include "grains/window.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "grains/engine_keys.hpp"

namespace talus {

namespace {

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// "key value" per nscd setting, through the keys' one list.
struct Writer {
  std::ostringstream& os;
  void num(const char* k, double& v, const char*, double, double) { os << k << " " << exact(v) << "\n"; }
  void integer(const char* k, int& v, const char*, int, int) { os << k << " " << v << "\n"; }
  void flag(const char* k, bool& v, const char*) { os << k << " " << int(v) << "\n"; }
  void text(const char* k, std::string& v, const char*, const std::vector<std::string>&) { os << k << " " << v << "\n"; }
  void choice(const char* k, bool& v, const char* off, const char* on, const char*) {
    os << k << " " << (v ? on : off) << "\n";
  }
};

struct Lines {
  std::istringstream in;
  int line = 0;
  explicit Lines(const std::string& t) : in(t) {}
  std::istringstream next(const std::string& want) {
    std::string s;
    if (!std::getline(in, s)) fail("ends before '" + want + "'");
    ++line;
    std::istringstream ls(s);
    if (!want.empty()) {
      std::string key;
      ls >> key;
      if (key != want) fail("'" + key + "' where '" + want + "' was expected");
    }
    return ls;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("window line " + std::to_string(line + 1) + ": " + what);
  }
};

struct Reader {
  Lines& l;
  template <class T> void get(const char* k, T& v) {
    auto ls = l.next(k);
    if (!(ls >> v)) l.fail(std::string("no value for ") + k);
  }
  void num(const char* k, double& v, const char*, double, double) { get(k, v); }
  void integer(const char* k, int& v, const char*, int, int) { get(k, v); }
  void flag(const char* k, bool& v, const char*) {
    int i = 0;
    get(k, i);
    v = i != 0;
  }
  void text(const char* k, std::string& v, const char*, const std::vector<std::string>&) { get(k, v); }
  void choice(const char* k, bool& v, const char*, const char* on, const char*) {
    std::string s;
    get(k, s);
    v = s == on;
  }
};

}  // namespace

std::string window_text(const Engine& e, double dt) {
  std::ostringstream os;
  EngineSettings s = e.settings;
  os << "talus-window 1\n";
  os << "dt " << exact(dt) << "\n";
  os << "gravity " << exact(s.gx) << " " << exact(s.gy) << "\n";
  os << "friction " << exact(s.mu_grain) << " " << exact(s.mu_wall) << "\n";
  Writer w{os};
  bind_nscd(w, s);
  const auto bodies = e.body_specs();
  os << "bodies " << bodies.size() << "\n";
  for (const auto& b : bodies) {
    os << exact(b.x) << " " << exact(b.y) << " " << exact(b.angle) << " " << exact(b.vx) << " " << exact(b.vy) << " "
       << exact(b.omega) << " " << exact(b.density) << " " << int(b.fixed) << " " << int(b.frozen) << " "
       << b.material << " " << b.radii.size();
    for (double r : b.radii) os << " " << exact(r);
    os << "\n";
  }
  const auto segs = e.segment_specs();
  auto active = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.segments.active);
  os << "segments " << segs.size() << "\n";
  for (size_t k = 0; k < segs.size(); ++k) {
    const auto& g = segs[k];
    os << exact(g.ax) << " " << exact(g.ay) << " " << exact(g.bx) << " " << exact(g.by) << " " << g.material << " "
       << int(g.gate) << " " << int(active(k) != 0) << "\n";
  }
  return os.str();
}

Window parse_window(const std::string& text) {
  Lines l(text);
  Window w;
  {
    auto ls = l.next("talus-window");
    int version = 0;
    if (!(ls >> version) || version != 1) l.fail("not a version 1 window");
  }
  l.next("dt") >> w.dt;
  l.next("gravity") >> w.settings.gx >> w.settings.gy;
  l.next("friction") >> w.settings.mu_grain >> w.settings.mu_wall;
  Reader r{l};
  bind_nscd(r, w.settings);
  size_t n = 0;
  if (!(l.next("bodies") >> n)) l.fail("no body count");
  for (size_t k = 0; k < n; ++k) {
    auto ls = l.next("");
    BodySpec b;
    int fixed = 0, frozen = 0;
    size_t nr = 0;
    if (!(ls >> b.x >> b.y >> b.angle >> b.vx >> b.vy >> b.omega >> b.density >> fixed >> frozen >> b.material >> nr))
      l.fail("a body needs x y angle vx vy omega density fixed frozen material disks radii...");
    b.fixed = fixed, b.frozen = frozen;
    b.radii.resize(nr);
    for (auto& rr : b.radii)
      if (!(ls >> rr)) l.fail("fewer radii than disks");
    w.bodies.push_back(b);
  }
  if (!(l.next("segments") >> n)) l.fail("no segment count");
  for (size_t k = 0; k < n; ++k) {
    auto ls = l.next("");
    SegmentSpec g;
    int gate = 0, on = 1;
    if (!(ls >> g.ax >> g.ay >> g.bx >> g.by >> g.material >> gate >> on)) l.fail("a segment needs ax ay bx by material gate active");
    g.gate = gate;
    w.segments.push_back(g);
    w.active.push_back(on != 0);
  }
  return w;
}

void build_from(Engine& e, const Window& w) {
  e.build(w.bodies, w.segments);
  for (size_t k = 0; k < w.active.size(); ++k)
    if (!w.active[k]) e.set_segment_active(int(k), false);
}

}  // namespace talus
