#pragma once
// scene/kind: column — the paper's sample generation and collapse (src/scenes/column/):
//   sample.cpp        drawing the grains, the deposit lattice, the box, the grains that
//                     replace the deposit's disks
//   sample_cache.cpp  the cache key of a sample, its save and load
//   stages.cpp        the stage sequence: deposit, settle_frozen, settle_free, collapse
//   layer_contacts.cpp a layered preparation's contact forces carried across its rebuilds
//   measures.cpp      E_k and heights of the packing, front, fabric, profile, the collapse's summary
//   removal.cpp       grains leaving the domain (column/open_end)
//   scene.cpp         run_column: the start (fresh, cached sample, restart) and the deck check
#include <string>
#include <utility>
#include <vector>

#include "core/deck.hpp"
#include "grains/engine.hpp"
#include "sim/diagnostics.hpp"
#include "sim/simulation.hpp"

namespace talus {

class ImmersedFluid;

// --- sample.cpp

struct GrainDraw {
  int disks;
  double diameter;
  double angle;
};

struct Column {
  double L0 = 0, H0_target = 0, d = 0, floor_end = 0, wall_top = 0;
  double mean_length = 0;
  std::vector<GrainDraw> grains;
};

// x of the far end of a column's floor: column/floor_length past the gate, or L0 (2 + 3 a).
double column_floor_end(const Deck& deck);
// The grains of the column (run/seed), enough for the target height at the paper's porosity.
Column draw_column(const Deck& deck);
// column/layer_height: the layers the sample is made in (1: the whole column at once), and
// the first grain of layer k (grains are split in equal counts; k = layers: the end).
int layer_count(const Deck& deck, const Column& c);
size_t layer_begin(const Column& c, int layers, int k);
// Artificial disks (diameter = grain length) of grains [begin, end) on a loose lattice whose
// first row stands on y0.
std::vector<BodySpec> lattice_rows(const Deck& deck, const Column& col, size_t begin, size_t end, double y0);
// The first layer's lattice on the floor; sets col.wall_top, so it comes before box().
std::vector<BodySpec> lattice_of_disks(const Deck& deck, Column& col);
// The box's walls, by segment index.
enum Wall { kFloor = 0, kLeftWall = 1, kGate = 2, kFloorEnd = 3 };
std::vector<SegmentSpec> box(const Column& c);
// The drawn grains at the deposit's disk centres (bodies from `begin` on, the engine's first
// body being grain `offset`), rotation frozen.
std::vector<BodySpec> replace_by_grains(const Deck& deck, const Column& col, std::vector<BodySpec> bodies,
                                        size_t begin, size_t offset = 0);
// Grain k of the column at rest at (x, y, angle), as the engine holds the settled grains.
BodySpec settled_grain(const Deck& deck, const Column& col, size_t k, double x, double y, double angle);

// --- sample_cache.cpp

// A stable name for the sample of these keys (FNV-1a of every key the preparation reads).
std::string sample_key(const Deck& deck);
void save_sample(const std::string& path, const Engine& e);
std::vector<BodySpec> load_sample(const std::string& path, double density);
// The settled state (velocities, warm start, colours) into e, built from the sample's
// bodies: false for a sample made before it was saved (positions only: released from rest).
bool load_sample_state(const std::string& path, Engine& e);

// --- layer_contacts.cpp

// A contact's force by the column's grain indices (a rebuild renumbers the engine's disks).
struct LayerContact {
  long a = 0, b = 0;           // grains; b < 0: a wall, segment disk_b
  int disk_a = 0, disk_b = 0;  // disks within them
  double fn = 0, ft = 0;       // its force (impulse / dt)
  double y = 0, load = 0;      // its height and the movable mass above it then
};
struct ColumnRun;
// The engine's warm start among its first `grains` bodies (settled grains, not a deposit's disks).
std::vector<LayerContact> layer_contacts(const ColumnRun& run, size_t grains);
// The next warm start from these, for the grains in the engine; `by_load`: each force times
// the growth of the movable mass above it since it was taken.
void seed_layer_contacts(ColumnRun& run, const std::vector<LayerContact>& contacts, bool by_load);
// Moves the contacts between grains before `fixed` (held fixed from now on, so their forces
// change no more) from `live` to run.settled_contacts and layers_contacts.h5 (which only grows).
void settle_layer_contacts(ColumnRun& run, std::vector<LayerContact>& live, size_t fixed);
// A restart inside a layer: run.settled_contacts between grains before `fixed`, from the file.
void load_layer_contacts(ColumnRun& run, size_t fixed);
std::string layer_contacts_path(const ColumnRun& run);  // that file, in the run's folder

// --- measures.cpp

// E_k / (M g d): the settling and rest criterion, independent of the scale.
double relative_ke(const Engine& e, double d);
// Mass-weighted mean height of the grain centres along gravity, E_p / (M g).
double mean_height(const Engine& e);

// Front L(t): right edge of the released mass, measured from the left wall (x = 0).
// Robust to isolated grains: bodies are binned by centre in bins one grain length
// wide; the front bin is the rightmost bin holding at least two bodies whose left
// neighbour is not empty; L is the right edge of the disks of bodies up to that bin.
double front_position(const HostState& s, double bin_width);

// Height of the grains next to the left wall: max(y + r) over disks with x < width.
double wall_height(const HostState& s, double width);

struct Fabric {
  double theta_star = 0;  // principal direction, degrees in (-90, 90]
  double anisotropy = 0;  // a = 2 (S1 - S2)
  int count = 0;
  std::vector<double> histogram;  // P(theta) on [-90, 90), normalised to sum 1
};
// Fabric tensor S = <s s^T>, s = (cos theta, sin theta), over bodies with mask != 0.
Fabric fabric(const HostState& s, const std::vector<char>& mask, int bins);

// Deposit profile h(x): max(y + r) of disks in `bins` bins over [0, x1].
std::vector<double> profile(const HostState& s, double x1, int bins);

struct ColumnRun;
// The series' extra columns: front, height, fabric of the moving grains, their count (and
// the fluid's kinetic energy when immersed).
void record_column_series(ColumnRun& run);
// The collapse's summary (column.*, collapse.*, fabric.*, profile.*, the fluid's) from
// the series and the final state; the final front and wall height.
struct Runout {
  double Lf = 0, Hf = 0;
};
Runout summarise_collapse(const ColumnRun& run);

// --- removal.cpp

// Removes the movable grains whose centre is below y_out, with their entries of the
// reference positions.
void remove_fallen(Simulation& sim, double y_out, std::vector<double>& x_ref, std::vector<double>& y_ref);

// --- stages.cpp

// Simulation::stage: the column's stages in order (checkpoints and the series store it).
enum ColumnStage : int { kDeposit = 0, kSettleFrozen = 1, kSettleFree = 2, kCollapse = 3, kStageCount = 4 };

// Simulation::stage_marks: the scalars the stages keep across a restart, by index (the
// checkpoint stores them in this order).
enum StageMark {
  kStageStart = 0,    // start of the current stage
  kRelease = 1,       // release time
  kH0 = 2,            // the released column's height
  kPorosity = 3,      // and porosity
  kWindowStart = 4,   // start of the current settling window (column/settle_window)
  kWindowHeight = 5,  // the mean height then
  kReleaseStep = 6,   // the release's step: the collapse's series rows count from it
  kLayer = 7,         // the layer being made (column/layer_height; 0 in older checkpoints)
  kStageMarks = 8
};

// What the stages of one column run share.
struct ColumnRun {
  ColumnRun(Simulation& s, Column c) : sim(s), col(std::move(c)) {}
  Simulation& sim;
  Column col;
  std::string sample_path;       // the sample cache's file
  EngineSettings collapse_settings;  // the preparation has its own: back at the release
  double collapse_dt = 0;
  std::vector<double> x_release, y_release;  // the released column: "moving" grains moved from it
  // A layered preparation's grains buried under the fixed layer, out of the engine (which
  // holds the grains from parked.size() on); at rest and fixed, they change no more.
  std::vector<BodySpec> parked;
  // Their contacts' forces (and those under the fixed layer) when they were last solved,
  // for the whole column's warm start.
  std::vector<LayerContact> settled_contacts;
  ImmersedFluid* fluid = nullptr;  // an immersed collapse's, owned by its stepper
  double g_star = 0, tau = 0;      // reduced gravity and sqrt(2 H0 / g*), set at the collapse
  // The current stage's start (for its report) and how it ended.
  long steps0 = 0, solves0 = 0, iterations0 = 0;
  double wall0 = 0;
  Simulation::Result result = Simulation::Result::Reached;
};

// A restart inside a layered preparation: the grains parked under its fixed layer, from
// the run's layers_parked.h5.
void load_parked(ColumnRun& run);
// The collapse's stepper, made here only: the immersed one (the fluid from release_step on,
// run.fluid pointing into it), the dry one removing fallen grains (column/open_end), or the
// simulation's plain dry one.
void install_collapse_stepper(ColumnRun& run, long release_step);

// --- scene.cpp

// Where a run starts: a checkpoint (`restart`), the cached sample (column/reuse_sample) at
// the collapse, or a fresh deposit. True when a checkpoint was resumed.
bool start_column(ColumnRun& run, bool restart);
// The preparation's friction, step and solver settings; the collapse's are kept in `run`.
void use_preparation_settings(ColumnRun& run);

}  // namespace talus
