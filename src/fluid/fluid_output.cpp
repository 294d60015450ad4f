// HDF5 + XDMF snapshots of the fluid.
#include "fluid/fluid_output.hpp"

#include "io/atomic.hpp"
#include "io/h5.hpp"
#include "io/xdmf.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace talus::fluid {

void write_h5_atomic(const std::string& path, const std::vector<H5Dataset>& sets) {
  h5::write_atomic(path, [&](h5::File& f) {
    for (const auto& s : sets) {
      std::vector<hsize_t> dims{hsize_t(s.rows)};
      if (s.cols > 1) dims.push_back(hsize_t(s.cols));
      if (!s.ints.empty()) f.write(s.name, s.ints.data(), dims);
      else f.write(s.name, s.real.data(), dims);
    }
  });
}

namespace {
std::string snapshot_name(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "fluid_%06d.h5", k);
  return name;
}
}  // namespace

void SnapshotWriter::resume(const std::vector<double>& times) {
  times_.clear();
  files_.clear();
  for (double t : times) {
    files_.push_back(snapshot_name(count()));
    times_.push_back(t);
  }
}

void SnapshotWriter::write(const FluidSolver& solver, double time) {
  const auto sol = solver.gather_solution();
  const auto phi = solver.gather_porosity();
  if (!out_.writer()) return;
  const Mesh& m = solver.mesh();
  const long long nn = m.num_nodes(), nt = m.num_triangles();
  std::filesystem::create_directories(out_.path("snapshots"));
  if (!mesh_written_) {
    H5Dataset nodes{"nodes", std::vector<double>(3 * nn, 0.0), {}, nn, 3};
    for (long long i = 0; i < nn; ++i) {
      nodes.real[3 * i] = m.x[2 * i];
      nodes.real[3 * i + 1] = m.x[2 * i + 1];
    }
    H5Dataset tri{"triangles", {}, m.tri, nt, 3};
    write_h5_atomic(out_.path("snapshots/fluid_mesh.h5"), {nodes, tri});
    mesh_written_ = true;
    nodes_ = nn;
    triangles_ = nt;
  }
  const std::string name = snapshot_name(count());
  H5Dataset vel{"velocity", std::vector<double>(3 * nn, 0.0), {}, nn, 3};
  H5Dataset p{"pressure", std::vector<double>(nn), {}, nn, 1};
  H5Dataset por{"porosity", phi, {}, nn, 1};
  for (long long i = 0; i < nn; ++i) {
    vel.real[3 * i] = sol[kDofs * i];
    vel.real[3 * i + 1] = sol[kDofs * i + 1];
    p.real[i] = sol[kDofs * i + 2];
  }
  write_h5_atomic(out_.path("snapshots/" + name), {vel, p, por});
  times_.push_back(time);
  files_.push_back(name);

  using xdmf::attribute, xdmf::item;
  const std::string scalar = "AttributeType=\"Scalar\" Center=\"Node\"";
  std::ostringstream x;
  x.precision(17);
  for (size_t k = 0; k < times_.size(); ++k) {
    const std::string& f = files_[k];
    x << "   <Grid Name=\"step" << k << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << times_[k] << "\"/>\n"
      << "    " << xdmf::topology("Triangle", triangles_, item("fluid_mesh.h5", "/triangles", triangles_, 3, xdmf::Number::i64)) << "\n"
      << "    " << xdmf::geometry_xyz(item("fluid_mesh.h5", "/nodes", nodes_, 3)) << "\n"
      << "    " << attribute("velocity", "AttributeType=\"Vector\" Center=\"Node\"", item(f, "/velocity", nodes_, 3)) << "\n"
      << "    " << attribute("pressure", scalar, item(f, "/pressure", nodes_, 1)) << "\n"
      << "    " << attribute("porosity", scalar, item(f, "/porosity", nodes_, 1)) << "\n"
      << "   </Grid>\n";
  }
  out_.write("snapshots/fluid.xdmf", xdmf::temporal_collection("fluid", x.str()));
}

}  // namespace talus::fluid
