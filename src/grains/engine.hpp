#pragma once
// The grain engine: the state and one Moreau-Jean step, reading like the data path:
// free velocity -> detect -> warm start -> colour -> NSCD sweeps -> integrate.
#include <functional>
#include <string>
#include <vector>

#include "kernels/grains/neighbours.hpp"
#include "kernels/grains/nscd.hpp"
#include "kernels/grains/sleep.hpp"
#include "kernels/types.hpp"

namespace talus {

// A body as the scene describes it (host side): a line of disks.
struct BodySpec {
  double x = 0, y = 0, angle = 0;  // centre of mass, radians
  double vx = 0, vy = 0, omega = 0;
  std::vector<double> radii;       // disks along the line, touching
  double density = 1840;
  bool fixed = false, frozen = false;
  int material = 0;
};

struct SegmentSpec {
  double ax, ay, bx, by;
  int material = 1;
  bool gate = false;
};

// The engine's settings: the solver's options (NscdOptions, once) and the step's own.
struct EngineSettings : NscdOptions {
  double gx = 0, gy = -9.81;
  int max_splits = 2;             // an unconverged step is redone as two of dt/2, tol/2
  bool warm_start = true;
  double alert = 0.5;            // fraction of the smallest radius
  double skin = 0.5;             // neighbour-list skin, same unit (0: full detection each sub-step)
  double overlap_projection = 0;  // fraction of the smallest diameter (0: off), kernels/grains/projection.hpp
  int projection_sweeps = 1000;
  double substep_fraction = 0.125;
  int max_substeps = 64;
  double mu_grain = 0.9, mu_wall = 0.3;
  double damping = 0;  // viscous damping of body velocities (1/s): sample preparation only
  double sleep_speed = 0;  // bodies slower than this x sqrt(|g| d_min) for sleep_steps steps sleep (0: off)
  int sleep_steps = 50;

  // The solver before its options (NscdOptions::plain), without splits or projection.
  void legacy() {
    plain();
    max_splits = 0;
    overlap_projection = 0;
  }
};

struct StepStats {
  NscdStats nscd;     // of the last sub-step; iterations summed over sub-steps
  int substeps = 1;   // sub-steps solved and accepted (splits included)
  int total_iterations = 0;  // over every solve, failed attempts included
  int splits = 0;            // solves that failed and were redone as two halves
  int unconverged = 0;       // sub-steps accepted at the cap after the last split
  int cycles = 0;            // solves stopped in a cycle (cycle_exit)
  int plateaus = 0;          // solves stopped on a plateau (plateau_window)
  int projected = 0;         // contacts pushed back to the overlap allowance (overlap_projection)
  double worst_error = 0;    // their largest error (m)
  int most_held = 0;         // the most bodies that held one of them (change >= tol)
  double max_overlap = 0;    // largest overlap measured from the positions at detection (m)
  int slept = 0, woke = 0;   // bodies that fell asleep and woke in this step (sleep_speed)
  int asleep = 0;            // bodies asleep at its end
  int resolves = 0;          // sub-steps solved again with the sleepers they pushed awake
};

class Engine {
 public:
  explicit Engine(const EngineSettings& s);
  void build(const std::vector<BodySpec>& bodies, const std::vector<SegmentSpec>& segments);
  StepStats step(double dt);  // one step, sub-stepped when grains move fast
  void set_rotation_frozen(bool frozen);  // all movable bodies
  void set_segment_active(int k, bool active);
  void set_friction(double mu_grain, double mu_wall);  // grain-grain, grain-wall
  int wake_all();  // every sleeping body awake (kernels/grains/sleep.hpp); returns how many
  // With the overlap projection on: contacts deeper than its allowance at the present
  // positions pushed back to it before any step (a column released from a sample made
  // without it). Returns the contacts that were deeper; before/after: the largest overlap
  // measured from the positions.
  struct Relief {
    int contacts = 0, sweeps = 0;
    double before = 0, after = 0;
  };
  Relief relieve_overlaps(int max_sweeps);
  // The warm-start impulses times f, for a change of gravity g -> f g (buoyancy at the
  // release of an immersed column): a packing at rest under g is at rest under f g with
  // its impulses times f, as Signorini and Coulomb are cones.
  void scale_warm_start(double f);
  // Rebuilds the engine from the bodies with gone[k] == 0, their state kept (grains that
  // left the domain); walls keep their active flags; the warm start starts over.
  void remove_bodies(const std::vector<char>& gone);
  // The bodies and walls as specs, their state kept (a rebuild with other bodies beside
  // them: the column's layered preparation); densities are mass / area.
  std::vector<BodySpec> body_specs() const;
  std::vector<SegmentSpec> segment_specs() const;
  // A warm-start impulse by what it touches, not by contact key: keys are disk indices,
  // which a rebuild with other bodies renumbers (the column's layered preparation carries
  // them across its rebuilds).
  struct CarriedImpulse {
    int body_a = 0, disk_a = 0;  // a body index and a disk within it
    int body_b = 0, disk_b = 0;  // body_b < 0: wall segment disk_b
    double fn = 0, ft = 0;       // the contact's mean force over its step (impulse / dt)
    double y = 0;                // the contact's height (mean of the disk centres, or the disk's)
  };
  std::vector<CarriedImpulse> carried_impulses() const;  // the warm start's
  // The next warm start from these (bodies by their present index, impulses for dt;
  // pairs whose disk order the indices reverse are dropped); the next solve colours afresh.
  void seed_warm_start(const std::vector<CarriedImpulse>& c, double dt);
  Colouring& colouring() { return nscd_.colouring; }  // its last colouring is checkpointed
  const Colouring& colouring() const { return nscd_.colouring; }
  const Nscd& solver() const { return nscd_; }  // its last solve's state (diagnostics, tests)

