// The nscd/* keys of the deck through their one list (grains/engine_keys.hpp: bind_nscd):
// the schema takes every default from EngineSettings{}, and engine_settings() reads the deck
// through the same list, so a key, its member and its default cannot part.
#include "core/deck.hpp"
#include "grains/engine_keys.hpp"
#include "sim/simulation.hpp"

namespace talus {

namespace {

// Registers each key with the member's value as its default.
struct Registrar {
  Schema& schema;
  void num(const char* key, double& v, const char* doc, double lo, double hi) {
    schema.num(key, v, doc, lo, hi);
  }
  void integer(const char* key, int& v, const char* doc, int lo, int hi) {
    schema.integer(key, v, doc, lo, hi);
  }
  void flag(const char* key, bool& v, const char* doc) { schema.flag(key, v, doc); }
  void text(const char* key, std::string& v, const char* doc, std::vector<std::string> choices) {
    schema.text(key, v, doc, std::move(choices));
  }
  // A flag spelled as one of two words (off, on).
  void choice(const char* key, bool& v, const char* off, const char* on, const char* doc) {
    schema.text(key, v ? on : off, doc, {off, on});
  }
};

// Sets each member from the deck.
struct Reader {
  const Deck& deck;
  void num(const char* key, double& v, const char*, double, double) { v = deck.num(key); }
  void integer(const char* key, int& v, const char*, int, int) { v = deck.integer(key); }
  void flag(const char* key, bool& v, const char*) { v = deck.flag(key); }
  void text(const char* key, std::string& v, const char*, const std::vector<std::string>&) {
    v = deck.text(key);
  }
  void choice(const char* key, bool& v, const char*, const char* on, const char*) {
    v = deck.text(key) == on;
  }
};

void nscd_schema(Schema& s) {
  s.section("nscd", "nonsmooth contact dynamics solver");
  s.num("nscd/dt", 1e-4, "time step (s)", 1e-9, 1.0);  // the simulation's, not the engine's
  EngineSettings defaults;
  Registrar r{s};
  bind_nscd(r, defaults);
}

// Momentum moves every body between checks, so an active set would sweep them all.
void check_solver(const Deck& deck) {
  if (deck.text("nscd/acceleration") != "none" && deck.flag("nscd/active_set"))
    throw DeckError("deck " + deck.file + ": key 'nscd/acceleration': " + deck.text("nscd/acceleration") +
                    " does not combine with nscd/active_set: true (set one of them off)");
}

}  // namespace

EngineSettings engine_settings(const Deck& deck) {
  EngineSettings s;
  Reader r{deck};
  bind_nscd(r, s);
  auto g = deck.array("physics/gravity");
  s.gx = g[0];
  s.gy = g[1];
  s.mu_grain = deck.num("physics/friction_grain");
  s.mu_wall = deck.num("physics/friction_wall");
  return s;
}

// After the physics keys (core/schema.cpp, 1), before the scene's (3).
[[maybe_unused]] const bool nscd_registered = register_schema(2, nscd_schema);
[[maybe_unused]] const bool solver_checked = register_deck_check("*", check_solver);

}  // namespace talus
