// A layered preparation's contact forces across its rebuilds (column/layer_height). Each
// rebuild renumbers the disks, so the warm start is carried by grain. When the whole column
// is freed, the layers under the top ones carry its weight for the first time: their
// contacts start from the forces they last held, times the growth of the mass above them
// (a frictionless packing in a box is hydrostatic), not from zero, which the coloured
// Gauss-Seidel would take thousands of iterations to lift through the column's height.
#include <algorithm>
#include <filesystem>

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "scenes/column/column.hpp"

namespace talus {

namespace {

// The mass of the engine's movable bodies whose centre is above a height: what a contact
// there carries.
struct MassAbove {
  std::vector<double> y, above;  // centres in descending order; mass above and at each
  explicit MassAbove(const Engine& e) {
    const auto hb = host_copy(e.bodies);
    std::vector<std::pair<double, double>> b;
    for (int k = 0; k < hb.n; ++k)
      if (hb.inv_mass(k) > 0) b.emplace_back(hb.q(k, 1), hb.mass(k));
    std::sort(b.begin(), b.end(), [](auto& p, auto& q) { return p.first > q.first; });
    double m = 0;
    for (auto& [yk, mk] : b) {
      y.push_back(yk);
      above.push_back(m += mk);
    }
  }
  double operator()(double yc) const {
    // the first centre at or below yc: the bodies before it are above
    const auto it = std::upper_bound(y.begin(), y.end(), yc, [](double v, double e) { return v > e; });
    return it == y.begin() ? 0.0 : above[size_t(it - y.begin()) - 1];
  }
};

}  // namespace

std::string layer_contacts_path(const ColumnRun& run) { return run.sim.out.path("layers_contacts.h5"); }

std::vector<LayerContact> layer_contacts(const ColumnRun& run, size_t grains) {
  const Engine& e = run.sim.engine;
  const MassAbove load(e);
  const long offset = long(run.parked.size());
  std::vector<LayerContact> out;
  for (const Engine::CarriedImpulse& c : e.carried_impulses()) {
    if (size_t(c.body_a) >= grains || (c.body_b >= 0 && size_t(c.body_b) >= grains)) continue;
    LayerContact l;
    l.a = offset + c.body_a;
    l.disk_a = c.disk_a;
    l.b = c.body_b < 0 ? -1 : offset + c.body_b;
    l.disk_b = c.disk_b;
    l.fn = c.fn;
    l.ft = c.ft;
    l.y = c.y;
    l.load = load(c.y);
    out.push_back(l);
  }
  return out;
}

void seed_layer_contacts(ColumnRun& run, const std::vector<LayerContact>& contacts, bool by_load) {
  Engine& e = run.sim.engine;
  const long offset = long(run.parked.size());
  const MassAbove load(e);
  std::vector<Engine::CarriedImpulse> seed;
  for (const LayerContact& l : contacts) {
    if (l.a < offset || (l.b >= 0 && l.b < offset)) continue;
    Engine::CarriedImpulse c;
    c.body_a = int(l.a - offset);
    c.disk_a = l.disk_a;
    c.body_b = l.b < 0 ? -1 : int(l.b - offset);
    c.disk_b = l.disk_b;
    const double f = by_load && l.load > 0 ? load(l.y) / l.load : 1.0;
    c.fn = f * l.fn;
    c.ft = f * l.ft;
    seed.push_back(c);
  }
  e.seed_warm_start(seed, run.sim.dt);
}

void settle_layer_contacts(ColumnRun& run, std::vector<LayerContact>& live, size_t fixed) {
  auto below = [&](const LayerContact& l) { return size_t(std::max(l.a, l.b)) < fixed; };
  for (const LayerContact& l : live)
    if (below(l)) run.settled_contacts.push_back(l);
  live.erase(std::remove_if(live.begin(), live.end(), below), live.end());
  if (!run.sim.out.writer() || run.settled_contacts.empty()) return;
  const auto& s = run.settled_contacts;
  std::vector<long long> ab;
  std::vector<int> disks;
  std::vector<double> f;
  for (const LayerContact& l : s) {
    ab.insert(ab.end(), {l.a, l.b});
    disks.insert(disks.end(), {l.disk_a, l.disk_b});
    f.insert(f.end(), {l.fn, l.ft, l.y, l.load});
  }
  h5::write_atomic(layer_contacts_path(run), [&](h5::File& h) {
    h.write("grains", ab.data(), {s.size(), 2});
    h.write("disks", disks.data(), {s.size(), 2});
    h.write("fn_ft_y_load", f.data(), {s.size(), 4});
  });
}

void load_layer_contacts(ColumnRun& run, size_t fixed) {
  run.settled_contacts.clear();
  if (!std::filesystem::exists(layer_contacts_path(run))) return;  // none settled yet (or an older run)
  h5::File h(layer_contacts_path(run), false);
  const size_t n = h.dims("grains")[0];
  std::vector<long long> ab(2 * n);
  std::vector<int> disks(2 * n);
  std::vector<double> f(4 * n);
  if (n > 0) {
    h.read("grains", ab.data());
    h.read("disks", disks.data());
    h.read("fn_ft_y_load", f.data());
  }
  // The file only grows: a checkpoint takes the contacts settled before its layer.
  for (size_t k = 0; k < n; ++k) {
    LayerContact l{long(ab[2 * k]), long(ab[2 * k + 1]), disks[2 * k], disks[2 * k + 1],
                   f[4 * k], f[4 * k + 1], f[4 * k + 2], f[4 * k + 3]};
    if (size_t(std::max(l.a, l.b)) < fixed) run.settled_contacts.push_back(l);
  }
}

}  // namespace talus
