// Snapshots: HDF5 + an XDMF temporal collection ParaView opens (checkpoints: sim/checkpoint.cpp).
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/deck.hpp"
#include "io/h5.hpp"
#include "io/xdmf.hpp"
#include "sim/simulation.hpp"

namespace talus {

void Simulation::write_grain_snapshot() {
  if (!out.writer()) return;
  const auto hd = host_copy(engine.disks);
  const auto hb = host_copy(engine.bodies);
  const auto& x = hd.x;
  const auto& r = hd.radius;
  const auto& body = hd.body;
  const auto &q = hb.q, &v = hb.v;
  const size_t nd = hd.n, nb = hb.n;
  std::vector<double> dxyz(3 * nd), dvel(3 * nd), dspeed(nd), drad(nd), gxyz(3 * nb), gvel(3 * nb), gang(nb);
  std::vector<int> dbody(nd);
  for (size_t i = 0; i < nd; ++i) {
    int k = body(i);
    double rx = x(i, 0) - q(k, 0), ry = x(i, 1) - q(k, 1);
    dxyz[3 * i] = x(i, 0);
    dxyz[3 * i + 1] = x(i, 1);
    dvel[3 * i] = v(k, 0) - v(k, 2) * ry;
    dvel[3 * i + 1] = v(k, 1) + v(k, 2) * rx;
    dspeed[i] = std::hypot(dvel[3 * i], dvel[3 * i + 1]);
    drad[i] = r(i);
    dbody[i] = k;
  }
  for (size_t k = 0; k < nb; ++k) {
    gxyz[3 * k] = q(k, 0);
    gxyz[3 * k + 1] = q(k, 1);
    gvel[3 * k] = v(k, 0);
    gvel[3 * k + 1] = v(k, 1);
    gvel[3 * k + 2] = v(k, 2);
    gang[k] = q(k, 2);
  }
  char name[64];
  std::snprintf(name, sizeof name, "grains_%06d.h5", snapshot_index_);
  std::filesystem::create_directories(out.path("snapshots"));
  const bool with_contacts = deck.flag("run/snapshot_contacts");
  std::vector<double> cxyz;
  std::vector<double> cforce;
  if (with_contacts) {
    const auto& c = engine.contacts;
    auto cb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.body);
    auto R = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.impulse);
    auto ab = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.arm_b);
    for (int k = 0; k < c.n; ++k) {
      int a = cb(k, 0), bb = cb(k, 1);
      double px = q(bb, 0) + ab(k, 0), py = q(bb, 1) + ab(k, 1);
      double ax = a >= 0 ? q(a, 0) : px, ay = a >= 0 ? q(a, 1) : py;
      cxyz.insert(cxyz.end(), {ax, ay, 0.0, q(bb, 0), q(bb, 1), 0.0});
      cforce.push_back(R(k, 0) / dt);
    }
  }
  h5::write_atomic(out.path(std::string("snapshots/") + name), [&](h5::File& f) {
    f.attr("time", time);
    f.group("disks");
    f.group("grains");
    f.write("disks/xyz", dxyz.data(), {nd, 3});
    f.write("disks/velocity", dvel.data(), {nd, 3});
    f.write("disks/speed", dspeed.data(), {nd});
    f.write("disks/radius", drad.data(), {nd});
    f.write("disks/body", dbody.data(), {nd});
    f.write("grains/xyz", gxyz.data(), {nb, 3});
    f.write("grains/velocity", gvel.data(), {nb, 3});
    f.write("grains/angle", gang.data(), {nb});
    if (with_contacts) {
      f.group("contacts");
      size_t nc = cforce.size();
      f.write("contacts/xyz", cxyz.data(), {2 * nc, 3});
      f.write("contacts/normal_force", cforce.data(), {nc});
    }
  });
  using xdmf::attribute, xdmf::item;
  const std::string node = "Center=\"Node\"";
  std::ostringstream g;
  g << "    <Grid Name=\"disks\" GridType=\"Uniform\">\n      <Time Value=\"" << time << "\"/>\n"
    << "      " << xdmf::topology("Polyvertex", nd) << "\n"
    << "      " << xdmf::geometry_xyz(item(name, "/disks/xyz", nd, 3)) << "\n"
    << "      " << attribute("radius", node, item(name, "/disks/radius", nd, 1)) << "\n"
    << "      " << attribute("speed", node, item(name, "/disks/speed", nd, 1)) << "\n"
    << "      " << attribute("velocity", node + " AttributeType=\"Vector\"", item(name, "/disks/velocity", nd, 3)) << "\n"
    << "      " << attribute("body", node, item(name, "/disks/body", nd, 1, xdmf::Number::i32)) << "\n"
    << "    </Grid>\n";
  xdmf_ += g.str();
  const std::string doc = xdmf::temporal_collection("grains", xdmf_);
  write_atomic(out.path("snapshots/grains.xdmf"), doc);
  ++snapshot_index_;
}

}  // namespace talus
