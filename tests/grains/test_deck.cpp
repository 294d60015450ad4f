// Deck validation: defaults, overrides, errors that name the key.
#include <gtest/gtest.h>

#include "core/deck.hpp"
#include "core/presets.hpp"
#include "scenes/column/column.hpp"

namespace talus {
namespace {

TEST(Deck, DefaultsAreFilledAndOverridesApply) {
  auto d = load_deck_text("talus:\n  nscd:\n    dt: 2.0e-4\n", "mem.yaml", {"column/aspect_ratio=4"});
  EXPECT_DOUBLE_EQ(d.num("nscd/dt"), 2e-4);
  EXPECT_DOUBLE_EQ(d.num("nscd/tol"), 1e-6);
  EXPECT_DOUBLE_EQ(d.num("column/aspect_ratio"), 4.0);
  EXPECT_EQ(d.text("nscd/solver"), "gauss_seidel");
  EXPECT_FALSE(d.has("fluid"));  // optional sections stay absent
  auto g = d.array("physics/gravity");
  ASSERT_EQ(g.size(), 2u);
  EXPECT_DOUBLE_EQ(g[1], -9.81);
}

TEST(Deck, IntegerWhereANumberIsExpectedIsAccepted) {
  auto d = load_deck_text("talus:\n  column:\n    aspect_ratio: 2\n", "mem.yaml");
  EXPECT_DOUBLE_EQ(d.num("column/aspect_ratio"), 2.0);
}

void expect_error(const std::string& yaml, const std::string& needle) {
  try {
    load_deck_text(yaml, "bad.yaml");
    FAIL() << "accepted: " << yaml;
  } catch (const DeckError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find(needle), std::string::npos) << m;
  }
}

TEST(Deck, ErrorsNameTheFileAndTheKey) {
  expect_error("talus:\n  nscd:\n    tolerance: 1.0e-6\n", "did you mean 'nscd/tol'");
  expect_error("talus:\n  nscd:\n    dt: -1.0\n", "nscd/dt");
  expect_error("talus:\n  nscd:\n    solver: sor\n", "nscd/solver");
  expect_error("talus:\n  physics:\n    gravity: [0.0, -9.81, 0.0]\n", "physics/gravity");
  expect_error("talus:\n  scene:\n    kind: bodies\n    bodies:\n      b:\n        radius: 0.01\n",
               "scene/bodies/b/position");
  expect_error("talus:\n  run:\n    seed: 1.5\n", "run/seed");
}

// A byte-order mark and CRLF line ends are accepted and change nothing: the resolved
// deck is the same text, quoted strings and lists included.
TEST(Deck, ByteOrderMarkAndCrlfLoadAsWithout) {
  const std::string lf =
      "# comment\ntalus:\n  run:\n    title: 'a b'\n    seed: 7\n  physics:\n    gravity: [0.0, -9.0]\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string plain = deck_to_yaml(load_deck_text(lf, "lf.yaml"));
  EXPECT_EQ(deck_to_yaml(load_deck_text(crlf, "crlf.yaml")), plain);
  EXPECT_EQ(deck_to_yaml(load_deck_text("\xEF\xBB\xBF" + lf, "bom.yaml")), plain);
  EXPECT_EQ(deck_to_yaml(load_deck_text("\xEF\xBB\xBF" + crlf, "bom_crlf.yaml")), plain);
  EXPECT_EQ(load_deck_text(crlf, "crlf.yaml").text("run/title"), "a b");
  EXPECT_EQ(load_deck_text(crlf, "crlf.yaml").array("physics/gravity")[1], -9.0);
}

TEST(Deck, DefaultsTextIsAValidDeck) {
  auto d = load_deck_text(schema_to_yaml(), "defaults.yaml");
  EXPECT_DOUBLE_EQ(d.num("column/width"), 0.29);
}

// run/accuracy: a preset fills the keys the deck leaves unset; explicit keys win; the sample
// is still made with the tolerance it would have had.
TEST(Presets, FillUnsetKeysAndPinThePreparationTolerance) {
  auto d = load_deck_text("talus:\n  run:\n    accuracy: accurate\n", "mem.yaml");
  EXPECT_DOUBLE_EQ(d.num("nscd/tol"), 1e-7);
  EXPECT_DOUBLE_EQ(d.num("nscd/overlap_projection"), 0.002);
  EXPECT_DOUBLE_EQ(d.num("column/preparation_tol"), 1e-6);  // the default nscd/tol
  auto b = load_deck_text("talus:\n  run:\n    accuracy: balanced\n", "mem.yaml");
  EXPECT_DOUBLE_EQ(b.num("nscd/tol"), 1e-6);
  EXPECT_DOUBLE_EQ(b.num("nscd/overlap_projection"), 0.005);
  EXPECT_DOUBLE_EQ(b.num("column/preparation_tol"), 0.0);  // tol unmoved: nothing to pin
}

TEST(Presets, ExplicitKeysAndOverridesWin) {
  auto d = load_deck_text("talus:\n  run:\n    accuracy: fast\n  nscd:\n    tol: 3.0e-6\n", "mem.yaml",
                          {"nscd/overlap_projection=0.01"});
  EXPECT_DOUBLE_EQ(d.num("nscd/tol"), 3e-6);
  EXPECT_DOUBLE_EQ(d.num("nscd/overlap_projection"), 0.01);
  EXPECT_DOUBLE_EQ(d.num("column/preparation_tol"), 0.0);
  auto o = load_deck_text("talus:\n  nscd:\n    tol: 2.0e-6\n", "mem.yaml", {"run/accuracy=fast"});
  EXPECT_DOUBLE_EQ(o.num("nscd/tol"), 2e-6);  // given in the deck: the preset from --set does not move it
  EXPECT_DOUBLE_EQ(o.num("nscd/overlap_projection"), 0.005);
}

TEST(Presets, NoneIsTheDefaultsAndEveryPresetIsValid) {
  auto base = load_deck_text("talus:\n  run:\n    seed: 1\n", "mem.yaml");
  auto none = load_deck_text("talus:\n  run:\n    accuracy: none\n", "mem.yaml");
  EXPECT_EQ(deck_to_yaml(none).size(), deck_to_yaml(base).size());
  EXPECT_DOUBLE_EQ(none.num("nscd/overlap_projection"), 0.0);
  ASSERT_GE(accuracy_presets().size(), 4u);
  for (const auto& p : accuracy_presets()) {
    auto d = load_deck_text("talus:\n  run:\n    accuracy: " + p.name + "\n", "mem.yaml");
    for (const auto& [key, value] : p.keys) EXPECT_DOUBLE_EQ(d.num(key), std::stod(value)) << p.name << " " << key;
  }
  expect_error("talus:\n  run:\n    accuracy: best\n", "run/accuracy");
}

// Momentum changes the preparation's trajectory only when the preparation takes the deck's
// solver: then it is in the sample key; the legacy preparation turns it off and shares the sample.
TEST(SampleKey, HoldsTheAccelerationOfAnNscdPreparationOnly) {
  const std::string deck = std::string(TALUS_SOURCE_DIR) + "/inputs/dry/column_a1.yaml";
  const std::string acc = "nscd/acceleration=nesterov";
  EXPECT_EQ(sample_key(load_deck(deck)), sample_key(load_deck(deck, {acc})));
  const std::string nscd = "column/preparation_solver=nscd";
  EXPECT_NE(sample_key(load_deck(deck, {nscd})), sample_key(load_deck(deck, {nscd, acc})));
}

// The paper-scale decks: a dry and an immersed run of one seed start from the identical
// sample (the immersed ones take a larger collapse step and pin the preparation's).
TEST(PaperDecks, DryAndImmersedShareTheSample) {
  for (const char* a : {"0.125", "0.25", "0.5", "1", "2", "4", "8", "16"}) {
    const std::string dir = std::string(TALUS_SOURCE_DIR) + "/inputs/";
    const Deck dry = load_deck(dir + "dry/column_a" + a + ".yaml");
    const Deck wet = load_deck(dir + "immersed/column_a" + a + ".yaml");
    EXPECT_EQ(sample_key(dry), sample_key(wet)) << "a = " << a;
    EXPECT_NE(sample_key(dry), sample_key(load_deck(dir + "dry/column_a" + a + ".yaml", {"run/seed=2"})));
  }
}

}  // namespace
}  // namespace talus
