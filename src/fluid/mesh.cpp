// gmsh meshes for the fluid: rectangles (optionally transfinite, optionally with a
// refinement box), the Schafer-Turek channel with a cylinder, or a .msh file.
#include "fluid/mesh.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "core/built.hpp"

namespace talus::fluid {

int Mesh::group(const std::string& name) const {
  for (size_t g = 0; g < group_names.size(); ++g)
    if (group_names[g] == name) return static_cast<int>(g);
  return -1;
}

std::vector<long long> Mesh::group_nodes(int g) const {
  std::vector<long long> n(group_edges.at(g));
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

int Mesh::owner_of_node(long long n) const {
  auto it = std::upper_bound(owned_begin.begin(), owned_begin.end(), n);
  return static_cast<int>(it - owned_begin.begin()) - 1;
}

int Mesh::owner_of_triangle(long long t) const {
  long long lo = std::min({tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]});
  return owner_of_node(lo);
}

namespace {

// gmsh Box field: v_in inside box (xmin ymin xmax ymax), growing linearly with the distance
// from it to v_out at `thickness`.
int box_field(const double* box, double v_in, double v_out, double thickness) {
  namespace field = gmsh::model::mesh::field;
  int f = field::add("Box");
  field::setNumber(f, "VIn", v_in);
  field::setNumber(f, "VOut", v_out);
  field::setNumber(f, "XMin", box[0]);
  field::setNumber(f, "YMin", box[1]);
  field::setNumber(f, "XMax", box[2]);
  field::setNumber(f, "YMax", box[3]);
  field::setNumber(f, "Thickness", thickness);
  return f;
}

// The size fields of an unstructured rectangle: refine_h in refine_box, and/or h in fine_box
// growing to h_far; none leaves gmsh's uniform size h (from the corner points).
void add_size_fields(const MeshSpec& s) {
  namespace field = gmsh::model::mesh::field;
  std::vector<double> fields;
  // The refinement fades into the largest size, so that Min leaves the grading alone.
  const double coarsest = std::max(s.h, s.h_far);
  if (s.refine_h > 0.0) fields.push_back(box_field(s.refine_box, s.refine_h, coarsest, 4.0 * s.h));
  if (s.h_far > 0.0) fields.push_back(box_field(s.fine_box, s.h, s.h_far, s.grow_length));
  if (fields.empty()) return;
  int f = static_cast<int>(fields[0]);
  if (fields.size() > 1) {
    f = field::add("Min");
    field::setNumbers(f, "FieldsList", fields);
  }
  field::setAsBackgroundMesh(f);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
}

void add_rectangle(const MeshSpec& s) {
  namespace geo = gmsh::model::geo;
  const double x0 = s.origin[0], y0 = s.origin[1], lx = s.size[0], ly = s.size[1];
  int p1 = geo::addPoint(x0, y0, 0, s.h), p2 = geo::addPoint(x0 + lx, y0, 0, s.h);
  int p3 = geo::addPoint(x0 + lx, y0 + ly, 0, s.h), p4 = geo::addPoint(x0, y0 + ly, 0, s.h);
  int bottom = geo::addLine(p1, p2), right = geo::addLine(p2, p3);
  int top = geo::addLine(p3, p4), left = geo::addLine(p4, p1);
  int loop = geo::addCurveLoop({bottom, right, top, left});
  int surf = geo::addPlaneSurface({loop});
  if (s.structured) {
    const char* kind = s.grading != 1.0 ? "Bump" : "Progression";
    geo::mesh::setTransfiniteCurve(bottom, s.cells[0] + 1, kind, s.grading);
    geo::mesh::setTransfiniteCurve(top, s.cells[0] + 1, kind, s.grading);
    geo::mesh::setTransfiniteCurve(right, s.cells[1] + 1, kind, s.grading);
    geo::mesh::setTransfiniteCurve(left, s.cells[1] + 1, kind, s.grading);
    geo::mesh::setTransfiniteSurface(surf, s.arrangement);
  }
  geo::synchronize();
  const std::pair<int, const char*> sides[] = {
      {bottom, "bottom"}, {right, "right"}, {top, "top"}, {left, "left"}};
  for (auto& [c, name] : sides)
    gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {c}), name);
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {surf}), "fluid");
  if (!s.structured) add_size_fields(s);
}