  Bodies bodies;
  Disks disks;
  Segments segments;
  Materials materials;
  Contacts contacts;
  double r_min = 0;  // smallest disk radius
  EngineSettings settings;
  // If set, called once after the next solve, then cleared: the contact problem as solved
  // (the FCLIB export of run/export_contact_step, io/fclib.hpp).
  std::function<void(const Engine&, double dt)> after_solve;
  // Accumulated wall time of the phases (fenced) and local solves done, for perf/.
  struct Timers {
    double detect = 0, solve = 0, integrate = 0;
    double sweep = 0;            // the NSCD iterations alone
    double contact_updates = 0;  // local solves done, over every sub-step
    int detections = 0;          // full detections (neighbour-list rebuilds or every sub-step)
    long fused_launches = 0, fused_stalls = 0;  // nscd/fused_sweep: launches, and stalled ones
  } timers;

  // The impulses of the last solve, by contact key, for dt: what the next solve is warm
  // started from (part of the checkpoint).
  struct LastSolve {
    key_v key;
    vec2_v impulse;
    int n = 0;
    double dt = 0;
  } last_solve;
  HeldContacts held;  // contacts between two sleeping (or fixed) bodies, out of the solve (part of the checkpoint)

  // The step's parts: public only because nvcc requires a public enclosing function for an
  // extended __host__ __device__ lambda; not part of the interface.
  void substep(double dt, int level, StepStats& st);
  void detect();
  double measured_overlap() const;
  int apply_warm_start(double dt);  // the last solve's impulses of persisting contacts, scaled to dt
  // Sleeping bodies (src/grains/engine_sleep.cpp, kernels/grains/sleep.hpp).
  bool sleep_warm_start(double dt);  // the held contacts' forces in; whether a body woke since the last solve
  int wake_pushed(double dt);        // after a solve: the sleepers woken (the sub-step is then solved again)
  void hold_static_contacts();       // before the warm start is overwritten
  void sleep_at_step_end(StepStats& st);
  double sleep_speed() const;        // m/s

 private:
  Detector detector_;
  NeighbourList neighbours_;
  Nscd nscd_;
  bool seeded_ = false;  // the warm start came from seed_warm_start: colour and list afresh
  vec3_v v_start_;  // velocities at the start of a sub-step, for a split
  int_v sleep_next_;   // scratch of the wake pass
  real_v sleep_prev_;  // each contact's normal impulse before the solve (-1: new)
};

}  // namespace talus
