#pragma once
// Fluid-grain coupling kernels (physics.md, appendix eqs A1-A5): disk centres located in
// the P1 triangle mesh, nodal porosity, per-disk drag and pressure-gradient forces, and
// their reaction on the mesh nodes.
// Every nodal sum is a gather over compressed rows whose entries are in ascending index
// order (node -> elements, element -> disks), so results do not depend on the thread
// count: no float atomics anywhere.
#include <Kokkos_Sort.hpp>

#include "kernels/types.hpp"

namespace talus {

using tri_v = Kokkos::View<int* [3], device_t>;
using w3_v = Kokkos::View<double* [3], device_t>;

// BinSort operator for integer keys: bin = key (negative keys in the last bin), and
// entries of a bin kept in ascending index order, which makes every row deterministic.
struct KeyBinOp {
  int n = 1;
  template <class V>
  KOKKOS_INLINE_FUNCTION int bin(V& keys, const int& i) const {
    return keys(i) < 0 ? n : int(keys(i));
  }
  KOKKOS_INLINE_FUNCTION int max_bins() const { return n + 1; }
  template <class V, class I1, class I2>
  KOKKOS_INLINE_FUNCTION bool operator()(V&, I1& a, I2& b) const {
    return a < b;
  }
};

// Compressed rows: items of row r are item(begin(r)) ... item(begin(r) + count(r) - 1).
struct Rows {
  int_v begin, count, item;
};

// Rows of `keys` (one key per item, values in [0, nbins), negative: no row).
inline Rows rows_by_key(const int_v& keys, int nbins) {
  KeyBinOp op;
  op.n = nbins;
  Kokkos::BinSort<int_v, KeyBinOp, device_t, int> sorter(keys, op, true);
  sorter.create_permute_vector();
  Rows r;
  r.begin = sorter.get_bin_offsets();
  r.item = sorter.get_permute_vector();
  auto c = sorter.get_bin_count();
  r.count = int_v("Coupling::row_count", c.extent(0));
  Kokkos::deep_copy(r.count, c);
  return r;
}

// The P1 mesh as the coupling sees it, with a uniform bin grid over element bounding
// boxes for point location. Built once (the mesh does not move).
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
        const int a = tri(e, 0), b = tri(e, 1), c = tri(e, 2);
        const double ux = x(b, 0) - x(a, 0), uy = x(b, 1) - x(a, 1);
        const double vx = x(c, 0) - x(a, 0), vy = x(c, 1) - x(a, 1);
        const double j = ux * vy - uy * vx;  // twice the area
        area(e) = 0.5 * j;
        grad(e, 0) = vy / j;
        grad(e, 1) = -vx / j;
        grad(e, 2) = -uy / j;
        grad(e, 3) = ux / j;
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
  int total = 0;
  Kokkos::parallel_scan(
      "Coupling::pair_count", range_t(0, m.n_tri),
      KOKKOS_LAMBDA(int e, int& acc, bool final) {
        int i0, i1, j0, j1;
        element_cells(mc, e, i0, i1, j0, j1);
        if (final) start(e) = acc;
        acc += (i1 - i0 + 1) * (j1 - j0 + 1);
      },
      total);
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
  const double dx = px - m.x(a, 0), dy = py - m.x(a, 1);
  w[1] = m.grad(e, 0) * dx + m.grad(e, 1) * dy;
  w[2] = m.grad(e, 2) * dx + m.grad(e, 3) * dy;
  w[0] = 1.0 - w[1] - w[2];
}

// Where each disk centre lies: element (-1 outside the mesh), P1 weights, and the
// element -> disks rows (disks ascending).
struct DiskLocation {
  int_v elem;
  w3_v weight;
  Rows elem_disks;
};

// Returns the number of disks outside the mesh. A centre on an edge shared by two
// elements goes to the lower element id, whatever order the cell lists are in.
inline int locate_disks(const CouplingMesh& m, const Disks& d, DiskLocation& loc) {
  if (int(loc.elem.extent(0)) != d.n) {
    loc.elem = int_v("Coupling::disk_elem", d.n);
    loc.weight = w3_v("Coupling::disk_weight", d.n);
  }
  auto elem = loc.elem;
  auto wgt = loc.weight;
  auto x = d.x;
  const double eps = 1e-12;  // relative to the element: points on edges are inside
  int outside = 0;
  Kokkos::parallel_reduce(
      "Coupling::locate_disks", range_t(0, d.n),
      KOKKOS_LAMBDA(int i, int& out) {
        const double px = x(i, 0), py = x(i, 1);
        // Compare in floating point first: a grain far away must not overflow an int.
        const double fx = (px - m.x0) * m.inv_h, fy = (py - m.y0) * m.inv_h;
        int best = -1;
        double wb[3] = {0, 0, 0};
        if (fx >= 0 && fx < m.nx && fy >= 0 && fy < m.ny) {
          const int c = int(fx) * m.ny + int(fy);
          const auto& r = m.cell_elems;
          for (int k = r.begin(c); k < r.begin(c) + r.count(c); ++k) {
            const int e = r.item(k);
            double w[3];
            barycentric(m, e, px, py, w);
            if (w[0] >= -eps && w[1] >= -eps && w[2] >= -eps) {
              best = e;  // rows are ascending: the first hit is the lowest id
              for (int a = 0; a < 3; ++a) wb[a] = w[a];
              break;
            }
          }
        }
        elem(i) = best;
        for (int a = 0; a < 3; ++a) wgt(i, a) = wb[a];
        if (best < 0) ++out;
      },
      outside);
  loc.elem_disks = rows_by_key(elem, m.n_tri);
  return outside;
}

