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

int layer_count(const Deck& deck, const Column& c) {
  const double h = deck.num("column/layer_height");
  return h > 0 ? std::max(1, int(std::ceil(c.H0_target / h - 1e-9))) : 1;
}

size_t layer_begin(const Column& c, int layers, int k) { return c.grains.size() * size_t(k) / size_t(layers); }

namespace {
// The lattice's pitch: a disk of the longest grain's length with 5 % to spare.
double lattice_pitch(const Column& col) {
  double lmax = 0;
  for (const auto& g : col.grains) lmax = std::max(lmax, g.disks * g.diameter);
  return 1.05 * lmax;
}
}  // namespace

std::vector<BodySpec> lattice_rows(const Deck& deck, const Column& col, size_t begin, size_t end, double y0) {
  // Each grain's jitter is its own draw of one sequence, whichever layer it is in.
  std::mt19937_64 rng(deck.integer("run/seed") + 7777);
  for (size_t i = 0; i < begin; ++i) rng();
  const double s = lattice_pitch(col);
  const int ncols = std::max(1, int(col.L0 / s));
  const double pitch = col.L0 / ncols;
  std::vector<BodySpec> out;
  for (size_t i = begin; i < end; ++i) {
    BodySpec b;
    const auto& g = col.grains[i];
    b.radii = {0.5 * g.disks * g.diameter};
    const int row = int(i - begin) / ncols, cc = int(i - begin) % ncols;
    b.x = (cc + 0.5) * pitch + 0.5 * (pitch - 2 * b.radii[0]) * (uniform(rng) - 0.5);
    b.y = y0 + 0.5 * s + row * s;
    b.density = deck.num("physics/density");
    out.push_back(b);
  }
  return out;
}

std::vector<BodySpec> lattice_of_disks(const Deck& deck, Column& col) {
  const int layers = layer_count(deck, col);
  const size_t n = col.grains.size();
  const double s = lattice_pitch(col);
  const int ncols = std::max(1, int(col.L0 / s));
  // The walls reach the top of the whole column's lattice; a layered one stands each layer's
  // lattice on the layers settled below, lower, and keeps a row a layer to spare.
  col.wall_top = n == 0 ? col.L0 : 0.5 * s + double((n - 1) / ncols) * s + s;
  if (layers > 1) col.wall_top += layers * s;
  return lattice_rows(deck, col, 0, layer_begin(col, layers, 1), 0.0);
}

std::vector<SegmentSpec> box(const Column& c) {
  return {{0.0, 0.0, c.floor_end, 0.0, 1, false},               // floor
          {0.0, 0.0, 0.0, c.wall_top, 1, false},                // left wall
          {c.L0, 0.0, c.L0, c.wall_top, 1, true},               // gate (right wall)
          {c.floor_end, 0.0, c.floor_end, c.wall_top, 1, false}};  // end of the floor
}

BodySpec settled_grain(const Deck& deck, const Column& col, size_t k, double x, double y, double angle) {
  BodySpec b;
  b.radii.assign(col.grains[k].disks, 0.5 * col.grains[k].diameter);
  b.x = x;
  b.y = y;
  b.angle = angle;
  b.density = deck.num("physics/density");
  return b;
}

std::vector<BodySpec> replace_by_grains(const Deck& deck, const Column& col, std::vector<BodySpec> bodies,
                                        size_t begin, size_t offset) {
  for (size_t k = begin; k < bodies.size(); ++k) {
    BodySpec b = settled_grain(deck, col, offset + k, bodies[k].x, bodies[k].y, col.grains[offset + k].angle);
    b.frozen = true;
    bodies[k] = b;
  }
  return bodies;
}

}  // namespace talus
