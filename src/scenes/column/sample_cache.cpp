// The sample cache (column/reuse_sample): a settled sample is saved under a key of every
// deck value its preparation reads, so dry and immersed runs start from identical columns.
#include <cstdio>
#include <sstream>

#include "io/h5.hpp"
#include "scenes/column/column.hpp"
#include "sim/engine_state.hpp"

namespace talus {

namespace {
// The value a key has while the sample is made: the step and the tolerance of the
// preparation are nscd/dt and nscd/tol unless column/preparation_dt and _tol are set, so
// both spellings of one preparation share a sample (and samples cached before, with the
// preparation keys at 0, keep their names).
double prep_value(const Deck& deck, const std::string& k) {
  for (const char* key : {"dt", "tol"}) {
    const std::string prep = std::string("column/preparation_") + key, collapse = std::string("nscd/") + key;
    if (k == prep) return 0.0;
    if (k == collapse && deck.num(prep) > 0) return deck.num(prep);
  }
  return deck.num(k);
}
}  // namespace

std::string sample_key(const Deck& deck) {
  std::ostringstream os;
  os.precision(17);
  for (const char* k : {"column/width", "column/aspect_ratio", "column/disk_diameter", "column/polydispersity",
                        "column/four_disk_fraction", "column/theta0", "column/theta_spread", "column/settle_ke",
                        "column/settle_max_time", "column/settle_drop", "column/settle_window", "column/floor_length", "column/preparation_friction", "column/preparation_dt", "column/preparation_substep_fraction",
                        "column/preparation_alert", "column/preparation_tol", "physics/density", "physics/friction_grain",
                        "physics/friction_wall", "nscd/dt", "nscd/tol", "nscd/alert", "nscd/substep_fraction"})
    os << prep_value(deck, k) << ";";
  os << deck.text("column/orientation") << ";" << deck.integer("run/seed") << ";" << deck.text("nscd/solver") << ";"
     << deck.integer("nscd/max_iterations") << ";" << deck.array("physics/gravity")[1];
  // Solver options change the trajectory of the preparation, hence the sample.
  os << ";" << deck.text("column/preparation_solver");
  if (deck.text("column/preparation_solver") == "nscd")
    os << ";" << deck.num("nscd/omega") << ";" << deck.num("nscd/active_fraction") << ";" << deck.integer("nscd/check_every")
     << ";" << deck.integer("nscd/max_splits") << ";" << deck.flag("nscd/alternate_order") << ";"
     << deck.flag("nscd/active_set") << ";" << deck.flag("nscd/stagnation_exit") << ";" << deck.flag("nscd/cycle_exit") << ";"
     << deck.flag("nscd/incremental_colours") << ";" << deck.integer("nscd/alternate_after");
  // Older keys stay as they were: the projection enters only when on.
  if (deck.text("column/preparation_solver") == "nscd" && deck.num("nscd/overlap_projection") > 0)
    os << ";proj" << deck.num("nscd/overlap_projection") << ";" << deck.integer("nscd/projection_sweeps");
  if (deck.text("column/preparation_solver") == "nscd" && deck.integer("nscd/plateau_window") > 0)
    os << ";plateau" << deck.integer("nscd/plateau_window");
  if (deck.text("column/preparation_solver") == "nscd" && deck.num("nscd/band_height") > 0)
    os << ";bands" << deck.num("nscd/band_height");
  if (deck.text("column/preparation_solver") == "nscd" && deck.integer("nscd/tail_after") > 0)
    os << ";tail" << deck.integer("nscd/tail_after");
  if (deck.text("column/preparation_solver") == "nscd" && deck.text("nscd/acceleration") != "none")
    os << ";acc" << deck.text("nscd/acceleration");
  // Older keys stay as they were: the preparation's damping enters only when on.
  if (deck.num("column/preparation_damping") > 0) os << ";damping" << deck.num("column/preparation_damping");
  if (deck.num("column/layer_height") > 0)
    os << ";layers" << deck.num("column/layer_height") << ";" << deck.num("column/layer_final_settle") << ";"
       << deck.integer("column/layers_free") << ";carried" << deck.text("column/layer_carry") << deck.num("column/layer_final_tol");  // the forces carried across the rebuilds
  // nscd/fused_sweep is left out: it gives the same result bit for bit.
  // FNV-1a: a stable name for the sample file.
  unsigned long long h = 1469598103934665603ull;
  for (char ch : os.str()) h = (h ^ (unsigned char)ch) * 1099511628211ull;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

void save_sample(const std::string& path, const Engine& e) {
  h5::write_atomic(path, [&](h5::File& f) {
    f.write_view("q", e.bodies.q, e.bodies.n);
    f.write_view("disk_begin", e.bodies.disk_begin, e.bodies.n + 1);
    f.write_view("radius", e.disks.radius, e.disks.n);
    save_engine_state(f, e);  // the settled state itself, for load_sample_state
  });
}

bool load_sample_state(const std::string& path, Engine& e) {
  h5::File f(path, false);
  if (!has_engine_state(f)) return false;
  load_engine_state(f, e);
  return true;
}

std::vector<BodySpec> load_sample(const std::string& path, double density) {
  h5::File f(path, false);
  auto q = f.read_view<vec3_v>("q", "q");
  auto begin = f.read_view<int_v>("disk_begin", "begin");
  auto r = f.read_view<real_v>("radius", "radius");
  auto hq = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), begin);
  auto hr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r);
  std::vector<BodySpec> out;
  for (size_t k = 0; k + 1 < hb.extent(0); ++k) {
    BodySpec b;
    for (int i = hb(k); i < hb(k + 1); ++i) b.radii.push_back(hr(i));
    b.x = hq(k, 0);
    b.y = hq(k, 1);
    b.angle = hq(k, 2);
    b.density = density;
    out.push_back(b);
  }
  return out;
}

}  // namespace talus