// Gather over node n's elements and their disks: visit(disk, weight of n).
template <class Visit>
KOKKOS_INLINE_FUNCTION void visit_node_disks(const CouplingMesh& m, const DiskLocation& loc, int n,
                                             Visit&& visit) {
  const auto& ne = m.node_elems;
  const auto& ed = loc.elem_disks;
  for (int k = ne.begin(n); k < ne.begin(n) + ne.count(n); ++k) {
    const int e = ne.item(k) / 3, slot = ne.item(k) % 3;
    for (int j = ed.begin(e); j < ed.begin(e) + ed.count(e); ++j) {
      const int i = ed.item(j);
      visit(i, loc.weight(i, slot));
    }
  }
}

// phi_n = 1 - sum_i w_n(i) pi r_i^2 / A_n, clamped to [phi_min, 1]; returns the number
// of clamped nodes. The solid area is conserved exactly when nothing is clamped:
// sum_n (1 - phi_n) A_n = sum_i pi r_i^2 (the weights of a disk sum to one).
inline int porosity(const CouplingMesh& m, const Disks& d, const DiskLocation& loc, double phi_min,
                    const real_v& phi) {
  auto radius = d.radius;
  auto na = m.node_area;
  int clamped = 0;
  Kokkos::parallel_reduce(
      "Coupling::porosity", range_t(0, m.n_nodes),
      KOKKOS_LAMBDA(int n, int& c) {
        double solid = 0;
        visit_node_disks(m, loc, n,
                         [&](int i, double w) { solid += w * M_PI * radius(i) * radius(i); });
        double p = 1.0 - solid / na(n);
        if (p < phi_min) {
          p = phi_min;
          ++c;
        }
        phi(n) = p > 1.0 ? 1.0 : p;
      },
      clamped);
  return clamped;
}

// Drag per unit depth on a disk of diameter dia (eq. A1 made dimensionally consistent in
// 2D): f = phi^-1.8 (1/2) rho C d |w| w, w = v/phi - u, C = (0.63 + 4.8/sqrt(Re))^2,
// Re = d rho phi |w| / eta. Written as C |w| = (0.63 sqrt|w| + 4.8 sqrt(eta/(d rho phi)))^2
// it is smooth at w = 0 (the Stokes-like limit 11.52 eta phi^-2.8 w) with no division.
// k_out (optional) receives the coefficient k of f = k w (semi-implicit drag on the fluid).
KOKKOS_INLINE_FUNCTION void drag_force(double rho, double eta, double dia, double phi, double wx,
                                       double wy, double* f, double* k_out = nullptr) {
  const double s =
      Kokkos::Experimental::sqrt(Kokkos::Experimental::sqrt(wx * wx + wy * wy));  // sqrt|w|
  const double b = 0.63 * s + 4.8 * Kokkos::Experimental::sqrt(eta / (dia * rho * phi));
  const double k = Kokkos::Experimental::pow(phi, -1.8) * 0.5 * rho * dia * b * b;
  f[0] = k * wx;
  f[1] = k * wy;
  if (k_out) *k_out = k;
}

// Nodal fields the forces read: superficial velocity, pressure, porosity.
struct NodalFluid {
  vec2_v v;
  real_v p;
  real_v phi;
};

struct FluidProps {
  double rho = 1000, eta = 1e-3;
};

// Per-disk drag coefficient k (f_d = k w) and centre velocity, for the fluid's
// semi-implicit drag.
struct DiskDrag {
  real_v k;
  vec2_v u;
};

