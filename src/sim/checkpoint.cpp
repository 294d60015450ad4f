// Checkpoints: the whole engine and run state, so that a restarted run continues bit for
// bit. The bodies, disks and segments go through their field lists (io/state_h5.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <type_traits>

#include "core/deck.hpp"
#include "io/h5.hpp"
#include "io/state_h5.hpp"
#include "sim/engine_state.hpp"
#include "sim/simulation.hpp"

namespace talus {

void save_engine_state(h5::File& f, const Engine& e) {
  f.attr("warm_n", double(e.last_solve.n));
  f.attr("warm_dt", e.last_solve.dt);
  f.attr("r_min", e.r_min);
  h5::write_state(f, e.bodies, e.disks, e.segments);
  f.write_view("warm_key", e.last_solve.key, e.last_solve.n);
  f.write_view("warm_impulse", e.last_solve.impulse, e.last_solve.n);
  if (e.held.n > 0) {  // sleeping bodies' contacts (nscd/sleep_speed)
    f.attr("held_n", double(e.held.n));
    f.write_view("held_key", e.held.key, e.held.n);
    f.write_view("held_force", e.held.force, e.held.n);
  }
  const auto& col = e.colouring();
  f.attr("colour_n", double(col.prev_n_));
  f.attr("colour_fresh", double(col.fresh_colours_));
  f.write_view("colour_key", col.prev_key_, col.prev_n_);
  f.write_view("colour", col.prev_colour_, col.prev_n_);
}

void load_engine_state(h5::File& f, Engine& e) {
  e.r_min = f.attr_num("r_min");
  h5::read_state(f, e.bodies, e.disks, e.segments);
  e.last_solve.n = int(f.attr_num("warm_n"));
  e.last_solve.dt = f.attr_num("warm_dt");
  e.last_solve.key = f.read_view<key_v>("warm_key", "Engine::old_key");
  e.last_solve.impulse = f.read_view<vec2_v>("warm_impulse", "Engine::old_impulse");
  e.held = HeldContacts();
  if (f.exists("held_key")) {
    e.held.n = int(f.attr_num("held_n"));
    e.held.key = f.read_view<key_v>("held_key", "Sleep::held_key");
    e.held.force = f.read_view<vec2_v>("held_force", "Sleep::held_force");
  }
  auto& col = e.colouring();
  col.prev_n_ = 0;  // checkpoints written before incremental colours: colour afresh
  col.prev_fresh_ = false;  // nor the bodies that Colouring::refresh needs
  if (f.exists("colour_key")) {
    col.prev_n_ = int(f.attr_num("colour_n"));
    col.fresh_colours_ = int(f.attr_num("colour_fresh"));
    col.prev_key_ = f.read_view<key_v>("colour_key", "Colouring::prev_key");
    col.prev_colour_ = f.read_view<int_v>("colour", "Colouring::prev_colour");
  }
  e.contacts = Contacts();
  refresh_disks(e.bodies, e.disks);
}

bool has_engine_state(const h5::File& f) { return f.exists("warm_key"); }

struct CheckpointIO {
  static void save(Simulation& s, h5::File& f) {
    const Engine& e = s.engine;
    f.attr("time", s.time);
    f.attr("step", double(s.step));
    f.attr("stage", double(s.stage));
    f.attr("snapshot_index", double(s.snapshot_index_));
    f.attr("next_snapshot", s.next_snapshot_);
    f.attr("next_checkpoint", s.next_checkpoint_);
    f.attr("wall_total", s.wall_total());
    f.write("xdmf", s.xdmf_.data(), {s.xdmf_.size()});  // a dataset: it outgrows an attribute's 64 KiB
    s.for_each_total([&](const char* name, const char*, auto& v, bool) { f.attr(name, double(v)); });
    auto save = [&](const char* name, auto& v) { f.attr(name, double(v)); };
    s.overlap.fields(save);
    s.energy.fields(save);
    f.write("stage_marks", s.stage_marks.data(), {s.stage_marks.size()});
    save_engine_state(f, e);
    const auto& ser = s.out.series();
    std::vector<double> rows;
    for (size_t i = 0; i < ser.rows(); ++i) rows.insert(rows.end(), ser.row_at(i).begin(), ser.row_at(i).end());
    f.write("series", rows.data(), {ser.rows(), ser.names().size()});
    std::string names;
    for (const auto& n : ser.names()) names += (names.empty() ? "" : ",") + n;
    f.write("series_columns", names.data(), {names.size()});
  }

