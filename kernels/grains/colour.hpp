#pragma once
// Colouring of the contact graph: two contacts conflict when they share a body that
// can move. Within one colour no two contacts touch the same body, so a parallel
// sweep over a colour equals the sequential one.
// Jones-Plassmann colouring with priorities hashed from the contact keys: in each
// round, an uncoloured contact whose priority beats every uncoloured neighbour takes
// the smallest colour its neighbours lack. No neighbour of such a contact changes in
// that round, so the result does not depend on the schedule or the thread count.
// (KokkosKernels' VBD colouring was measured at 60 % of the step time: it allocates
// and clears large work arrays on every call.)

#include <algorithm>
#include <utility>
#include <vector>

#include "kernels/common/scan.hpp"
#include "kernels/common/search.hpp"
#include "kernels/types.hpp"

namespace talus {

// Contacts incident to each body, sorted by contact index (compressed rows).
struct Incidence {
  int_v start;  // size nbodies + 1
  int_v list;
  int_v cursor;

  void build(int nbodies, const Contacts& c) {
    if (int(start.extent(0)) != nbodies + 1) {
      start = int_v("Incidence::start", nbodies + 1);
      cursor = int_v("Incidence::cursor", nbodies);
    }
    Kokkos::deep_copy(cursor, 0);
    auto cur = cursor, st = start;
    auto cb = c.body;
    Kokkos::parallel_for("Incidence::count", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
      if (cb(k, 0) >= 0) Kokkos::atomic_increment(&cur(cb(k, 0)));
      Kokkos::atomic_increment(&cur(cb(k, 1)));
    });
    const int total =
        exclusive_scan("Incidence::offsets", nbodies, st, KOKKOS_LAMBDA(int b) { return cur(b); });
    if (int(list.extent(0)) < total) list = int_v("Incidence::list", total + total / 2 + 16);
    Kokkos::deep_copy(cursor, 0);
    auto li = list;
    Kokkos::parallel_for("Incidence::fill", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
      for (int side = 0; side < 2; ++side) {
        int b = cb(k, side);
        if (b < 0) continue;
        li(st(b) + Kokkos::atomic_fetch_add(&cur(b), 1)) = k;
      }
    });
    // The fill order depends on the threads; sorting each row restores one order.
    Kokkos::parallel_for("Incidence::sort_rows", range_t(0, nbodies), KOKKOS_LAMBDA(int b) {
      for (int u = st(b) + 1; u < st(b + 1); ++u)
        for (int w = u; w > st(b) && li(w - 1) > li(w); --w) {
          int t = li(w);
          li(w) = li(w - 1);
          li(w - 1) = t;
        }
    });
  }
};

// A contact's colouring priority: splitmix64 of its key.
KOKKOS_INLINE_FUNCTION unsigned long long contact_priority(long long key) {
  unsigned long long h = (unsigned long long)key * 0x9E3779B97F4A7C15ull;
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
  return h ^ (h >> 31);
}

struct Colouring {
  int_v adj_start, adj;  // contact conflict graph
  int_v colour_start;    // contacts of colour k: order(colour_start(k) .. colour_start(k+1))
  int_v order;
  int_v next;            // colour chosen in the current round
  Kokkos::View<unsigned long long*, device_t> priority;
  int ncolours = 0;
  double band_height = 0;  // sweep groups by band, then colour (group() below); 0: by colour
  int groups = 0;          // sweep groups: colour_start has groups + 1 offsets
  int_v count_;
  int_v todo_, todo_next_, todo_offsets_;  // contacts still to colour, compacted each round
  int_v resume_;                            // where each one's scan of its neighbours goes on
  Kokkos::View<unsigned long long*, device_t> used_;  // the colours it has seen so far

  // The sweep groups of the present colours again (group(): with bands, from the positions).
  void regroup(const Bodies& b, const Contacts& c) { group(b, c); }