// Schafer & Turek (1996): channel [x0, x0+L] x [y0, y0+H] minus a disk.
void add_channel_cylinder(const MeshSpec& s) {
  namespace geo = gmsh::model::geo;
  const double x0 = s.origin[0], y0 = s.origin[1], lx = s.size[0], ly = s.size[1];
  const double cx = s.cylinder_center[0], cy = s.cylinder_center[1], r = s.cylinder_radius;
  int p1 = geo::addPoint(x0, y0, 0), p2 = geo::addPoint(x0 + lx, y0, 0);
  int p3 = geo::addPoint(x0 + lx, y0 + ly, 0), p4 = geo::addPoint(x0, y0 + ly, 0);
  int bottom = geo::addLine(p1, p2), outlet = geo::addLine(p2, p3);
  int top = geo::addLine(p3, p4), inlet = geo::addLine(p4, p1);
  int c = geo::addPoint(cx, cy, 0);
  int q[4] = {geo::addPoint(cx + r, cy, 0), geo::addPoint(cx, cy + r, 0),
              geo::addPoint(cx - r, cy, 0), geo::addPoint(cx, cy - r, 0)};
  std::vector<int> arcs;
  for (int k = 0; k < 4; ++k) arcs.push_back(geo::addCircleArc(q[k], c, q[(k + 1) % 4]));
  int outer = geo::addCurveLoop({bottom, outlet, top, inlet});
  int hole = geo::addCurveLoop(arcs);
  int surf = geo::addPlaneSurface({outer, hole});
  geo::synchronize();
  auto phys = [](int dim, std::vector<int> tags, const char* name) {
    gmsh::model::setPhysicalName(dim, gmsh::model::addPhysicalGroup(dim, tags), name);
  };
  phys(1, {inlet}, "inlet");
  phys(1, {outlet}, "outlet");
  phys(1, {bottom, top}, "walls");
  phys(1, arcs, "cylinder");
  phys(2, {surf}, "fluid");
  // Size grows linearly with the distance to the cylinder surface, capped at h.
  namespace field = gmsh::model::mesh::field;
  int f = field::add("MathEval");
  std::ostringstream expr;
  expr.precision(17);
  expr << "Min(" << s.h << ", " << s.cylinder_h << " + " << s.growth << " * Max(0, Sqrt((x - " << cx
       << ")^2 + (y - " << cy << ")^2) - " << r << "))";
  field::setString(f, "F", expr.str());
  field::setAsBackgroundMesh(f);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
}

// Nodes, triangles and boundary edges per named physical group of the current model.
Mesh extract_mesh() {
  Mesh m;
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  std::map<std::size_t, long long> index;
  for (size_t i = 0; i < tags.size(); ++i) index[tags[i]] = static_cast<long long>(i);
  m.x.resize(2 * tags.size());
  for (size_t i = 0; i < tags.size(); ++i) {
    m.x[2 * i] = coord[3 * i];
    m.x[2 * i + 1] = coord[3 * i + 1];
  }
  std::vector<std::size_t> etags, enodes;
  gmsh::model::mesh::getElementsByType(2, etags, enodes, -1);
  if (etags.empty()) throw std::runtime_error("fluid mesh: no 3-node triangles");
  m.tri.resize(enodes.size());
  for (size_t i = 0; i < enodes.size(); ++i) m.tri[i] = index.at(enodes[i]);
  // Orient every triangle counter-clockwise; a flat one (a gmsh file can hold it) has no
  // shape-function gradients: refused, relative to the mesh's extent.
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (size_t i = 0; 2 * i < m.x.size(); ++i)
    for (int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], m.x[2 * i + d]), hi[d] = std::max(hi[d], m.x[2 * i + d]);
  const double flat = 1e-14 * ((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]));
  for (size_t t = 0; t < etags.size(); ++t) {
    long long* n = &m.tri[3 * t];
    double ax = m.x[2 * n[1]] - m.x[2 * n[0]], ay = m.x[2 * n[1] + 1] - m.x[2 * n[0] + 1];
    double bx = m.x[2 * n[2]] - m.x[2 * n[0]], by = m.x[2 * n[2] + 1] - m.x[2 * n[0] + 1];
    if (!(std::fabs(ax * by - ay * bx) > flat))
      throw std::runtime_error("triangle " + std::to_string(etags[t]) + " has zero area (nodes " +
                               std::to_string(tags[n[0]]) + " " + std::to_string(tags[n[1]]) + " " +
                               std::to_string(tags[n[2]]) + ": repeated or in a line)");
    if (ax * by - ay * bx < 0) std::swap(n[1], n[2]);
  }
  // Keep only nodes of triangles (a geometry point such as a circle centre is a node too).
  {
    std::vector<long long> used(tags.size(), -1);
    long long k = 0;
    for (long long n : m.tri)
      if (used[n] < 0) used[n] = 0;
    std::vector<double> x;
    for (size_t i = 0; i < used.size(); ++i)
      if (used[i] == 0) {
        used[i] = k++;
        x.push_back(m.x[2 * i]);
        x.push_back(m.x[2 * i + 1]);
      }
    m.x.swap(x);
    for (auto& n : m.tri) n = used[n];
    for (auto& [tag, i] : index) i = used[i];
  }
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = "group" + std::to_string(tag);
    std::vector<int> ents;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, ents);
    std::vector<long long> edges;
    for (int e : ents) {
      std::vector<std::size_t> lt, ln;
      gmsh::model::mesh::getElementsByType(1, lt, ln, e);
      for (auto n : ln) {
        auto it = index.find(n);
        if (it == index.end() || it->second < 0)
          throw std::runtime_error("boundary group '" + name + "': node " + std::to_string(n) + " is on no triangle");
        edges.push_back(it->second);
      }
    }
    m.group_names.push_back(name);
    m.group_edges.push_back(edges);
  }
  return m;
}

}  // namespace

