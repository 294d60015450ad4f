#pragma once
// Sleeping bodies (nscd/sleep_speed): a body at rest is taken out of the contact problem,
// as Box2D, Bullet and Chrono do, but body by body rather than by island, because the
// deposit of a collapse touches the flowing layer until the very end. A sleeper is static
// (like a fixed body: no free velocity, no contact with another static body or a wall, an
// infinite mass for its awake partners), so the pile under the flow costs nothing.
//
// - Falls asleep (end of a step): every point slower than `speed` for `steps` steps in a
//   row, pressed by a contact (a grain at the top of a free flight is slow, not at rest),
//   after a converged solve.
// - Held contacts: a contact between two static bodies leaves the solve with its last
//   force, which warm-starts it when one of them wakes, and is the load it is compared with.
// - Wakes (after a sub-step's solve, which is then solved again with it awake, so an impact
//   reaches as far into the pile as without sleeping):
//   * an awake partner's point faster than 2 `speed` (twice, so that a grain resting on
//     sleepers at the threshold does not wake them every step);
//   * a contact's normal impulse away from the one it had (from the last solve or held) by
//     more than the sleeper's weight over the sub-step and a quarter of it, or a new contact
//     pressing harder than that weight: an impact, a load that grows, or a support that
//     goes (a partner creeping away slower than the speed would leave it hanging);
//   * any change of the contact problem (Engine::wake_all: a gate, friction, gravity).
// Each pass decides from the state, then applies, so no body reads a flag another one is
// changing: the same on any thread count.
#include "kernels/common/scan.hpp"
#include "kernels/common/search.hpp"
#include "kernels/grains/colour.hpp"
#include "kernels/types.hpp"

