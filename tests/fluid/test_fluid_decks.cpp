// The fluid decks of inputs/ load through the schema, translate into FluidConfig, and a
// fluid-only run writes its summary and an XDMF collection.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/deck.hpp"
#include "scenes/fluid_case.hpp"

using namespace talus;

namespace {
std::string input(const std::string& name) {
  return std::string(TALUS_SOURCE_DIR) + "/inputs/" + name;
}
}  // namespace

TEST(FluidDecks, EveryFluidDeckTranslates) {
  for (const char* name : {"fluid_poiseuille.yaml", "fluid_cavity.yaml", "fluid_kovasznay.yaml",
                           "fluid_cylinder.yaml", "fluid_rest.yaml"}) {
    Deck d = load_deck(input(name));
    fluid::FluidConfig c = fluid::config_from_deck(d);
    EXPECT_NE(c.case_name, "none") << name;
    EXPECT_FALSE(c.bcs.empty()) << name;
  }
  Deck cyl = load_deck(input("fluid_cylinder.yaml"));
  auto c = fluid::config_from_deck(cyl);
  EXPECT_EQ(c.mesh.type, "channel_cylinder");
  EXPECT_EQ(c.bcs.size(), 4u);
  EXPECT_EQ(c.bcs[2].profile, fluid::Profile::Parabolic);
  EXPECT_DOUBLE_EQ(c.bcs[2].velocity[0], 0.3);
  EXPECT_EQ(c.solver, "klu2");
  // Free sublists reach Belos as written in the deck.
  auto rest = fluid::config_from_deck(load_deck(input("fluid_rest.yaml")));
  EXPECT_DOUBLE_EQ(rest.belos.get<double>("Convergence Tolerance"), 1e-12);
  EXPECT_EQ(rest.pressure_form, fluid::PressureForm::Phase);
  EXPECT_EQ(rest.projection, fluid::SubscaleProjection::None);
  auto poiseuille = fluid::config_from_deck(load_deck(input("fluid_poiseuille.yaml")));
  EXPECT_EQ(poiseuille.projection, fluid::SubscaleProjection::Orthogonal);
}

// The backflow term came with its key, on by default: a run folder written before holds a
// deck without the key, and that run had no term. Its deck reads as backflow 0 (the key's
// `before` value), so a study reruns it instead of passing it as current; a deck that
// states the key is read as written.
TEST(FluidDecks, HeldDeckWithoutBackflowRanWithout) {
  std::ifstream in(input("fluid_rest.yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  const auto at = yaml.find("type: slip");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 10, "type: pressure");
  const Deck now = load_deck_text(yaml, "now.yaml");
  EXPECT_DOUBLE_EQ(now.num("fluid/bc/top/backflow"), 1.0);
  const auto changes = deck_changes(yaml, now, [](const std::string&) { return false; });
  ASSERT_EQ(changes.size(), 4u);  // every group of the held deck lacks the key
  EXPECT_EQ(changes[3], "key 'fluid/bc/top/backflow' was 0, now 1");
  std::string stated = yaml;
  for (const char* g : {"bottom:", "top:", "left:", "right:"}) {
    const auto p = stated.find(std::string("      ") + g);
    ASSERT_NE(p, std::string::npos) << g;
    stated.insert(stated.find('\n', p) + 1, "        backflow: 1.0\n");
  }
  EXPECT_TRUE(deck_changes(stated, now, [](const std::string&) { return false; }).empty());
}

TEST(FluidDecks, UnknownFluidKeyIsRejected) {
  EXPECT_THROW(load_deck_text("talus:\n  fluid:\n    viscosty: 1.0\n", "typo"), DeckError);
}

TEST(FluidDecks, PoiseuilleRunWritesSummaryAndXdmf) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // A fresh folder per run, made by rank 0 and shared with the others: the 1- and 2-thread
  // (and 1- and 2-rank) variants run at once under ctest -j.
  std::string pattern = std::filesystem::temp_directory_path().string() + "/talus_fluid_deck_XXXXXX";
  if (rank == 0 && !mkdtemp(pattern.data())) pattern.clear();
  int length = int(pattern.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD);
  pattern.resize(length);
  MPI_Bcast(pattern.data(), length, MPI_CHAR, 0, MPI_COMM_WORLD);
  ASSERT_FALSE(pattern.empty()) << "mkdtemp failed";
  const std::string dir = pattern;
  Deck d = load_deck(input("fluid_poiseuille.yaml"), {"fluid/mesh/cells=[16, 4]"});
  Output out(dir, rank == 0, true);
  fluid::run_case(d, out);
  out.flush();
  EXPECT_TRUE(out.summary().has("fluid.poiseuille.max_error"));
  if (rank == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/snapshots/fluid.xdmf"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/snapshots/fluid_mesh.h5"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/snapshots/fluid_000000.h5"));
    std::ifstream x(dir + "/snapshots/fluid.xdmf");
    std::stringstream ss;
    ss << x.rdbuf();
    EXPECT_NE(ss.str().find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(ss.str().find("porosity"), std::string::npos);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0) std::filesystem::remove_all(dir);
}