  // Colours c (fills c.colour, 0-based) given the body incidence lists. Incremental
  // (keep = true): a contact whose key was in the last colouring keeps its colour (the
  // same disk pair, so the same bodies: persisting contacts never conflict among
  // themselves) and only the new ones are coloured, around them. The result depends
  // on the keys only, so it is the same for any thread count.
  void run(const Bodies& b, const Contacts& c, const Incidence& inc, bool keep = false) {
    ncolours = groups = 0;
    if (c.n == 0) {
      prev_n_ = 0;
      return;
    }
    const int n = c.n;
    reserve(c);
    auto col = c.colour, nx = next;
    auto pr = priority;
    auto key = c.key;
    auto ok = prev_key_;
    auto oc = prev_colour_;
    const int on = keep ? prev_n_ : 0;
    Kokkos::parallel_for("Colouring::init", range_t(0, n), KOKKOS_LAMBDA(int k) {
      pr(k) = contact_priority(key(k));
      const int old = find_previous(ok, on, key(k), k, n);  // both lists sorted
      col(k) = old >= 0 ? oc(old) : -1;
    });
    // Only the contacts still to colour read their neighbours: the graph is built for them.
    build_graph(b, c, inc);
    auto as = adj_start, ad = adj;
    // A round reads only the contacts still to colour, compacted after each round (the
    // colouring was half of the legacy preparation's time), and a contact
    // blocked by an uncoloured neighbour of higher priority resumes its scan there the next
    // round: the neighbours before it stay as they were (coloured ones keep their colour,
    // kept in `used`; lower-priority ones wait for this contact), so the colours are the same.
    if (int(todo_.extent(0)) < n) {
      todo_ = int_v("Colouring::todo", c.capacity);
      todo_next_ = int_v("Colouring::todo_next", c.capacity);
      todo_offsets_ = int_v("Colouring::todo_offsets", c.capacity + 1);
      resume_ = int_v("Colouring::resume", c.capacity);
      used_ = Kokkos::View<unsigned long long*, device_t>("Colouring::used", c.capacity);
    }
    auto rs = resume_;
    auto us = used_;
    int left = 0;
    {
      auto td = todo_;
      left = exclusive_scan(
          "Colouring::todo", n, todo_offsets_, KOKKOS_LAMBDA(int k) { return col(k) < 0 ? 1 : 0; },
          KOKKOS_LAMBDA(int k, int at) {
            if (col(k) >= 0) return;
            td(at) = k;
            rs(k) = as(k);
            us(k) = 0;
          });
    }
    if (left < n) {  // kept colours count even when nothing new is coloured
      int top = 0;
      Kokkos::parallel_reduce("Colouring::kept", range_t(0, n),
                              KOKKOS_LAMBDA(int k, int& mx) { if (col(k) > mx) mx = col(k); },
                              Kokkos::Max<int>(top));
      ncolours = top + 1;
    }
    while (left > 0) {
      auto td = todo_, tn = todo_next_;
      Kokkos::parallel_for("Colouring::round", range_t(0, left), KOKKOS_LAMBDA(int i) {
        const int k = td(i);
        nx(k) = -1;
        unsigned long long used = us(k);  // colours 0..63 of the coloured neighbours seen so far
        for (int e = rs(k); e < as(k + 1); ++e) {
          int j = ad(e);
          int cj = col(j);
          if (cj < 0) {
            if (pr(j) > pr(k) || (pr(j) == pr(k) && j > k)) {  // a neighbour goes first
              rs(k) = e;
              us(k) = used;
              return;
            }
          } else if (cj < 64) {
            used |= 1ull << cj;
          }
        }
        int pick = 0;
        while (pick < 64 && (used >> pick & 1ull)) ++pick;
        if (pick == 64) {  // more than 64 colours around: search beyond the mask
          for (pick = 64;; ++pick) {
            bool taken = false;
            for (int e = as(k); e < as(k + 1) && !taken; ++e) taken = col(ad(e)) == pick;
            if (!taken) break;
          }
        }
        nx(k) = pick;
      });
      int top = 0;
      Kokkos::parallel_reduce(
          "Colouring::commit", range_t(0, left),
          KOKKOS_LAMBDA(int i, int& mx) {
            const int k = td(i);
            col(k) = nx(k);
            if (nx(k) > mx) mx = nx(k);
          },
          Kokkos::Max<int>(top));
      ncolours = std::max(ncolours, top + 1);
      left = exclusive_scan(
          "Colouring::compact", left, todo_offsets_, KOKKOS_LAMBDA(int i) { return col(td(i)) < 0 ? 1 : 0; },
          KOKKOS_LAMBDA(int i, int at) { if (col(td(i)) < 0) tn(at) = td(i); });
      std::swap(todo_, todo_next_);
    }
    if (!keep) fresh_colours_ = ncolours;
    prev_fresh_ = !keep;
    group(b, c);
    remember(c);
  }

