#pragma once
// talus types: the execution space and every View the kernels touch.
// The backend comes from Tpetra's default node (OpenMP, Serial or CUDA, whichever
// Trilinos was built with), or, in a build of the grains module on Kokkos alone
// (TALUS_KOKKOS_ONLY, cmake/grains_only/), from Kokkos' default execution space;
// nothing below names a backend.
#include <string>
#include <type_traits>

#include <Kokkos_Core.hpp>
#ifndef TALUS_KOKKOS_ONLY
#include <Tpetra_Details_DefaultTypes.hpp>
#endif

namespace talus {

#ifdef TALUS_KOKKOS_ONLY
using exec_t = Kokkos::DefaultExecutionSpace;
using mem_t = exec_t::memory_space;
#else
using node_t = Tpetra::Details::DefaultTypes::node_type;  // == Tpetra::Map<>::node_type
using exec_t = node_t::execution_space;
using mem_t = node_t::memory_space;
#endif
using device_t = Kokkos::Device<exec_t, mem_t>;
using range_t = Kokkos::RangePolicy<exec_t>;

// Host threads (OpenMP, Serial): small index ranges may run inline on the calling thread.
inline constexpr bool kHostExec = std::is_same<exec_t::memory_space, Kokkos::HostSpace>::value;

using real_v = Kokkos::View<double*, device_t>;     // one scalar per item
using vec2_v = Kokkos::View<double* [2], device_t>; // (x, y) per item
using vec3_v = Kokkos::View<double* [3], device_t>; // (x, y, theta) or (vx, vy, omega)
using vec4_v = Kokkos::View<double* [4], device_t>; // segment end points (ax, ay, bx, by)
using int_v = Kokkos::View<int*, device_t>;
using int2_v = Kokkos::View<int* [2], device_t>;
using key_v = Kokkos::View<long long*, device_t>;   // contact keys, sorted
using mat2_v = Kokkos::View<double* [4], device_t>; // 2x2 row-major (nn, nt, tn, tt)

// The state is described once: Bodies, Disks and Segments each list their fields in
// fields(f, s...), which calls f(field, s.view...) for the same field of every struct given
// (a state and its host copy). Allocation, host copies, the checkpoint (dataset
// "<group>/<name>", io/state_h5.hpp) and the View labels ("<label>::<name>") derive from it.
struct Field {
  const char* name;
  int extra = 0;       // rows beyond n (disk_begin has n + 1)
  bool saved = true;   // false: derived or scratch, recomputed after a load, not checkpointed
};
inline constexpr bool kDerived = false;

// Each state struct exists on the device (Host = false, what the kernels take) and as its
// host copy (Host = true: setup, snapshots, removal).
template <class V, bool Host> using view_of = std::conditional_t<Host, typename V::HostMirror, V>;

// for_each_field(f): f(field, view) for every field of one struct, from S::fields.
template <class S> struct Described {
  template <class F> void for_each_field(F&& f) { S::fields(f, static_cast<S&>(*this)); }
  template <class F> void for_each_field(F&& f) const { S::fields(f, static_cast<const S&>(*this)); }
};

// Body flags (bit field). A sleeping body (nscd/sleep_speed, kernels/grains/sleep.hpp) is
// static like a fixed one until woken; kWoke marks one woken at the end of the last step
// (the next solve colours afresh). Bits from kRestShift count the steps a body has been
// slow, so the checkpoint carries the whole sleep state in `flags`.
enum BodyFlag : int { kFixed = 1, kRotationFrozen = 2, kAsleep = 4, kWoke = 8 };
inline constexpr int kStatic = kFixed | kAsleep;  // not moved by the contact solve
inline constexpr int kRestShift = 8;

// Rigid bodies: grains (clusters of disks). Walls are segments, not bodies.
template <bool Host = false>
struct BodiesOf : Described<BodiesOf<Host>> {
  int n = 0;
  view_of<vec3_v, Host> q;          // x, y, theta
  view_of<vec3_v, Host> v;          // vx, vy, omega (end-of-step velocity)
  view_of<vec3_v, Host> v_free;     // free velocity of the current step
  view_of<real_v, Host> inv_mass;   // 0 for fixed bodies
  view_of<real_v, Host> inv_inertia;  // 0 for fixed or rotation-frozen bodies
  view_of<real_v, Host> mass;       // for diagnostics
  view_of<real_v, Host> inertia;
  view_of<real_v, Host> reach;      // max distance from centre to a disk edge (convergence norm, bins)
  view_of<int_v, Host> flags;
  view_of<int_v, Host> disk_begin;  // disks of body b are [disk_begin(b), disk_begin(b+1))
  view_of<vec3_v, Host> force;      // external force and torque of the step (fluid, user), summed per body