Mesh generate_mesh_gmsh(const MeshSpec& spec) {
  Mesh m;
  try {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    if (spec.type == "file") {
      if (!std::filesystem::exists(spec.file))
        throw std::runtime_error("fluid/mesh/file: no such file '" + spec.file + "'");
      gmsh::open(spec.file);
    } else {
      gmsh::model::add("talus_fluid");
      if (spec.type == "rectangle")
        add_rectangle(spec);
      else if (spec.type == "channel_cylinder")
        add_channel_cylinder(spec);
      else
        throw std::runtime_error("fluid mesh: unknown type '" + spec.type + "'");
      gmsh::model::mesh::generate(2);
    }
    m = extract_mesh();
    gmsh::finalize();
  } catch (const std::string& e) {  // gmsh 4.8 throws strings
    gmsh::finalize();
    throw std::runtime_error("gmsh: " + e);
  } catch (...) {
    gmsh::finalize();
    throw;
  }
  return m;
}

void partition_mesh(Mesh& m, int nranks) {
  const long long n = m.num_nodes();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (long long i = 0; i < n; ++i)
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], m.x[2 * i + d]);
      hi[d] = std::max(hi[d], m.x[2 * i + d]);
    }
  const int a = (hi[0] - lo[0] >= hi[1] - lo[1]) ? 0 : 1;  // sort along the longer axis
  std::vector<long long> order(n);
  std::iota(order.begin(), order.end(), 0LL);
  std::stable_sort(order.begin(), order.end(), [&](long long p, long long q) {
    double kp = m.x[2 * p + a], kq = m.x[2 * q + a];
    if (kp != kq) return kp < kq;
    return m.x[2 * p + 1 - a] < m.x[2 * q + 1 - a];
  });
  std::vector<long long> new_id(n);
  std::vector<double> x(2 * n);
  for (long long k = 0; k < n; ++k) {
    new_id[order[k]] = k;
    x[2 * k] = m.x[2 * order[k]];
    x[2 * k + 1] = m.x[2 * order[k] + 1];
  }
  m.x.swap(x);
  for (auto& t : m.tri) t = new_id[t];
  for (auto& g : m.group_edges)
    for (auto& e : g) e = new_id[e];
  m.owned_begin.resize(nranks + 1);
  for (int r = 0; r <= nranks; ++r) m.owned_begin[r] = (n * r) / nranks;
}

namespace {

template <class T>
void bcast_vector(std::vector<T>& v, MPI_Datatype type, MPI_Comm comm) {
  long long size = static_cast<long long>(v.size());
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, comm);
  v.resize(size);
  if (size > 0) MPI_Bcast(v.data(), static_cast<int>(size), type, 0, comm);
}

}  // namespace

Mesh build_mesh(const MeshSpec& spec, MPI_Comm comm) {
  ++built().meshes;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  Mesh m;
  std::string error;
  if (rank == 0) {
    try {
      m = generate_mesh_gmsh(spec);
      partition_mesh(m, size);
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  std::vector<char> err(error.begin(), error.end());
  bcast_vector(err, MPI_CHAR, comm);
  if (!err.empty()) throw std::runtime_error(std::string(err.begin(), err.end()));
  bcast_vector(m.x, MPI_DOUBLE, comm);
  bcast_vector(m.tri, MPI_LONG_LONG, comm);
  bcast_vector(m.owned_begin, MPI_LONG_LONG, comm);
  int ngroups = static_cast<int>(m.group_names.size());
  MPI_Bcast(&ngroups, 1, MPI_INT, 0, comm);
  m.group_names.resize(ngroups);
  m.group_edges.resize(ngroups);
  for (int g = 0; g < ngroups; ++g) {
    std::vector<char> name(m.group_names[g].begin(), m.group_names[g].end());
    bcast_vector(name, MPI_CHAR, comm);
    m.group_names[g] = std::string(name.begin(), name.end());
    bcast_vector(m.group_edges[g], MPI_LONG_LONG, comm);
  }
  return m;
}

MeshFileCheck check_mesh_file(const std::string& file) {
  MeshFileCheck c;
  if (!std::filesystem::is_regular_file(file)) {
    c.unreadable = "no such file";
    return c;
  }
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  try {
    gmsh::open(file);
    std::vector<int> types;
    gmsh::model::mesh::getElementTypes(types, 2);
    if (types.empty()) c.unreadable = "no 2-d elements in it";
  } catch (const std::string& e) {  // gmsh 4.8 throws strings
    c.unreadable = e;
  } catch (const std::exception& e) {
    c.unreadable = e.what();
  }
  if (c.unreadable.empty()) {
    try {
      c.groups = extract_mesh().group_names;
    } catch (const std::exception& e) {
      c.unsound = e.what();
    }
  }
  gmsh::finalize();
  return c;
}

}  // namespace talus::fluid