  // The colouring from scratch (run(..., false), the same colours bit for bit), derived from
  // the last one from scratch of the same bodies. It is the greedy colouring in decreasing
  // priority, where a contact's colour depends only on its neighbours of higher priority; a
  // neighbour pair persists with its two contacts (their bodies follow from the keys). So
  // only the new contacts, the lower neighbours of the contacts gone and, in priority order,
  // the lower neighbours of every contact whose colour changed are recoloured. Sequential, on
  // the host: in a settling packing a handful of contacts change a step, where
  // Jones-Plassmann reads them all in about 30 rounds (half of the legacy preparation's
  // time). False, nothing done, where it does not apply (a device space, no such last
  // colouring, more than a quarter of the contacts to recolour): then run() colours.
  bool refresh(const Bodies& b, const Contacts& c, const Incidence& inc) {
    if (!kHostExec || !prev_fresh_ || prev_n_ == 0 || c.n == 0) return false;
    const int n = c.n, on = prev_n_;
    reserve(c);
    auto col = c.colour;
    auto cb = c.body;
    auto key = c.key;
    auto pr = priority;
    auto ok = prev_key_;
    auto ob = prev_body_;
    auto oc = prev_colour_;
    auto st = inc.start, li = inc.list;
    auto flags = b.flags;
    auto movable = [&](int body) { return body >= 0 && !(flags(body) & kStatic); };
    auto above = [&](unsigned long long pj, long long kj, unsigned long long pk, long long kk) {
      return pj > pk || (pj == pk && kj > kk);  // keys are sorted: the index order of run()
    };
    state_.assign(n, 0);  // 0: as it was, 1: to recolour, 2: done
    queue_.clear();
    auto below_first = [&](int j, int k) { return above(pr(k), key(k), pr(j), key(j)); };
    auto push = [&](int j) {
      if (state_[j]) return;
      state_[j] = 1;
      queue_.push_back(j);
      std::push_heap(queue_.begin(), queue_.end(), below_first);
    };
    gone_.clear();
    for (int k = 0, o = 0; k < n; ++k) {  // both key lists are sorted
      pr(k) = contact_priority(key(k));
      while (o < on && ok(o) < key(k)) gone_.push_back(o++);
      col(k) = (o < on && ok(o) == key(k)) ? oc(o++) : -1;
      if (k == n - 1)
        while (o < on) gone_.push_back(o++);
    }
    const size_t budget = size_t(n / 4);
    for (int k = 0; k < n; ++k)
      if (col(k) < 0) push(k);
    for (int o : gone_) {
      const unsigned long long po = contact_priority(ok(o));
      for (int side = 0; side < 2; ++side) {
        const int bd = ob(o, side);
        if (!movable(bd)) continue;
        for (int e = st(bd); e < st(bd + 1); ++e)
          if (above(po, ok(o), pr(li(e)), key(li(e)))) push(li(e));
      }
      if (queue_.size() > budget) return false;
    }
    size_t touched = queue_.size();
    while (!queue_.empty()) {  // highest priority first: its higher neighbours are final
      std::pop_heap(queue_.begin(), queue_.end(), below_first);
      const int k = queue_.back();
      queue_.pop_back();
      state_[k] = 2;
      unsigned long long used = 0;
      bool wide = false;
      for (int side = 0; side < 2; ++side) {
        const int bd = cb(k, side);
        if (!movable(bd)) continue;
        for (int e = st(bd); e < st(bd + 1); ++e) {
          const int j = li(e);
          if (j == k || !above(pr(j), key(j), pr(k), key(k))) continue;
          if (col(j) < 64) used |= 1ull << col(j);
          else wide = true;
        }
      }
      int pick = 0;
      while (pick < 64 && (used >> pick & 1ull)) ++pick;
      if (pick == 64 && wide) pick = first_free_above(k, b, c, inc);
      if (pick == col(k)) continue;  // a new contact has none yet
      col(k) = pick;
      for (int side = 0; side < 2; ++side) {
        const int bd = cb(k, side);
        if (!movable(bd)) continue;
        for (int e = st(bd); e < st(bd + 1); ++e)
          if (li(e) != k && !above(pr(li(e)), key(li(e)), pr(k), key(k)) && !state_[li(e)]) {
            push(li(e));
            ++touched;
          }
      }
      if (touched > budget) return false;
    }
    int top = -1;
    for (int k = 0; k < n; ++k) top = std::max(top, col(k));
    ncolours = fresh_colours_ = top + 1;
    group(b, c);
    remember(c);
    return true;
  }

  // The last colouring by key (sorted), part of the checkpoint: an incremental colouring
  // depends on it, so a restart needs it to continue bit for bit.
  key_v prev_key_;
  int_v prev_colour_;
  int prev_n_ = 0;
  int fresh_colours_ = 0;  // colours of the last colouring from scratch
  bool prev_fresh_ = false;  // the last colouring was from scratch and prev_body_ holds its bodies

