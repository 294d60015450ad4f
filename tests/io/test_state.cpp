// The state description (kernels/types.hpp) and the checkpoint derived from it
// (io/state_h5.hpp): the datasets are the ones checkpoints have always held (so old ones
// still load), and a save then a load gives the state back bit for bit.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "grains/engine.hpp"
#include "io/state_h5.hpp"

namespace fs = std::filesystem;
using namespace talus;

namespace {

template <class S> std::vector<std::string> saved_paths() {
  std::vector<std::string> out;
  S().for_each_field([&](const Field& fl, const auto&) {
    if (fl.saved) out.push_back(h5::field_path<S>(fl));
  });
  return out;
}

// Every field's label, extent and bytes (host copy).
struct Image {
  std::string label;
  std::vector<size_t> extents;
  std::vector<char> bytes;
  bool operator==(const Image& o) const { return label == o.label && extents == o.extents && bytes == o.bytes; }
};
template <class S> std::map<std::string, Image> image(const S& s) {
  std::map<std::string, Image> out;
  s.for_each_field([&](const Field& fl, const auto& v) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    Image im{v.label(), {v.extent(0), v.extent(1)}, std::vector<char>(h.span() * sizeof(*h.data()))};
    if (!im.bytes.empty()) std::memcpy(im.bytes.data(), h.data(), im.bytes.size());
    out[fl.name] = im;
  });
  return out;
}

// A few grains fallen onto a floor for 20 steps, one fixed, one rotation-frozen, a gate removed.
void fall(Engine& e) {
  std::vector<BodySpec> bodies;
  for (int k = 0; k < 6; ++k) {
    BodySpec b;
    b.x = 0.004 * k;
    b.y = 0.003 + 0.0021 * (k % 2);
    b.angle = 0.3 * k;
    b.radii = {0.001, 0.001 + 0.0001 * k};
    b.fixed = k == 5;
    b.frozen = k == 4;
    bodies.push_back(b);
  }
  e.build(bodies, {{-0.01, 0, 0.04, 0}, {-0.01, 0, -0.01, 0.02, 1, true}});
  e.set_segment_active(1, false);
  Kokkos::deep_copy(e.disks.force, 1e-4);  // as the fluid leaves it
  for (int i = 0; i < 20; ++i) e.step(1e-3);
}

}  // namespace

// Checkpoints written by every talus so far hold exactly these datasets.
TEST(StateDescription, CheckpointDatasets) {
  EXPECT_EQ(saved_paths<Bodies>(),
            (std::vector<std::string>{"bodies/q", "bodies/v", "bodies/inv_mass", "bodies/inv_inertia", "bodies/mass",
                                      "bodies/inertia", "bodies/reach", "bodies/flags", "bodies/disk_begin"}));
  EXPECT_EQ(saved_paths<Disks>(),
            (std::vector<std::string>{"disks/body", "disks/offset", "disks/radius", "disks/material", "disks/force"}));
  EXPECT_EQ(saved_paths<Segments>(),
            (std::vector<std::string>{"segments/ends", "segments/material", "segments/active", "segments/gate"}));
}

TEST(StateDescription, AllocateLabelsEveryField) {
  Bodies b;
  allocate(b, 3);
  EXPECT_EQ(b.n, 3);
  b.for_each_field([&](const Field& fl, const auto& v) {
    EXPECT_EQ(v.label(), std::string("Bodies::") + fl.name);
    EXPECT_EQ(int(v.extent(0)), 3 + fl.extra);
  });
}

TEST(StateDescription, SaveLoadIsBitForBit) {
  Engine e{EngineSettings()};
  fall(e);
  fs::path p = fs::temp_directory_path() / ("talus_state_" + std::to_string(getpid()) + ".h5");
  {
    h5::File f(p.string(), true);
    h5::write_state(f, e.bodies, e.disks, e.segments);
    f.commit();
  }
  Bodies b;
  Disks d;
  Segments s;
  {
    h5::File f(p.string(), false);
    h5::read_state(f, b, d, s);
  }
  fs::remove(p);
  EXPECT_EQ(b.n, e.bodies.n);
  EXPECT_EQ(d.n, e.disks.n);
  EXPECT_EQ(s.n, e.segments.n);
  auto compare = [](const auto& loaded, const auto& saved) {
    auto in = image(loaded), out = image(saved);
    using S = std::decay_t<decltype(saved)>;
    saved.for_each_field([&](const Field& fl, const auto&) {
      if (fl.saved) {
        EXPECT_TRUE(in[fl.name] == out[fl.name]) << S::label << "::" << fl.name << " differs after a load";
      } else {  // derived: allocated, zeroed, recomputed by the caller
        EXPECT_EQ(in[fl.name].label, out[fl.name].label);
        EXPECT_EQ(in[fl.name].extents, out[fl.name].extents);
        EXPECT_EQ(in[fl.name].bytes, std::vector<char>(in[fl.name].bytes.size(), 0)) << fl.name;
      }
    });
  };
  compare(b, e.bodies);
  compare(d, e.disks);
  compare(s, e.segments);
}
