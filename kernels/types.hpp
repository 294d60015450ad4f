#pragma once
// talus types: the execution space and every View the kernels touch.
// The backend comes from Tpetra's default node (OpenMP, Serial or CUDA, whichever
// Trilinos was built with); nothing below names a backend.
#include <type_traits>

#include <Kokkos_Core.hpp>
#include <Tpetra_Details_DefaultTypes.hpp>

namespace talus {

using node_t = Tpetra::Details::DefaultTypes::node_type;  // == Tpetra::Map<>::node_type
using exec_t = node_t::execution_space;
using mem_t = node_t::memory_space;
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

// Body flags (bit field).
enum BodyFlag : int { kFixed = 1, kRotationFrozen = 2 };

// Rigid bodies: grains (clusters of disks). Walls are segments, not bodies.
struct Bodies {
  int n = 0;
  vec3_v q;          // x, y, theta
  vec3_v v;          // vx, vy, omega (end-of-step velocity)
  vec3_v v_free;     // free velocity of the current step
  real_v inv_mass;   // 0 for fixed bodies
  real_v inv_inertia;// 0 for fixed or rotation-frozen bodies
  real_v mass;       // for diagnostics
  real_v inertia;
  real_v reach;      // max distance from centre to a disk edge (convergence norm, bins)
  int_v flags;
  int_v disk_begin;  // disks of body b are [disk_begin(b), disk_begin(b+1))
  vec3_v force;      // external force and torque of the step (fluid, user), summed per body
};

// Disks: the geometry of the bodies.
struct Disks {
  int n = 0;
  int_v body;
  vec2_v offset;   // in the body frame
  real_v radius;
  int_v material;  // material tag (0: grain)
  vec2_v x;        // world position, refreshed from the body pose
  vec2_v force;    // external force per disk (fluid drag, pressure gradient)
};

// Segments: fixed walls and removable gates.
struct Segments {
  int n = 0;
  vec4_v ends;
  int_v material;  // material tag (1: wall)
  int_v active;    // 0 once a gate is removed
  int_v gate;      // 1 if removable
};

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
