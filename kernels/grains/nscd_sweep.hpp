#pragma once
// The coloured Gauss-Seidel sweep on contacts packed in sweep order. Packing once per
// solve puts each contact's 14 numbers side by side in the order the colours visit
// them, so an iteration streams through memory instead of gathering by index.
// The active set (optional) marks bodies that a contact moved by more than a
// threshold; a contact is swept only while one of its bodies moved in the previous
// iteration. Within a colour a body has at most one contact, so marks never race.
#include <algorithm>

#include "kernels/common/scan.hpp"
#include "kernels/grains/nscd_local.hpp"

namespace talus {

// Packed columns: normal (2), arm a (2), arm b (2), W (4), gap term, mu, R (2).
enum PackCol : int { kNx = 0, kAax = 2, kAbx = 4, kW = 6, kGap = 10, kMu = 11, kRn = 12, kRt = 13, kPackCols = 14 };
using pack_v = Kokkos::View<double* [kPackCols], device_t>;

struct SweepPack {
  int2_v body;   // (a, b) in sweep order
  pack_v data;
  int_v list;    // active contacts of this iteration, in sweep order (compacted)
  int_v pos;     // exclusive prefix of the active flags (size n + 1)
  int_v stamp;   // per body: last iteration in which a contact moved it past the threshold
  int_v colour_off;  // compacted colour offsets (size ncolours + 1)

  void reserve(int n, int nbodies, int ncolours) {
    if (int(body.extent(0)) < n) {
      const int cap = n + n / 2 + 16;
      body = int2_v("SweepPack::body", cap);
      data = pack_v("SweepPack::data", cap);
      list = int_v("SweepPack::list", cap);
      pos = int_v("SweepPack::pos", cap + 1);
    }
    if (int(stamp.extent(0)) != nbodies) stamp = int_v("SweepPack::stamp", nbodies);
    if (int(colour_off.extent(0)) < ncolours + 1) colour_off = int_v("SweepPack::colour_off", ncolours + 1);
  }

  // Contacts in colour order (ord), with the gap prediction folded in as gap/dt.
  void pack(const Contacts& c, const int_v& ord, double dt) {
    auto pb = body;
    auto pd = data;
    auto cb = c.body;
    auto nrm = c.normal, aa = c.arm_a, ab = c.arm_b, R = c.impulse;
    auto W = c.delassus;
    auto gap = c.gap, mu = c.mu;
    const double inv_dt = 1.0 / dt;
    Kokkos::parallel_for("SweepPack::pack", range_t(0, c.n), KOKKOS_LAMBDA(int e) {
      const int k = ord(e);
      pb(e, 0) = cb(k, 0);
      pb(e, 1) = cb(k, 1);
      for (int j = 0; j < 2; ++j) {
        pd(e, kNx + j) = nrm(k, j);
        pd(e, kAax + j) = aa(k, j);
        pd(e, kAbx + j) = ab(k, j);
      }
      for (int j = 0; j < 4; ++j) pd(e, kW + j) = W(k, j);
      pd(e, kGap) = gap(k) > 0 ? gap(k) * inv_dt : 0.0;
      pd(e, kMu) = mu(k);
      pd(e, kRn) = R(k, 0);
      pd(e, kRt) = R(k, 1);
    });
  }

  void unpack(const Contacts& c, const int_v& ord) {
    auto pd = data;
    auto R = c.impulse;
    Kokkos::parallel_for("SweepPack::unpack", range_t(0, c.n), KOKKOS_LAMBDA(int e) {
      const int k = ord(e);
      R(k, 0) = pd(e, kRn);
      R(k, 1) = pd(e, kRt);
    });
  }