 // Internals, public only because nvcc requires a public enclosing function (and public
  // types) for an extended __host__ __device__ lambda; not part of the interface.
 public:
  int2_v prev_body_;
  std::vector<char> state_;  // refresh(): per contact
  std::vector<int> queue_, gone_;

  void reserve(const Contacts& c) {
    if (int(next.extent(0)) < c.n) {
      next = int_v("Colouring::next", c.capacity);
      priority = Kokkos::View<unsigned long long*, device_t>("Colouring::priority", c.capacity);
    }
  }

  // The smallest colour from 64 up that no neighbour of higher priority than k has.
  int first_free_above(int k, const Bodies& b, const Contacts& c, const Incidence& inc) const {
    for (int pick = 64;; ++pick) {
      bool taken = false;
      for (int side = 0; side < 2 && !taken; ++side) {
        const int bd = c.body(k, side);
        if (bd < 0 || (b.flags(bd) & kStatic)) continue;
        for (int e = inc.start(bd); e < inc.start(bd + 1) && !taken; ++e) {
          const int j = inc.list(e);
          taken = j != k && c.colour(j) == pick &&
                  (priority(j) > priority(k) || (priority(j) == priority(k) && c.key(j) > c.key(k)));
        }
      }
      if (!taken) return pick;
    }
  }

  void remember(const Contacts& c) {
    if (int(prev_key_.extent(0)) < c.n) {
      prev_key_ = key_v("Colouring::prev_key", c.capacity);
      prev_colour_ = int_v("Colouring::prev_colour", c.capacity);
    }
    auto r = Kokkos::make_pair(0, c.n);
    Kokkos::deep_copy(Kokkos::subview(prev_key_, r), Kokkos::subview(c.key, r));
    Kokkos::deep_copy(Kokkos::subview(prev_colour_, r), Kokkos::subview(c.colour, r));
    if (kHostExec && prev_fresh_) {  // only refresh() reads the bodies, and only after this
      if (int(prev_body_.extent(0)) < c.n) prev_body_ = int2_v("Colouring::prev_body", c.capacity);
      Kokkos::deep_copy(Kokkos::subview(prev_body_, r, Kokkos::ALL), Kokkos::subview(c.body, r, Kokkos::ALL));
    }
    prev_n_ = c.n;
  }

