#pragma once
// Decks: YAML read with Teuchos, validated against one schema (types, ranges,
// enumerations, defaults, one line of documentation per key).
#include <Teuchos_ParameterList.hpp>
#include <limits>
#include <stdexcept>
#include <functional>
#include <string>
#include <vector>

namespace talus {

enum class KeyType { Bool, Int, Double, String, Array, List, Free };

// One key of the schema. `path` is slash-separated; a "*" segment matches any name
// (named items such as scene/bodies/<name>/x). A List marked optional is filled with
// defaults only when the deck has it (a dry deck has no fluid section).
struct KeySpec {
  std::string path;
  KeyType type = KeyType::Double;
  std::string def;  // default as text ("" for required keys of named items)
  std::string doc;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices;
  int length = -1;  // Array: required length, -1 for any
  bool optional = false;
  // The value a run made before this key existed behaved as, when that differs from
  // `def`: a held deck that lacks the key is read with it (held_again), so a changed
  // default reruns old runs instead of passing them as current.
  std::string before;
};

class Schema {
 public:
  KeySpec& add(KeySpec k);
  KeySpec& num(const std::string& path, double def, const std::string& doc,
               double lo = -std::numeric_limits<double>::infinity(),
               double hi = std::numeric_limits<double>::infinity());
  KeySpec& integer(const std::string& path, int def, const std::string& doc, int lo, int hi);
  KeySpec& flag(const std::string& path, bool def, const std::string& doc);
  KeySpec& text(const std::string& path, const std::string& def, const std::string& doc,
                std::vector<std::string> choices = {});
  KeySpec& array(const std::string& path, const std::string& def, const std::string& doc,
                 int length = -1);
  KeySpec& section(const std::string& path, const std::string& doc, bool optional = false);
  KeySpec& free(const std::string& path, const std::string& doc);  // passed through as is

  const KeySpec* find(const std::string& path) const;  // matches "*" segments
  const std::vector<KeySpec>& keys() const { return keys_; }
  std::vector<std::string> children(const std::string& parent) const;

 private:
  std::vector<KeySpec> keys_;
};

// The one schema of talus. Each module adds its keys with a registrar in one of its units
// (the loader knows no module); `order` fixes where its sections come in `talus defaults`
// (run 0, grains 1, fluid 2). Returns true, for the registrar's initialiser.
const Schema& schema();
using SchemaPart = void (*)(Schema&);
bool register_schema(int order, SchemaPart part);

// A bad deck: the message names the deck file, the key path and what was expected.
struct DeckError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Deck {
  std::string file;
  std::string name;  // file stem
  Teuchos::RCP<Teuchos::ParameterList> root;  // validated, defaults filled

  bool has(const std::string& path) const;
  double num(const std::string& path) const;
  int integer(const std::string& path) const;
  bool flag(const std::string& path) const;
  std::string text(const std::string& path) const;
  std::vector<double> array(const std::string& path) const;
  const Teuchos::ParameterList& list(const std::string& path) const;
  std::vector<std::string> names(const std::string& path) const;  // sublist names in order
};

// Checks across keys that the schema cannot express, registered by the modules that own
// them (a static registrar in a unit the scene links), so the deck loader knows no scene:
// those of kind "*" run on every deck first, then those of its scene/kind. They throw
// DeckError. Returns true, for the registrar's initialiser.
using DeckCheck = void (*)(const Deck&);
bool register_deck_check(const std::string& kind, DeckCheck check);

// Reads, applies --set overrides ("a/b=value"), validates, fills defaults, runs the
// registered checks. Throws DeckError.
Deck load_deck(const std::string& file, const std::vector<std::string>& overrides = {});
Deck load_deck_text(const std::string& yaml, const std::string& label,
                    const std::vector<std::string>& overrides = {});

// The keys whose values differ between a resolved deck held as YAML (a run folder's
// deck.yaml) and `now`, as "key 'a/b' was X, now Y", leaving out those `allowed` to change.
// A key the held deck lacks counts at its default, or at its `before` value (held_again).
std::vector<std::string> deck_changes(const std::string& held_yaml, const Deck& now,
                                      const std::function<bool(const std::string&)>& allowed);
// A held resolved deck read again with today's schema: the keys added since it was written
// take their defaults, which give the behaviour of the talus that wrote it (a new key's
// default is the old behaviour), so a folder of an older run is neither refused nor
// rerun for them. The text unchanged if it no longer loads (a key removed since).
std::string held_again(const std::string& held_yaml);

// The resolved deck as YAML (defaults filled).
std::string deck_to_yaml(const Deck& d);
// The full schema as a commented YAML deck: `talus defaults`.
std::string schema_to_yaml();

}  // namespace talus
