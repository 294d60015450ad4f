#pragma once
// Time integration of the rigid bodies (Moreau-Jean): free velocity, disk poses,
// position update. Per-disk external forces are summed per body in disk order, so
// the sum does not depend on the thread count.
#include "kernels/types.hpp"

namespace talus {

KOKKOS_INLINE_FUNCTION double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// World position of every disk from its body's pose.
inline void refresh_disks(const Bodies& b, const Disks& d) {
  auto q = b.q;
  auto body = d.body;
  auto off = d.offset, x = d.x;
  Kokkos::parallel_for("Integrate::refresh_disks", range_t(0, d.n), KOKKOS_LAMBDA(int i) {
    int k = body(i);
    double c = Kokkos::Experimental::cos(q(k, 2)), s = Kokkos::Experimental::sin(q(k, 2));
    x(i, 0) = q(k, 0) + c * off(i, 0) - s * off(i, 1);
    x(i, 1) = q(k, 1) + s * off(i, 0) + c * off(i, 1);
  });
}

// Body force and torque from per-disk forces (fluid drag, pressure gradient).
inline void sum_disk_forces(const Bodies& b, const Disks& d) {
  auto q = b.q, force = b.force;
  auto begin = b.disk_begin;
  auto x = d.x;
  auto f = d.force;
  Kokkos::parallel_for("Integrate::sum_disk_forces", range_t(0, b.n), KOKKOS_LAMBDA(int k) {
    double fx = 0, fy = 0, t = 0;
    for (int i = begin(k); i < begin(k + 1); ++i) {
      fx += f(i, 0);
      fy += f(i, 1);
      t += cross(x(i, 0) - q(k, 0), x(i, 1) - q(k, 1), f(i, 0), f(i, 1));
    }
    force(k, 0) = fx;
    force(k, 1) = fy;
    force(k, 2) = t;
  });
}

// v_free = v + dt (g + F/m); omega_free = omega + dt T/I; frozen rotation: omega = 0.
inline void free_velocity(const Bodies& b, double gx, double gy, double dt) {
  auto v = b.v, vf = b.v_free, force = b.force;
  auto im = b.inv_mass, ii = b.inv_inertia;
  auto flags = b.flags;
  Kokkos::parallel_for("Integrate::free_velocity", range_t(0, b.n), KOKKOS_LAMBDA(int k) {
    if (flags(k) & kStatic) {
      vf(k, 0) = vf(k, 1) = vf(k, 2) = 0.0;
      return;
    }
    vf(k, 0) = v(k, 0) + dt * (gx + im(k) * force(k, 0));
    vf(k, 1) = v(k, 1) + dt * (gy + im(k) * force(k, 1));
    vf(k, 2) = (flags(k) & kRotationFrozen) ? 0.0 : v(k, 2) + dt * ii(k) * force(k, 2);
  });
}

// Preparation damping: v+ and omega+ of every body pressed by a contact (R_n > 0) scaled
// by s < 1 after the solve (start, list: the solve's incidence). Both bodies of a pressed
// contact are scaled, so its relative velocity is s times the solved one and still
// satisfies Signorini and Coulomb; grains falling free, or only near others (inside the
// alert distance), are not slowed.
inline void damp_pressed(const Bodies& b, const Contacts& c, const int_v& start, const int_v& list, double s) {
  auto v = b.v;
  auto R = c.impulse;
  Kokkos::parallel_for("Integrate::damp_pressed", range_t(0, b.n), KOKKOS_LAMBDA(int k) {
    bool pressed = false;
    for (int i = start(k); i < start(k + 1); ++i) pressed = pressed || R(list(i), 0) > 0;
    if (!pressed) return;
    for (int j = 0; j < 3; ++j) v(k, j) *= s;
  });
}

// x += dt v+, theta += dt omega+ (the end-of-step velocity of the contact solve).
inline void update_positions(const Bodies& b, double dt) {
  auto q = b.q, v = b.v;
  Kokkos::parallel_for("Integrate::update_positions", range_t(0, b.n), KOKKOS_LAMBDA(int k) {
    q(k, 0) += dt * v(k, 0);
    q(k, 1) += dt * v(k, 1);
    q(k, 2) += dt * v(k, 2);
  });
}

// Fastest point of any body: |v| + |omega| reach (for sub-stepping).
inline double max_point_speed(const Bodies& b, const vec3_v& v) {
  auto reach = b.reach;
  double vmax = 0;
  Kokkos::parallel_reduce(
      "Integrate::max_point_speed", range_t(0, b.n),
      KOKKOS_LAMBDA(int k, double& m) {
        double s = Kokkos::Experimental::sqrt(v(k, 0) * v(k, 0) + v(k, 1) * v(k, 1)) +
                   Kokkos::Experimental::fabs(v(k, 2)) * reach(k);
        if (s > m) m = s;
      },
      Kokkos::Max<double>(vmax));
  return vmax;
}

}  // namespace talus
