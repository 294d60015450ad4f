// The sections each scene kind reads (see sections.hpp).
#include "core/sections.hpp"

#include <map>

namespace talus {

namespace {

// True when `given` holds a value that `defaults` does not (a key set away from its default).
bool differs(const Teuchos::ParameterList& given, const Teuchos::ParameterList& defaults) {
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string& name = given.name(it);
    const auto& e = given.entry(it);
    if (!defaults.isParameter(name)) return true;
    if (e.isList()) {
      if (!defaults.isSublist(name) || differs(given.sublist(name), defaults.sublist(name))) return true;
    } else if (!(e.getAny(false) == defaults.getEntry(name).getAny(false))) {
      return true;
    }
  }
  return false;
}

// Built on first use: the registrars run during static initialisation, in any order.
std::map<std::string, std::vector<std::string>>& unread() {
  static std::map<std::string, std::vector<std::string>> m;
  return m;
}

}  // namespace

bool register_unread_sections(const std::string& kind, std::vector<std::string> sections) {
  unread()[kind] = std::move(sections);
  return true;
}

std::vector<std::string> unused_sections(const Deck& deck) {
  const std::string kind = deck.text("scene/kind");
  const auto it = unread().find(kind);
  if (it == unread().end()) return {};
  const std::vector<std::string>& unused = it->second;
  // Sections always filled with defaults count only when the deck changed a value (a
  // resolved deck.yaml holds every section); optional ones and named items when present.
  const Deck defaults = load_deck_text("talus:\n  run:\n    title: ''\n", "(defaults)");
  std::vector<std::string> out;
  for (const auto& s : unused) {
    if (!deck.has(s)) continue;
    if (defaults.has(s) && !differs(deck.list(s), defaults.list(s))) continue;
    if (deck.list(s).numParams() == 0) continue;
    out.push_back("deck " + deck.file + ": section '" + s + "' is not used by a '" + kind + "' scene (ignored)");
  }
  return out;
}

}  // namespace talus