  static constexpr const char* label = "Bodies";
  static constexpr const char* group = "bodies";
  template <class F, class... S> static void fields(F&& f, S&... s) {
    f(Field{"q"}, s.q...);
    f(Field{"v"}, s.v...);
    f(Field{"v_free", 0, kDerived}, s.v_free...);
    f(Field{"inv_mass"}, s.inv_mass...);
    f(Field{"inv_inertia"}, s.inv_inertia...);
    f(Field{"mass"}, s.mass...);
    f(Field{"inertia"}, s.inertia...);
    f(Field{"reach"}, s.reach...);
    f(Field{"flags"}, s.flags...);
    f(Field{"disk_begin", 1}, s.disk_begin...);
    f(Field{"force", 0, kDerived}, s.force...);
  }
};
using Bodies = BodiesOf<>;
using HostBodies = BodiesOf<true>;

// Disks: the geometry of the bodies.
template <bool Host = false>
struct DisksOf : Described<DisksOf<Host>> {
  int n = 0;
  view_of<int_v, Host> body;
  view_of<vec2_v, Host> offset;   // in the body frame
  view_of<real_v, Host> radius;
  view_of<int_v, Host> material;  // material tag (0: grain)
  view_of<vec2_v, Host> x;        // world position, refreshed from the body pose
  view_of<vec2_v, Host> force;    // external force per disk (fluid drag, pressure gradient)

  static constexpr const char* label = "Disks";
  static constexpr const char* group = "disks";
  template <class F, class... S> static void fields(F&& f, S&... s) {
    f(Field{"body"}, s.body...);
    f(Field{"offset"}, s.offset...);
    f(Field{"radius"}, s.radius...);
    f(Field{"material"}, s.material...);
    f(Field{"x", 0, kDerived}, s.x...);
    f(Field{"force"}, s.force...);  // saved: the fluid's drag of the last exchange acts until the next
  }
};
using Disks = DisksOf<>;
using HostDisks = DisksOf<true>;

// Segments: fixed walls and removable gates.
template <bool Host = false>
struct SegmentsOf : Described<SegmentsOf<Host>> {
  int n = 0;
  view_of<vec4_v, Host> ends;
  view_of<int_v, Host> material;  // material tag (1: wall)
  view_of<int_v, Host> active;    // 0 once a gate is removed
  view_of<int_v, Host> gate;      // 1 if removable

  static constexpr const char* label = "Segments";
  static constexpr const char* group = "segments";
  template <class F, class... S> static void fields(F&& f, S&... s) {
    f(Field{"ends"}, s.ends...);
    f(Field{"material"}, s.material...);
    f(Field{"active"}, s.active...);
    f(Field{"gate"}, s.gate...);
  }
};
using Segments = SegmentsOf<>;
using HostSegments = SegmentsOf<true>;

// A state struct's field label, "Bodies::q".
template <class S> std::string field_label(const Field& fl) { return std::string(S::label) + "::" + fl.name; }

// Allocates every field of s (Bodies, Disks, Segments) for n items, zeroed.
template <class S> void allocate(S& s, int n) {
  s.n = n;
  s.for_each_field([&](const Field& fl, auto& v) { v = std::decay_t<decltype(v)>(field_label<S>(fl), n + fl.extra); });
}

// The host copy of a state (the same memory where the device is the host), and back.
template <template <bool> class T> T<true> host_copy(const T<false>& s) {
  T<true> h;
  h.n = s.n;
  T<false>::fields([](const Field&, const auto& v, auto& hv) {
    hv = Kokkos::create_mirror_view(v);
    Kokkos::deep_copy(hv, v);
  }, s, h);
  return h;
}
template <template <bool> class T> void copy_to_device(const T<false>& s, const T<true>& h) {
  T<false>::fields([](const Field&, const auto& v, const auto& hv) { Kokkos::deep_copy(v, hv); }, s, h);
}

// Contacts between a disk (side b) and another disk or a segment (side a).
// Normal points from a to b; U_n > 0 separates. Keys: a_disk * stride + b_disk,
// segments numbered after the disks, so rows are sorted and warm start is a search.
struct Contacts {
  int n = 0;
  int capacity = 0;
  key_v key;
  int2_v body;      // (body a or -1 for a segment, body b)
  vec2_v normal;
  vec2_v arm_a;     // contact point minus centre of body a (unused for segments)
  vec2_v arm_b;
  real_v gap;
  real_v mu;
  mat2_v delassus;  // W = H^T M^-1 H in the (n, t) frame
  vec2_v impulse;   // (R_n, R_t), integrated over the step (N s per unit depth)
  int_v colour;
};

// Friction coefficient for each pair of material tags (symmetric, n_materials^2).
struct Materials {
  int n = 0;
  real_v mu;
};

}  // namespace talus
