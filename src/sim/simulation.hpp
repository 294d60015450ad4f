#pragma once
// A running simulation: the engine plus time, series, snapshots, checkpoints,
// progress lines, signals and blow-up checks. Scenes and stages drive it; the scene's
// stepper (sim/stepper.hpp) makes each step.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/deck.hpp"
#include "sim/diagnostics.hpp"
#include "sim/records.hpp"
#include "grains/engine.hpp"
#include "io/output.hpp"
#include "sim/stepper.hpp"

namespace talus::h5 {
class File;
}

namespace talus {

EngineSettings engine_settings(const Deck& deck);

// Raised when the state is no longer finite or grains fly apart: the run stops,
// the last good checkpoint stays as it was.
struct BlowUp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Simulation {
 public:
  enum class Result { Reached, Condition, Interrupted };

  Simulation(const Deck& deck, Output& out);

  // Steps until time >= t_end or until done() (asked every series row) is true.
  Result advance(double t_end, const std::function<bool()>& done = nullptr);

  // The scene's stepper (a DryStepper until a scene sets another); advance() calls its
  // step() once per step.
  void set_stepper(std::unique_ptr<Stepper> s) { stepper_ = std::move(s); }
  Stepper& stepper() { return *stepper_; }
  // The grains' part of every step: one NSCD step of dt (the contact problem exported at
  // run/export_contact_step), time, step and run totals, then BlowUp if the state is unsound.
  void grain_step();

  void start();                       // first series row and snapshot at the current time
  void write_grain_snapshot();        // the grains' HDF5 + XDMF (sim/snapshot.cpp)
  void write_snapshots();             // the grains' and the stepper's (the fluid's)
  void checkpoint();                  // out/checkpoint.h5, atomically
  bool restore();                     // from out/checkpoint.h5; false if none
  void write_series_row();

  // Extra series columns (the column adds front, height, fabric): what the series
  // records, orthogonal to the step, hence the scene's hook.
  std::vector<std::string> extra_columns;
  std::function<std::vector<double>()> extra_values;

  const Deck& deck;
  Output& out;
  Engine engine;
  double dt;
  double time = 0;
  long step = 0;
  int stage = 0;  // index of the current stage (for restart)
  std::string stage_name = "run";
  std::vector<double> stage_marks;  // scalars stages keep across a restart
  long row_phase = 0;  // series rows (and end conditions) at steps row_phase + k run/series_every

  // Run totals for summary.json.
  long total_iterations = 0;
  long total_steps_solved = 0;
  int max_iterations_seen = 0;
  double max_penetration = 0;
  int max_contacts = 0;
  double last_error = 0;
  long total_splits = 0;       // solves redone as two halves
  long unconverged_steps = 0;  // sub-steps accepted at the cap
  long cycles = 0;             // solves stopped in a cycle
  long plateaus = 0;           // solves stopped on a plateau
  long slept = 0, woke = 0;    // bodies fallen asleep and woken (nscd/sleep_speed)
  long resolves = 0;           // sub-steps solved again with the sleepers they woke
  long most_asleep = 0;        // the most bodies asleep at the end of a step
  long projected = 0;          // contacts pushed back by nscd/overlap_projection
  double worst_error = 0;      // their largest error (m)
  long most_held = 0;          // the most bodies whose change held one of them above tol
  double max_overlap = 0;      // largest overlap measured from positions (m)
  OverlapReport overlap;       // the largest since energy_reference(), and where

  // The energy balance (and the overlap report) from here on (a column's release).
  void energy_reference();
  double dissipated(const Energies& e) const;  // E_d, from energies(engine)
  EnergyBalance energy;
  long removed = 0;                      // grains removed from the domain, their mass
  double removed_mass = 0, removed_energy = 0;  // and their E_p + E_k when removed
  // The run totals listed once, for the checkpoint and summary.json: f(checkpoint attribute,
  // summary key or nullptr, member, whether checkpoints older than it lack it).
  template <class F>
  void for_each_total(F&& f) {
    f("total_iterations", "nscd.total_iterations", total_iterations, false);
    f("total_steps_solved", nullptr, total_steps_solved, false);
    f("max_penetration", "nscd.max_penetration", max_penetration, false);
    f("max_contacts", "nscd.max_contacts", max_contacts, false);
    f("max_iterations_seen", "nscd.max_iterations_seen", max_iterations_seen, false);
    f("total_splits", "nscd.splits", total_splits, false);
    f("unconverged_steps", "nscd.unconverged_steps", unconverged_steps, false);
    f("cycles", "nscd.cycles", cycles, true);
    f("plateaus", "nscd.plateaus", plateaus, true);
    f("slept", "nscd.slept", slept, true);
    f("woke", "nscd.woke", woke, true);
    f("resolves", "nscd.sleep_resolves", resolves, true);
    f("most_asleep", "nscd.most_asleep", most_asleep, true);
    f("projected", "nscd.projected_contacts", projected, true);
    f("worst_error", "nscd.worst_unconverged_error", worst_error, false);
    f("most_held", "nscd.unconverged_most_bodies", most_held, true);
    f("max_overlap", "nscd.max_overlap", max_overlap, false);
    f("removed", "removal.grains", removed, true);
    f("removed_mass", "removal.mass", removed_mass, true);
    f("removed_energy", "removal.energy", removed_energy, true);
  }
  double stepping_seconds = 0; // wall time inside advance() in this invocation
  long steps_run = 0;          // steps of this invocation
  // Wall seconds of the whole run: earlier invocations (from the checkpoint) plus this one.
  double wall_total() const;
  StepStats last;

 private:
  void progress(double t_end);
  void check_state();  // BlowUp when the last step is not sound
  void check_energy(double ed);  // BlowUp when E_d < -run/max_energy_gain E_p(0) (series rows)
  std::string describe_grain(int b) const;  // "grain b at (x, y) m, velocity (vx, vy) m/s"
  // The blow-up error: when and where (t, step, stage), what, the last checkpoint, advice.
  BlowUp blow_up(const std::string& what, const char* advice) const;
  OverlapAt deepest_contact() const;  // of the last sub-step
  double max_grain_speed_, max_overlap_, max_energy_gain_;  // its limits (run/), read once
  long export_step_;                      // run/export_contact_step
  long window_step_;                      // run/export_window_step
  std::unique_ptr<Stepper> stepper_ = std::make_unique<DryStepper>();
  // The stepper's part of the checkpoint: Simulation::checkpoint() (src/sim/checkpoint.cpp) calls it.
  std::function<void(h5::File*)> on_checkpoint = [this](h5::File* f) { stepper_->save(f); };
  int snapshot_index_ = 0;
  double next_snapshot_ = 0;
  double next_checkpoint_ = 0;
  double wall_start_;
  double wall_before_ = 0;  // wall_total() of the invocations before this one
  double wall_last_progress_;
  double time_last_progress_ = -1;  // simulated time at the last progress line (-1: none yet)
  std::string xdmf_;
  std::vector<std::string> base_columns_;
  friend struct CheckpointIO;
};

// SIGINT / SIGTERM set this; advance() writes a checkpoint and returns Interrupted.
void install_signal_handlers();
bool interrupted();

}  // namespace talus
