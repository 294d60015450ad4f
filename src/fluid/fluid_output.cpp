// HDF5 + XDMF snapshots of the fluid.
#include "fluid/fluid_output.hpp"

#include "io/atomic.hpp"
#include "io/xdmf.hpp"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace talus::fluid {

static void write_h5(const std::string& tmp, const std::vector<H5Dataset>& sets) {
  hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("HDF5: cannot create " + tmp);
  for (const auto& s : sets) {
    hsize_t dims[2] = {static_cast<hsize_t>(s.rows), static_cast<hsize_t>(s.cols)};
    hid_t space = H5Screate_simple(s.cols > 1 ? 2 : 1, dims, nullptr);
    const bool is_int = !s.ints.empty();
    hid_t type = is_int ? H5T_NATIVE_LLONG : H5T_NATIVE_DOUBLE;
    hid_t d = H5Dcreate2(f, s.name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    herr_t rc = is_int ? H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.ints.data())
                       : H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.real.data());
    H5Dclose(d);
    H5Sclose(space);
    if (rc < 0) {
      H5Fclose(f);
      throw std::runtime_error("HDF5: cannot write " + s.name + " in " + tmp);
    }
  }
  H5Fclose(f);
}

void write_h5_atomic(const std::string& path, const std::vector<H5Dataset>& sets) {
  write_atomic_with(path, [&](const std::string& tmp) { write_h5(tmp, sets); });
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