  static void load(Simulation& s, h5::File& f) {
    Engine& e = s.engine;
    s.time = f.attr_num("time");
    s.step = long(f.attr_num("step"));
    s.stage = int(f.attr_num("stage"));
    s.snapshot_index_ = int(f.attr_num("snapshot_index"));
    s.next_snapshot_ = f.attr_num("next_snapshot");
    s.next_checkpoint_ = f.attr_num("next_checkpoint");
    s.for_each_total([&](const char* name, const char*, auto& v, bool optional) {
      if (!optional || f.has_attr(name)) v = static_cast<std::decay_t<decltype(v)>>(f.attr_num(name));
    });
    // Older checkpoints lack the overlap report and the energy balance: the largest overlap
    // since the reference is then the run's, the rest as a fresh run has them.
    s.overlap = OverlapReport{};
    s.overlap.since = s.max_overlap;
    s.energy = EnergyBalance{s.energy.scale};
    auto load = [&](const char* name, auto& v) {
      if (f.has_attr(name)) v = static_cast<std::decay_t<decltype(v)>>(f.attr_num(name));
    };
    s.overlap.fields(load);
    s.energy.fields(load);
    s.wall_before_ = f.has_attr("wall_total") ? f.attr_num("wall_total") : 0;  // older checkpoints: this invocation's only
    auto marks = f.dims("stage_marks");
    s.stage_marks.assign(marks[0], 0.0);
    if (marks[0]) f.read("stage_marks", s.stage_marks.data());
    if (f.exists("xdmf")) {
      s.xdmf_.assign(f.dims("xdmf")[0], '\0');
      if (!s.xdmf_.empty()) f.read("xdmf", s.xdmf_.data());
    } else {  // checkpoints written before held it as an attribute
      hid_t a = H5Aopen(f.id(), "xdmf", H5P_DEFAULT);
      hid_t t = H5Aget_type(a);
      std::string buf(H5Tget_size(t), '\0');
      H5Aread(a, t, buf.data());
      H5Tclose(t);
      H5Aclose(a);
      s.xdmf_ = buf.c_str();
    }
    load_engine_state(f, e);
    load_series(s, f);
  }

  // The series is matched to this version's columns by name: a column the checkpoint lacks
  // (one added since it was written) reads NaN in the rows before the restart. Checkpoints
  // written before the names were stored are taken as they are, or without the energy
  // balance's `ed` column; any other width is refused as bad input.
  static void load_series(Simulation& s, h5::File& f) {
    auto dims = f.dims("series");
    const size_t width = dims.size() > 1 ? dims[1] : 0;
    std::vector<double> rows(dims[0] * width);
    if (!rows.empty()) f.read("series", rows.data());
    auto names = s.base_columns_;
    names.insert(names.end(), s.extra_columns.begin(), s.extra_columns.end());
    std::vector<std::string> stored;
    if (f.exists("series_columns")) {
      std::string text(f.dims("series_columns")[0], '\0');
      if (!text.empty()) f.read("series_columns", text.data());
      std::stringstream in(text);
      for (std::string n; std::getline(in, n, ',');) stored.push_back(n);
    } else if (width == names.size()) {
      stored = names;
    } else if (width + 1 == names.size()) {  // before the energy balance
      stored = names;
      stored.erase(std::find(stored.begin(), stored.end(), "ed"));
    }
    if (dims[0] > 0 && stored.size() != width)
      throw DeckError("--restart: " + s.out.path("checkpoint.h5") + " holds a series of " + std::to_string(width) +
                      " columns where this talus writes " + std::to_string(names.size()) +
                      ": it was written by an older talus (run without --restart to start afresh)");
    std::vector<int> from(names.size(), -1);
    for (size_t j = 0; j < names.size(); ++j) {
      auto it = std::find(stored.begin(), stored.end(), names[j]);
      if (it != stored.end()) from[j] = int(it - stored.begin());
    }
    auto& ser = s.out.series();
    ser = Series();
    if (dims[0] > 0) ser.columns(names);
    for (size_t i = 0; i < dims[0]; ++i) {
      std::vector<double> r(names.size(), std::numeric_limits<double>::quiet_NaN());
      for (size_t j = 0; j < names.size(); ++j)
        if (from[j] >= 0) r[j] = rows[i * width + from[j]];
      ser.row(r);
    }
  }
};

void Simulation::checkpoint() {
  if (!out.writer()) {
    if (on_checkpoint) on_checkpoint(nullptr);  // the other ranks take part in the gathers
    return;
  }
  h5::write_atomic(out.path("checkpoint.h5"), [&](h5::File& f) {
    CheckpointIO::save(*this, f);
    if (on_checkpoint) on_checkpoint(&f);
  });
}

bool Simulation::restore() {
  std::string p = out.path("checkpoint.h5");
  if (!std::filesystem::exists(p)) return false;
  // A checkpoint HDF5 reads but whose content is not a state (wrong shapes, NaN) is bad
  // input (exit 2), not a blow-up of the run it would start.
  auto corrupt = [&](const std::string& why) {
    throw DeckError("--restart: " + p + ": " + why + " (a corrupt checkpoint; run without --restart to start afresh)");
  };
  try {
    h5::File f(p, false);
    CheckpointIO::load(*this, f);
  } catch (const DeckError&) {
    throw;
  } catch (const std::exception& e) {
    corrupt(e.what());
  }
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), engine.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), engine.bodies.v);
  for (size_t k = 0; k < q.extent(0); ++k)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(q(k, c)) || !std::isfinite(v(k, c)))
        corrupt("bodies/" + std::string(std::isfinite(q(k, c)) ? "v" : "q") + " of body " + std::to_string(k) +
                " is not a finite number");
  if (!std::isfinite(time) || time < 0) corrupt("its time is not a finite number >= 0");
  out.log("resumed from " + p + " at t = " + std::to_string(time) + " s, step " + std::to_string(step));
  return true;
}

}  // namespace talus
