#pragma once
// Colouring of the contact graph: two contacts conflict when they share a body that
// can move. Within one colour no two contacts touch the same body, so a parallel
// sweep over a colour equals the sequential one. KokkosKernels' vertex-based
// deterministic colouring (VBD) gives the same colours for any thread count.
#include <KokkosGraph_Distance1Color.hpp>
#include <KokkosKernels_Handle.hpp>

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
    int total = 0;
    Kokkos::parallel_scan(
        "Incidence::offsets", range_t(0, nbodies),
        KOKKOS_LAMBDA(int b, int& acc, bool final) {
          if (final) st(b) = acc;
          acc += cur(b);
          if (final && b == nbodies - 1) st(nbodies) = acc;
        },
        total);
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

struct Colouring {
  using handle_t = KokkosKernels::Experimental::KokkosKernelsHandle<int, int, double, exec_t, mem_t, mem_t>;
  int_v adj_start, adj;  // contact conflict graph
  int_v colour_start;    // contacts of colour k: order(colour_start(k) .. colour_start(k+1))
  int_v order;
  int ncolours = 0;

  // Colours c (fills c.colour, 0-based) given the body incidence lists.
  void run(const Bodies& b, const Contacts& c, const Incidence& inc) {
    ncolours = 0;
    if (c.n == 0) return;
    if (int(adj_start.extent(0)) < c.n + 1) adj_start = int_v("Colouring::adj_start", c.n + c.n / 2 + 1);
    auto as = adj_start;
    auto cb = c.body;
    auto flags = b.flags;
    auto st = inc.start, li = inc.list;
    auto movable = KOKKOS_LAMBDA(int body) { return body >= 0 && !(flags(body) & kFixed); };
    Kokkos::parallel_for("Colouring::degree", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
      int deg = 0;
      for (int side = 0; side < 2; ++side) {
        int bd = cb(k, side);
        if (movable(bd)) deg += st(bd + 1) - st(bd) - 1;
      }
      as(k + 1) = deg;
    });
    int total = 0;
    const int n = c.n;
    Kokkos::parallel_scan(
        "Colouring::offsets", range_t(0, n + 1),
        KOKKOS_LAMBDA(int k, int& acc, bool final) {
          if (k > 0) acc += as(k);
          if (final) as(k) = acc;
        },
        total);
    if (int(adj.extent(0)) < total) adj = int_v("Colouring::adj", total + total / 2 + 16);
    auto ad = adj;
    Kokkos::parallel_for("Colouring::fill", range_t(0, n), KOKKOS_LAMBDA(int k) {
      int w = as(k);
      for (int side = 0; side < 2; ++side) {
        int bd = cb(k, side);
        if (!movable(bd)) continue;
        for (int e = st(bd); e < st(bd + 1); ++e)
          if (li(e) != k) ad(w++) = li(e);
      }
    });
    handle_t kh;
    kh.create_graph_coloring_handle(KokkosGraph::COLORING_VBD);
    auto rows = Kokkos::subview(adj_start, Kokkos::make_pair(0, n + 1));
    auto ents = Kokkos::subview(adj, Kokkos::make_pair(0, total));
    KokkosGraph::Experimental::graph_color_symbolic(&kh, n, n, rows, ents);
    auto colors = kh.get_graph_coloring_handle()->get_vertex_colors();
    // VBD numbers colours from 0, the other algorithms from 1: shift by the minimum.
    int lo = 0, hi = 0;
    Kokkos::parallel_reduce(
        "Colouring::range", range_t(0, n),
        KOKKOS_LAMBDA(int k, int& mn, int& mx) {
          if (colors(k) < mn) mn = colors(k);
          if (colors(k) > mx) mx = colors(k);
        },
        Kokkos::Min<int>(lo), Kokkos::Max<int>(hi));
    ncolours = hi - lo + 1;
    kh.destroy_graph_coloring_handle();
    auto col = c.colour;
    Kokkos::parallel_for("Colouring::zero_based", range_t(0, n), KOKKOS_LAMBDA(int k) { col(k) = colors(k) - lo; });
    group(c);
  }

 private:
  // Contacts grouped by colour. The order inside a colour does not change the sweep.
  void group(const Contacts& c) {
    if (int(colour_start.extent(0)) < ncolours + 1) colour_start = int_v("Colouring::colour_start", ncolours + 1);
    if (int(order.extent(0)) < c.n) order = int_v("Colouring::order", c.n + c.n / 2 + 1);
    int_v count("Colouring::count", ncolours);
    auto col = c.colour;
    Kokkos::parallel_for("Colouring::count", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
      Kokkos::atomic_increment(&count(col(k)));
    });
    auto cs = colour_start;
    const int nc = ncolours;
    int total = 0;
    Kokkos::parallel_scan(
        "Colouring::colour_offsets", range_t(0, nc),
        KOKKOS_LAMBDA(int k, int& acc, bool final) {
          if (final) cs(k) = acc;
          acc += count(k);
          if (final && k == nc - 1) cs(nc) = acc;
        },
        total);
    Kokkos::deep_copy(count, 0);
    auto ord = order;
    Kokkos::parallel_for("Colouring::group", range_t(0, c.n), KOKKOS_LAMBDA(int k) {
      ord(cs(col(k)) + Kokkos::atomic_fetch_add(&count(col(k)), 1)) = k;
    });
  }
};

}  // namespace talus
