// The column's grains and where they start (see column.hpp): drawn from run/seed, deposited
// as artificial disks of the grains' lengths, then replaced by the grains.
#include <algorithm>
#include <cmath>
#include <random>

#include "scenes/column/column.hpp"

namespace talus {

double column_floor_end(const Deck& deck) {
  const double L0 = deck.num("column/width"), a = deck.num("column/aspect_ratio");
  const double fl = deck.num("column/floor_length");
  return L0 + (fl > 0 ? fl : L0 * (2.0 + 3.0 * a));
}

namespace {

constexpr double kDeg = M_PI / 180.0;

// Uniform double in [0, 1) from the raw 64-bit engine: the same on every platform.
double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

}  // namespace

Column draw_column(const Deck& deck) {
  Column c;
  c.L0 = deck.num("column/width");
  c.H0_target = deck.num("column/aspect_ratio") * c.L0;
  c.d = deck.num("column/disk_diameter");
  std::mt19937_64 rng(deck.integer("run/seed"));
  const double poly = deck.num("column/polydispersity"), f4 = deck.num("column/four_disk_fraction");
  const bool random = deck.text("column/orientation") == "random";
  const double th0 = deck.num("column/theta0"), spread = deck.num("column/theta_spread");
  // Enough grains for the target height at the paper's porosity (0.237).
  const double solid = (1.0 - 0.237) * c.L0 * c.H0_target;
  double area = 0, length = 0;
  while (area < solid) {
    GrainDraw g;
    g.disks = uniform(rng) < f4 ? 4 : 3;
    g.diameter = c.d * (1.0 + poly * uniform(rng));
    double u = uniform(rng);
    g.angle = random ? 2 * M_PI * u : (th0 + spread * (u - 0.5)) * kDeg;
    area += g.disks * M_PI * 0.25 * g.diameter * g.diameter;
    length += g.disks * g.diameter;
    c.grains.push_back(g);
  }
  c.mean_length = length / c.grains.size();
  c.floor_end = column_floor_end(deck);
  return c;
}

// Artificial disks (diameter = grain length) on a loose lattice above the floor.
std::vector<BodySpec> lattice_of_disks(const Deck& deck, Column& col) {
  std::mt19937_64 rng(deck.integer("run/seed") + 7777);
  double lmax = 0;
  for (const auto& g : col.grains) lmax = std::max(lmax, g.disks * g.diameter);
  const double s = 1.05 * lmax;
  const int ncols = std::max(1, int(col.L0 / s));
  const double pitch = col.L0 / ncols;
  std::vector<BodySpec> out;
  for (size_t i = 0; i < col.grains.size(); ++i) {
    BodySpec b;
    const auto& g = col.grains[i];
    b.radii = {0.5 * g.disks * g.diameter};
    int row = int(i) / ncols, cc = int(i) % ncols;
    b.x = (cc + 0.5) * pitch + 0.5 * (pitch - 2 * b.radii[0]) * (uniform(rng) - 0.5);
    b.y = 0.5 * s + row * s;
    b.density = deck.num("physics/density");
    out.push_back(b);
  }
  col.wall_top = out.empty() ? col.L0 : out.back().y + s;
  return out;
}

std::vector<SegmentSpec> box(const Column& c) {
  return {{0.0, 0.0, c.floor_end, 0.0, 1, false},               // floor
          {0.0, 0.0, 0.0, c.wall_top, 1, false},                // left wall
          {c.L0, 0.0, c.L0, c.wall_top, 1, true},               // gate (right wall)
          {c.floor_end, 0.0, c.floor_end, c.wall_top, 1, false}};  // end of the floor
}

std::vector<BodySpec> replace_by_grains(const Deck& deck, const Column& col, const HostState& s) {
  std::vector<BodySpec> out;
  for (size_t k = 0; k < col.grains.size(); ++k) {
    const auto& g = col.grains[k];
    BodySpec b;
    b.radii.assign(g.disks, 0.5 * g.diameter);
    b.x = s.bx[k];
    b.y = s.by[k];
    b.angle = g.angle;
    b.density = deck.num("physics/density");
    b.frozen = true;
    out.push_back(b);
  }
  return out;
}

}  // namespace talus