  // Conflict graph in compressed rows: the other contacts of each uncoloured contact's
  // movable bodies (a kept colour needs no neighbours).
  int build_graph(const Bodies& b, const Contacts& c, const Incidence& inc) {
    if (int(adj_start.extent(0)) < c.n + 1) adj_start = int_v("Colouring::adj_start", c.capacity + 1);
    auto as = adj_start;
    auto cb = c.body;
    auto flags = b.flags;
    auto st = inc.start, li = inc.list;
    auto col = c.colour;
    auto movable = KOKKOS_LAMBDA(int body) { return body >= 0 && !(flags(body) & kStatic); };
    auto degree = KOKKOS_LAMBDA(int k) {
      int deg = 0;
      if (col(k) >= 0) return 0;
      for (int side = 0; side < 2; ++side) {
        int bd = cb(k, side);
        if (movable(bd)) deg += st(bd + 1) - st(bd) - 1;
      }
      return deg;
    };
    const int total = exclusive_scan("Colouring::offsets", c.n, as, degree);
    if (int(adj.extent(0)) < total) adj = int_v("Colouring::adj", total + total / 2 + 16);
    auto ad = adj;
    Kokkos::parallel_for("Colouring::fill", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
      if (col(k) >= 0) return;
      int w = as(k);
      for (int side = 0; side < 2; ++side) {
        int bd = cb(k, side);
        if (!movable(bd)) continue;
        for (int e = st(bd); e < st(bd + 1); ++e)
          if (li(e) != k) ad(w++) = li(e);
      }
    });
    return total;
  }

  // Sweep groups: the contacts grouped by colour, or with band_height > 0 by horizontal band
  // of the contact point (from the lowest up), then by colour. A colour's contacts in one band
  // still share no body, so a group is swept in parallel as a colour is. Swept band by band
  // (and back when reversed), the order follows gravity, where colours in priority order are
  // scattered over the whole pile: fewer iterations at a = 4, more at a = 8
  // (docs/performance.md), and no order changes Gauss-Seidel's rate on a plain chain of
  // disks. The order inside a group does not change the sweep. groups: their number
  // (ncolours without bands; empty ones included).
  static constexpr int kMaxBands = 4096;  // bounds the group offsets' size
  // The height of contact k's point: body b's centre plus its lever arm.
  struct ContactHeight {
    decltype(Bodies::q) q;
    decltype(Contacts::body) body;
    decltype(Contacts::arm_b) arm;
    KOKKOS_INLINE_FUNCTION double operator()(int k) const { return q(body(k, 1), 1) + arm(k, 1); }
  };
  void group(const Bodies& b, const Contacts& c) {
    const int nc = ncolours;
    int nb = 1;
    double y0 = 0;
    if (int(group_of_.extent(0)) < c.n) group_of_ = int_v("Colouring::group_of", c.n + c.n / 2 + 1);
    const ContactHeight height{b.q, c.body, c.arm_b};
    if (band_height > 0 && c.n > 0) {
      Kokkos::MinMaxScalar<double> span;
      Kokkos::parallel_reduce("Colouring::band_span", range_t(0, c.n),
          KOKKOS_LAMBDA(int k, Kokkos::MinMaxScalar<double>& m) {
            const double y = height(k);
            m.min_val = y < m.min_val ? y : m.min_val;
            m.max_val = y > m.max_val ? y : m.max_val;
          }, Kokkos::MinMax<double>(span));
      y0 = span.min_val;
      nb = int(std::min(double(kMaxBands), (span.max_val - y0) / band_height + 1));
    }
    groups = nb * nc;
    if (int(colour_start.extent(0)) < groups + 1) colour_start = int_v("Colouring::colour_start", groups + 1);
    if (int(order.extent(0)) < c.n) order = int_v("Colouring::order", c.n + c.n / 2 + 1);
    auto col = c.colour;
    auto g = group_of_;
    const double inv_h = band_height > 0 ? 1.0 / band_height : 0.0;
    auto group_of = KOKKOS_LAMBDA(int k) {
      int band = nb > 1 ? int((height(k) - y0) * inv_h) : 0;
      band = band < 0 ? 0 : (band >= nb ? nb - 1 : band);
      return band * nc + col(k);
    };
    auto cs = colour_start;
    auto ord = order;
    if constexpr (kHostExec) {
      // Host threads: each chunk of contacts counts and places its own, in contact order.
      // One counter per group shared by all threads (the atomics below) put the threads
      // in a queue on a dozen cache lines: 18 % of a 2-thread step of the a = 1 fast flow.
      // The counts take nch x groups ints, zeroed and summed each call: small without bands
      // (a dozen colours); with band_height > 0 up to kMaxBands x colours a chunk.
      const int nch = std::max(1, std::min(c.n, 4 * exec_t().concurrency()));
      const int ng = groups, n = c.n;
      if (int(count_.extent(0)) < nch * ng) count_ = int_v("Colouring::count", 2 * nch * ng);
      auto count = count_;
      Kokkos::parallel_for("Colouring::count", range_t(0, nch), KOKKOS_LAMBDA(int h) {
        for (int j = 0; j < ng; ++j) count(h * ng + j) = 0;
        for (int k = int(long(n) * h / nch); k < int(long(n) * (h + 1) / nch); ++k) ++count(h * ng + (g(k) = group_of(k)));
      });
      Kokkos::fence();
      int at = 0;  // group-major offsets: group j's contacts of chunk h start at count(h, j)
      for (int j = 0; j < ng; ++j) {
        cs(j) = at;
        for (int h = 0; h < nch; ++h) {
          const int m = count(h * ng + j);
          count(h * ng + j) = at;
          at += m;
        }
      }
      cs(ng) = at;
      Kokkos::parallel_for("Colouring::group", range_t(0, nch), KOKKOS_LAMBDA(int h) {
        for (int k = int(long(n) * h / nch); k < int(long(n) * (h + 1) / nch); ++k) ord(count(h * ng + g(k))++) = k;
      });
    } else {
      if (int(count_.extent(0)) < groups) count_ = int_v("Colouring::count", 2 * groups);
      auto count = count_;
      Kokkos::deep_copy(count, 0);
      Kokkos::parallel_for("Colouring::count", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
        g(k) = group_of(k);
        Kokkos::atomic_increment(&count(g(k)));
      });
      exclusive_scan("Colouring::colour_offsets", groups, cs, KOKKOS_LAMBDA(int k) { return count(k); });
      Kokkos::deep_copy(count, 0);
      Kokkos::parallel_for("Colouring::group", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
        ord(cs(g(k)) + Kokkos::atomic_fetch_add(&count(g(k)), 1)) = k;
      });
    }
  }
  int_v group_of_;
};

}  // namespace talus