namespace talus {

// Contacts between two static bodies, out of the solve: key and mean force (impulse / dt).
struct HeldContacts {
  key_v key;
  vec2_v force;
  int n = 0;
};

struct SleepCounts {
  int slept = 0, asleep = 0;
};

KOKKOS_INLINE_FUNCTION double point_speed(const vec3_v& v, const real_v& reach, int k) {
  return Kokkos::Experimental::sqrt(v(k, 0) * v(k, 0) + v(k, 1) * v(k, 1)) +
         Kokkos::Experimental::fabs(v(k, 2)) * reach(k);
}

// The sleeper's mass and inertia back (its rotation stays frozen if it was).
KOKKOS_INLINE_FUNCTION void wake_body(const Bodies& b, int k) {
  b.flags(k) = (b.flags(k) & (kFixed | kRotationFrozen)) | kWoke;
  b.inv_mass(k) = 1.0 / b.mass(k);
  b.inv_inertia(k) = (b.flags(k) & kRotationFrozen) ? 0.0 : 1.0 / b.inertia(k);
}

// After the warm start: each contact's previous normal impulse for dt (-1: new), and the
// contacts the warm start missed seeded from the held ones.
inline void sleep_warm_start(Contacts& c, const key_v& warm_key, int warm_n, const HeldContacts& held, double dt,
                             real_v& prev) {
  if (int(prev.extent(0)) < c.n) prev = real_v("Sleep::previous", c.capacity);
  auto key = c.key;
  auto R = c.impulse;
  auto p = prev;
  auto wk = warm_key;
  auto hk = held.key;
  auto hf = held.force;
  const int n = c.n, wn = warm_n, hn = held.n;
  Kokkos::parallel_for("Sleep::warm_start", range_t(0, n), KOKKOS_LAMBDA(int k) {
    if (wn > 0 && find_previous(wk, wn, key(k), k, n) >= 0) {
      p(k) = R(k, 0);
      return;
    }
    const int h = lower_bound(hk, hn, key(k));
    const bool hit = h < hn && hk(h) == key(k);
    if (hit) {
      R(k, 0) = dt * hf(h, 0);
      R(k, 1) = dt * hf(h, 1);
    }
    p(k) = hit ? R(k, 0) : -1.0;
  });
}

// After a sub-step's solve: sleepers pushed by their awake partners wake. Returns how many.
inline int wake_pushed(const Bodies& b, const Contacts& c, const Incidence& inc, const real_v& prev, double speed,
                       double weight, int_v& next) {
  if (int(next.extent(0)) < b.n) next = int_v("Sleep::next", b.n);
  auto flags = b.flags;
  auto v = b.v;
  auto reach = b.reach, mass = b.mass;
  auto cb = c.body;
  auto R = c.impulse;
  auto st = inc.start, li = inc.list;
  auto p = prev;
  auto nx = next;
  Kokkos::parallel_for("Sleep::decide_wake", range_t(0, b.n), KOKKOS_LAMBDA(int k) {
    nx(k) = 0;
    if (!(flags(k) & kAsleep)) return;
    const double w = mass(k) * weight;
    for (int e = st(k); e < st(k + 1); ++e) {
      const int j = li(e), o = cb(j, 0) == k ? cb(j, 1) : cb(j, 0);
      const bool pushed = p(j) >= 0 ? Kokkos::Experimental::fabs(R(j, 0) - p(j)) > w + 0.25 * p(j) : R(j, 0) > w;
      if (pushed || (o >= 0 && !(flags(o) & kStatic) && point_speed(v, reach, o) > 2 * speed)) {
        nx(k) = 1;
        return;
      }
    }
  });
  int woke = 0;
  Kokkos::parallel_reduce("Sleep::wake", range_t(0, b.n), KOKKOS_LAMBDA(int k, int& n) {
    if (!nx(k)) return;
    wake_body(b, k);
    ++n;
  }, woke);
  return woke;
}

// At the end of a step: the rest counters, and the bodies that fall asleep.
inline SleepCounts fall_asleep(const Bodies& b, const Contacts& c, const Incidence& inc, double speed, int steps,
                               bool converged) {
  auto flags = b.flags;
  auto v = b.v;
  auto reach = b.reach;
  auto R = c.impulse;
  auto st = inc.start, li = inc.list;
  auto im = b.inv_mass, ii = b.inv_inertia;
  const int cap = (1 << (30 - kRestShift)) - 1;
  SleepCounts n;
  // Each body writes only its own state: one pass.
  Kokkos::parallel_reduce(
      "Sleep::fall_asleep", range_t(0, b.n),
      KOKKOS_LAMBDA(int k, int& slept, int& asleep) {
        const int f = flags(k);
        if (f & kFixed) return;
        if (f & kAsleep) {
          ++asleep;
          return;
        }
        bool pressed = false;
        for (int e = st(k); e < st(k + 1); ++e) pressed = pressed || R(li(e), 0) > 0;
        const int was = f >> kRestShift;
        const int rest = (pressed && point_speed(v, reach, k) < speed) ? (was < cap ? was + 1 : cap) : 0;
        const int low = f & ((1 << kRestShift) - 1);
        if (rest >= steps && converged) {
          flags(k) = (low & (kFixed | kRotationFrozen)) | kAsleep;
          v(k, 0) = v(k, 1) = v(k, 2) = 0.0;
          im(k) = ii(k) = 0.0;
          ++slept;
          ++asleep;
        } else {
          flags(k) = low | (rest << kRestShift);
        }
      },
      n.slept, n.asleep);
  return n;
}

// Every sleeper awake (the contact problem changed). Returns how many woke.
inline int wake_all(const Bodies& b) {
  auto flags = b.flags;
  int woke = 0;
  Kokkos::parallel_reduce("Sleep::wake_all", range_t(0, b.n), KOKKOS_LAMBDA(int k, int& n) {
    if (!(flags(k) & kAsleep)) return;
    wake_body(b, k);
    ++n;
  }, woke);
  return woke;
}

// Clears kWoke; returns whether any body had it (the next solve then colours afresh: a
// colour kept from when the body was static may now share it with another contact).
inline bool take_woken(const Bodies& b) {
  auto flags = b.flags;
  int any = 0;
  Kokkos::parallel_reduce("Sleep::take_woken", range_t(0, b.n), KOKKOS_LAMBDA(int k, int& n) {
    if (!(flags(k) & kWoke)) return;
    flags(k) &= ~kWoke;
    ++n;
  }, any);
  return any > 0;
}

// The held contacts after a sub-step: those of `held` and of the last solve (old_key,
// old_R for old_dt) whose bodies are both static now (a disk-wall contact: its body), in
// key order. A contact of a woken body has left them (it is in the solve again).
inline void hold_static(const Bodies& b, const Disks& d, int nseg, const key_v& old_key, const vec2_v& old_R,
                        int old_n, double old_dt, HeldContacts& held) {
  const long long stride = d.n + nseg;
  const int nd = d.n;
  auto flags = b.flags;
  auto body = d.body;
  auto is_held = KOKKOS_LAMBDA(long long key) {
    const int i = int(key / stride), col = int(key % stride);
    const bool si = flags(body(i)) & kStatic;
    return si && (col >= nd || (flags(body(col)) & kStatic));
  };
  const int hn = held.n, wn = old_n;
  int_v hpre("Sleep::held_prefix", hn + 1), wpre("Sleep::old_prefix", wn + 1);
  auto hk = held.key, wk = old_key;
  const int kh = exclusive_scan("Sleep::held_keep", hn, hpre, KOKKOS_LAMBDA(int i) { return int(is_held(hk(i))); });
  const int kw = exclusive_scan("Sleep::old_keep", wn, wpre, KOKKOS_LAMBDA(int i) { return int(is_held(wk(i))); });
  HeldContacts out;
  out.n = kh + kw;
  out.key = key_v("Sleep::held_key", out.n);
  out.force = vec2_v("Sleep::held_force", out.n);
  auto ok = out.key;
  auto of = out.force;
  auto hf = held.force;
  auto wR = old_R;
  const double inv_dt = old_dt > 0 ? 1.0 / old_dt : 0.0;
  // A merge of two sorted lists: an entry's place is its rank among the kept of its own
  // list plus the kept entries of the other list below it (the keys of the two differ).
  Kokkos::parallel_for("Sleep::merge_held", range_t(0, hn), KOKKOS_LAMBDA(int i) {
    if (hpre(i + 1) == hpre(i)) return;
    const int at = hpre(i) + wpre(lower_bound(wk, wn, hk(i)));
    ok(at) = hk(i);
    of(at, 0) = hf(i, 0);
    of(at, 1) = hf(i, 1);
  });
  Kokkos::parallel_for("Sleep::merge_old", range_t(0, wn), KOKKOS_LAMBDA(int i) {
    if (wpre(i + 1) == wpre(i)) return;
    const int at = wpre(i) + hpre(lower_bound(hk, hn, wk(i)));
    ok(at) = wk(i);
    of(at, 0) = inv_dt * wR(i, 0);
    of(at, 1) = inv_dt * wR(i, 1);
  });
  held = out;
}

}  // namespace talus