  // Active contacts of iteration it: one of the bodies moved in iteration it - 1.
  // Returns the active count; colour_lo (device) are the full colour offsets and the
  // compacted ones land in off_host.
  int compact(int n, int it, const int_v& colour_lo, int ncolours, std::vector<int>& off_host) {
    auto pb = body;
    auto st = stamp, li = list, ps = pos;
    const int since = it - 1;
    auto on = KOKKOS_LAMBDA(int e) {
      const int a = pb(e, 0);
      return st(pb(e, 1)) >= since || (a >= 0 && st(a) >= since);
    };
    const int total = exclusive_scan(
        "SweepPack::compact", n, ps, KOKKOS_LAMBDA(int e) { return on(e) ? 1 : 0; },
        KOKKOS_LAMBDA(int e, int at) {
          if (on(e)) li(at) = e;
        });
    auto off = colour_off;
    Kokkos::parallel_for("SweepPack::colour_offsets", range_t(0, ncolours + 1),
                         KOKKOS_LAMBDA(int c) { off(c) = ps(colour_lo(c)); });
    off_host.resize(ncolours + 1);
    Kokkos::View<int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> h(off_host.data(), ncolours + 1);
    Kokkos::deep_copy(h, Kokkos::subview(off, Kokkos::make_pair(0, ncolours + 1)));
    return total;
  }
};

// One colour of the sweep: contacts e (or list(i) when compacted) update in place.
struct PackedSweep {
  int2_v pb;
  pack_v pd;
  int_v list;
  vec3_v v;
  real_v im, ii, reach;
  int_v stamp;
  double omega = 1.0;
  double threshold = 0;  // velocity change that marks a body (active set)
  int it = 0;
  bool compacted = false, mark = false;

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int e = compacted ? list(i) : i;
    const int a = pb(e, 0), b = pb(e, 1);
    const double nx = pd(e, kNx), ny = pd(e, kNx + 1);
    const double aax = pd(e, kAax), aay = pd(e, kAax + 1), abx = pd(e, kAbx), aby = pd(e, kAbx + 1);
    const double r0n = pd(e, kRn), r0t = pd(e, kRt);
    double un, ut;
    relative_velocity(v, a, b, nx, ny, aax, aay, abx, aby, un, ut);
    double xin = un - pd(e, kW) * r0n - pd(e, kW + 1) * r0t;
    const double xit = ut - pd(e, kW + 2) * r0n - pd(e, kW + 3) * r0t;
    const double g = pd(e, kGap);
    if (g > 0) xin += g;  // an open contact may close by gap/dt during the step
    const double mu = pd(e, kMu);
    double rn, rt;
    local_solve(pd(e, kW), pd(e, kW + 1), pd(e, kW + 2), pd(e, kW + 3), xin, xit, mu, rn, rt);
    relax_onto_cone(omega, mu, r0n, r0t, rn, rt);
    const double dn = rn - r0n, dtan = rt - r0t;
    pd(e, kRn) = rn;
    pd(e, kRt) = rt;
    const double px = dn * nx - dtan * ny, py = dn * ny + dtan * nx;
    const double tb = cross(abx, aby, px, py);
    v(b, 0) += im(b) * px;
    v(b, 1) += im(b) * py;
    v(b, 2) += ii(b) * tb;
    double ta = 0;
    if (a >= 0) {
      ta = cross(aax, aay, px, py);
      v(a, 0) -= im(a) * px;
      v(a, 1) -= im(a) * py;
      v(a, 2) -= ii(a) * ta;
    }
    if (!mark) return;
    // Fixed bodies (im = ii = 0) never pass the threshold, so they are never written.
    const double p = Kokkos::Experimental::sqrt(px * px + py * py);
    if (im(b) * p + ii(b) * Kokkos::Experimental::fabs(tb) * reach(b) > threshold) stamp(b) = it;
    if (a >= 0 && im(a) * p + ii(a) * Kokkos::Experimental::fabs(ta) * reach(a) > threshold) stamp(a) = it;
  }
};

// Several full iterations in one launch: a single team of all threads walks the
// colours, one barrier between colours, instead of one launch per colour. The launch
// cost dominates small problems on CPU threads; each contact is still updated by one
// thread and colours stay in order, so the result is that of the per-colour sweep.
// The velocities are copied to v_prev before the last iteration when it is measured.
struct FusedIterations {
  using member_t = Kokkos::TeamPolicy<exec_t>::member_type;
  PackedSweep s;
  int_v lo;  // colour offsets
  int ncolours = 0, it0 = 1, it1 = 1, nbodies = 0;
  bool alternate = false;
  int alternate_after = 0;
  bool copy_last = false;
  vec3_v v_prev;

  KOKKOS_INLINE_FUNCTION void operator()(const member_t& team) const {
    for (int it = it0; it <= it1; ++it) {
      if (copy_last && it == it1) {
        Kokkos::parallel_for(Kokkos::TeamThreadRange(team, nbodies), [&](int k) {
          for (int j = 0; j < 3; ++j) v_prev(k, j) = s.v(k, j);
        });
        team.team_barrier();
      }
      const bool reverse = alternate && it > alternate_after && (it - alternate_after) % 2 == 0;
      for (int i = 0; i < ncolours; ++i) {
        const int col = reverse ? ncolours - 1 - i : i;
        Kokkos::parallel_for(Kokkos::TeamThreadRange(team, lo(col), lo(col + 1)), [&](int e) { s(e); });
        team.team_barrier();
      }
    }
  }

  void run() const {
    Kokkos::TeamPolicy<exec_t> probe(1, 1);
    const int ts = probe.team_size_max(*this, Kokkos::ParallelForTag());
    Kokkos::parallel_for("Nscd::fused_iterations", Kokkos::TeamPolicy<exec_t>(1, ts), *this);
  }
};

// The fused launch spins at its barriers; when the cores are shared, a descheduled
// thread holds the whole team for a time slice at every one (measured: a 56-grain column
// 170x slower). A launch far slower than its work, more than kUpdate seconds an update
// plus kBarrier a barrier (a healthy launch of the small a = 2 deck takes 4-8 % of that),
// turns the fusion off for `hold` solves, twice as many after each stall. The result is the
// same either way, so the guard moves only the cost.
struct FusedGuard {
  static constexpr double kUpdate = 1e-7, kBarrier = 2e-5;
  static constexpr long kFirstHold = 256, kMaxHold = 1L << 20;
  long hold = 0, next_hold = kFirstHold;
  bool allowed() const { return hold == 0; }
  void next_solve() {
    if (hold > 0) --hold;
  }
  // One launch's wall time and work; true when it stalled (and the fusion is held off).
  bool stalled(double seconds, double updates, double barriers) {
    if (seconds <= kUpdate * updates + kBarrier * barriers) return false;
    hold = next_hold;
    next_hold = std::min(2 * next_hold, kMaxHold);
    return true;
  }
};

}  // namespace talus