// Per-disk drag (at the interpolated v/phi and phi) and pressure-gradient force
// -pi r^2 grad p (grad p constant on the element). Disks outside the mesh get none.
// phi_disk receives the interpolated porosity (diagnostics, tests); dd (if allocated)
// the drag coefficient and the disk-centre velocity.
inline void disk_forces(const CouplingMesh& m, const Bodies& b, const Disks& d,
                        const DiskLocation& loc, const NodalFluid& fl, FluidProps props,
                        const vec2_v& drag, const vec2_v& pressure, const real_v& phi_disk,
                        DiskDrag dd = DiskDrag()) {
  const bool keep = dd.k.extent(0) > 0;
  auto q = b.q, bv = b.v;
  auto body = d.body;
  auto x = d.x;
  auto radius = d.radius;
  auto elem = loc.elem;
  auto wgt = loc.weight;
  Kokkos::parallel_for(
      "Coupling::disk_forces", range_t(0, d.n), KOKKOS_LAMBDA(int i) {
        const int e = elem(i);
        if (e < 0) {
          drag(i, 0) = drag(i, 1) = pressure(i, 0) = pressure(i, 1) = phi_disk(i) = 0.0;
          if (keep) dd.k(i) = dd.u(i, 0) = dd.u(i, 1) = 0.0;
          return;
        }
        double vx = 0, vy = 0, phi = 0, gpx = 0, gpy = 0;
        for (int a = 0; a < 3; ++a) {
          const int n = m.tri(e, a);
          vx += wgt(i, a) * fl.v(n, 0);
          vy += wgt(i, a) * fl.v(n, 1);
          phi += wgt(i, a) * fl.phi(n);
        }
        // grad p = sum_a p_a grad N_a, grad N_0 = -(grad N_1 + grad N_2).
        const double p0 = fl.p(m.tri(e, 0)), p1 = fl.p(m.tri(e, 1)), p2 = fl.p(m.tri(e, 2));
        gpx = (p1 - p0) * m.grad(e, 0) + (p2 - p0) * m.grad(e, 2);
        gpy = (p1 - p0) * m.grad(e, 1) + (p2 - p0) * m.grad(e, 3);
        // Velocity of the disk centre: body velocity plus omega x lever arm.
        const int k = body(i);
        const double rx = x(i, 0) - q(k, 0), ry = x(i, 1) - q(k, 1);
        const double ux = bv(k, 0) - bv(k, 2) * ry, uy = bv(k, 1) + bv(k, 2) * rx;
        double f[2], kd = 0;
        drag_force(props.rho, props.eta, 2 * radius(i), phi, vx / phi - ux, vy / phi - uy, f, &kd);
        if (keep) {
          dd.k(i) = kd;
          dd.u(i, 0) = ux;
          dd.u(i, 1) = uy;
        }
        drag(i, 0) = f[0];
        drag(i, 1) = f[1];
        const double vol = M_PI * radius(i) * radius(i);
        pressure(i, 0) = -vol * gpx;
        pressure(i, 1) = -vol * gpy;
        phi_disk(i) = phi;
      });
}

// Reaction on the fluid as a nodal force density (N/m^3 per unit depth):
// s_n = -sum_i w_n(i) (c1 f1_i + c2 f2_i) / A_n, so sum_n s_n A_n = -sum_i (c1 f1_i + c2 f2_i).
inline void reaction(const CouplingMesh& m, const DiskLocation& loc, const vec2_v& f1, double c1,
                     const vec2_v& f2, double c2, const vec2_v& source) {
  auto na = m.node_area;
  Kokkos::parallel_for(
      "Coupling::reaction", range_t(0, m.n_nodes), KOKKOS_LAMBDA(int n) {
        double sx = 0, sy = 0;
        visit_node_disks(m, loc, n, [&](int i, double w) {
          sx += w * (c1 * f1(i, 0) + c2 * f2(i, 0));
          sy += w * (c1 * f1(i, 1) + c2 * f2(i, 1));
        });
        source(n, 0) = -sx / na(n);
        source(n, 1) = -sy / na(n);
      });
}

// Semi-implicit drag on the fluid: K_n = sum_i w_n(i) k_i / A_n and the k-weighted grain
// velocity U_n, so that K_n (U_n - v_n/phi_n) is the nodal density of sum_i k_i (u_i - v/phi).
inline void drag_to_nodes(const CouplingMesh& m, const DiskLocation& loc, const DiskDrag& dd,
                          const real_v& K, const vec2_v& U) {
  auto na = m.node_area;
  Kokkos::parallel_for(
      "Coupling::drag_to_nodes", range_t(0, m.n_nodes), KOKKOS_LAMBDA(int n) {
        double k = 0, ux = 0, uy = 0;
        visit_node_disks(m, loc, n, [&](int i, double w) {
          k += w * dd.k(i);
          ux += w * dd.k(i) * dd.u(i, 0);
          uy += w * dd.k(i) * dd.u(i, 1);
        });
        K(n) = k / na(n);
        U(n, 0) = k > 0 ? ux / k : 0.0;
        U(n, 1) = k > 0 ? uy / k : 0.0;
      });
}

// out = a + b (per disk: the total fluid force handed to the grain engine).
inline void add_forces(const vec2_v& a, const vec2_v& b, const vec2_v& out) {
  Kokkos::parallel_for(
      "Coupling::add_forces", range_t(0, int(out.extent(0))), KOKKOS_LAMBDA(int i) {
        out(i, 0) = a(i, 0) + b(i, 0);
        out(i, 1) = a(i, 1) + b(i, 1);
      });
}

}  // namespace talus
