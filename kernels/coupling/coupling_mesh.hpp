#pragma once
// The P1 mesh as the coupling sees it: counter-clockwise elements, their gradients and
// areas, lumped nodal areas, node -> element rows, and a uniform bin grid over element
// bounding boxes for point location. Built once (the mesh does not move).
#include "kernels/common/scan.hpp"
#include "kernels/fluid/p1.hpp"
#include "kernels/types.hpp"

namespace talus {

using tri_v = Kokkos::View<int* [3], device_t>;

struct CouplingMesh {
  int n_nodes = 0, n_tri = 0;
  vec2_v x;          // node coordinates
  tri_v tri;         // counter-clockwise node ids
  mat2_v grad;       // per element: grad of barycentric 1 and 2 (g1x, g1y, g2x, g2y)
  real_v area;       // element area
  real_v node_area;  // lumped nodal area: sum of area / 3 over the node's elements
  Rows node_elems;   // node -> 3 e + slot, elements ascending
  double x0 = 0, y0 = 0, inv_h = 1;
  int nx = 1, ny = 1;  // bin grid
  Rows cell_elems;     // cell -> elements overlapping it, ascending
};

// Element gradients and areas, lumped nodal areas, node -> element rows.
inline void mesh_geometry(CouplingMesh& m) {
  auto x = m.x;
  auto tri = m.tri;
  m.grad = mat2_v("Coupling::grad", m.n_tri);
  m.area = real_v("Coupling::area", m.n_tri);
  auto grad = m.grad;
  auto area = m.area;
  Kokkos::parallel_for(
      "Coupling::element_geometry", range_t(0, m.n_tri), KOKKOS_LAMBDA(int e) {
        double xe[3][2], b[3][2];
        for (int k = 0; k < 3; ++k) {
          xe[k][0] = x(tri(e, k), 0);
          xe[k][1] = x(tri(e, k), 1);
        }
        area(e) = 0.5 * p1_gradients(xe, b);  // counter-clockwise: positive
        grad(e, 0) = b[1][0];
        grad(e, 1) = b[1][1];
        grad(e, 2) = b[2][0];
        grad(e, 3) = b[2][1];
      });
  int_v slot_node("Coupling::slot_node", 3 * m.n_tri);
  Kokkos::parallel_for(
      "Coupling::slot_node", range_t(0, 3 * m.n_tri),
      KOKKOS_LAMBDA(int s) { slot_node(s) = tri(s / 3, s % 3); });
  m.node_elems = rows_by_key(slot_node, m.n_nodes);
  m.node_area = real_v("Coupling::node_area", m.n_nodes);
  auto rows = m.node_elems;
  auto na = m.node_area;
  Kokkos::parallel_for(
      "Coupling::node_area", range_t(0, m.n_nodes), KOKKOS_LAMBDA(int n) {
        double s = 0;
        for (int k = rows.begin(n); k < rows.begin(n) + rows.count(n); ++k)
          s += area(rows.item(k) / 3) / 3.0;
        na(n) = s;
      });
}

// Bin-grid cell range [i0, i1] x [j0, j1] of element e's bounding box.
KOKKOS_INLINE_FUNCTION void element_cells(const CouplingMesh& m, int e, int& i0, int& i1, int& j0,
                                          int& j1) {
  double a = m.x(m.tri(e, 0), 0), b = a, c = m.x(m.tri(e, 0), 1), d = c;
  for (int k = 1; k < 3; ++k) {
    const double px = m.x(m.tri(e, k), 0), py = m.x(m.tri(e, k), 1);
    a = px < a ? px : a;
    b = px > b ? px : b;
    c = py < c ? py : c;
    d = py > d ? py : d;
  }
  auto cell = [](double v, double v0, double ih, int n) {
    const int i = int((v - v0) * ih);
    return i < 0 ? 0 : (i >= n ? n - 1 : i);
  };
  i0 = cell(a, m.x0, m.inv_h, m.nx);
  i1 = cell(b, m.x0, m.inv_h, m.nx);
  j0 = cell(c, m.y0, m.inv_h, m.ny);
  j1 = cell(d, m.y0, m.inv_h, m.ny);
}

// Bin grid of cell size h over the mesh bounding box; (cell, element) pairs for every
// cell an element's bounding box overlaps.
inline void build_mesh_search(CouplingMesh& m, double h) {
  auto x = m.x;
  double lo[2], hi[2];
  Kokkos::parallel_reduce(
      "Coupling::bounds", range_t(0, m.n_nodes),
      KOKKOS_LAMBDA(int n, double& a, double& b, double& c, double& d) {
        a = x(n, 0) < a ? x(n, 0) : a;
        b = x(n, 1) < b ? x(n, 1) : b;
        c = x(n, 0) > c ? x(n, 0) : c;
        d = x(n, 1) > d ? x(n, 1) : d;
      },
      Kokkos::Min<double>(lo[0]), Kokkos::Min<double>(lo[1]), Kokkos::Max<double>(hi[0]),
      Kokkos::Max<double>(hi[1]));
  m.x0 = lo[0];
  m.y0 = lo[1];
  m.inv_h = 1.0 / h;
  m.nx = int((hi[0] - lo[0]) / h) + 1;
  m.ny = int((hi[1] - lo[1]) / h) + 1;
  const CouplingMesh mc = m;
  const int ny = m.ny;
  int_v start("Coupling::pair_start", m.n_tri + 1);
  const int total = exclusive_scan(
      "Coupling::pair_count", m.n_tri, start, KOKKOS_LAMBDA(int e) {
        int i0, i1, j0, j1;
        element_cells(mc, e, i0, i1, j0, j1);
        return (i1 - i0 + 1) * (j1 - j0 + 1);
      });
  int_v cell("Coupling::pair_cell", total), elem("Coupling::pair_elem", total);
  Kokkos::parallel_for(
      "Coupling::pair_fill", range_t(0, m.n_tri), KOKKOS_LAMBDA(int e) {
        int i0, i1, j0, j1, k = start(e);
        element_cells(mc, e, i0, i1, j0, j1);
        for (int i = i0; i <= i1; ++i)
          for (int j = j0; j <= j1; ++j, ++k) {
            cell(k) = i * ny + j;
            elem(k) = e;
          }
      });
  Rows r = rows_by_key(cell, m.nx * ny);
  // Pairs are in element order, so replacing pair ids by element ids keeps rows ascending.
  Kokkos::parallel_for(
      "Coupling::pair_elements", range_t(0, total),
      KOKKOS_LAMBDA(int k) { r.item(k) = elem(r.item(k)); });
  m.cell_elems = r;
}

// Barycentric weights of (px, py) in element e.
KOKKOS_INLINE_FUNCTION void barycentric(const CouplingMesh& m, int e, double px, double py,
                                        double* w) {
  const int a = m.tri(e, 0);
  const double x0[2] = {m.x(a, 0), m.x(a, 1)};
  const double b1[2] = {m.grad(e, 0), m.grad(e, 1)}, b2[2] = {m.grad(e, 2), m.grad(e, 3)};
  p1_barycentric(x0, b1, b2, px, py, w);
}

}  // namespace talus
