// What differs between two resolved decks, key by key (deck.hpp: deck_changes).
#include <Teuchos_YamlParameterListHelpers.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/deck.hpp"

namespace talus {

namespace {
// Every leaf of the list as "a/b/c" -> its value as text.
void flatten(const Teuchos::ParameterList& pl, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (auto it = pl.begin(); it != pl.end(); ++it) {
    const std::string key = prefix + pl.name(it);
    const Teuchos::ParameterEntry& e = pl.entry(it);
    if (e.isList()) {
      flatten(Teuchos::getValue<Teuchos::ParameterList>(e), key + "/", out);
    } else {
      std::ostringstream os;
      e.leftshift(os, false);
      out[key] = os.str();
    }
  }
}
std::map<std::string, std::string> leaves(const std::string& yaml) {
  std::map<std::string, std::string> out;
  auto top = Teuchos::getParametersFromYamlString(yaml);
  flatten(*top, "", out);  // the top list is the deck's "talus:" section itself
  return out;
}

// "path=before" for each key with a `before` value that the held deck lacks, where the
// key's section is there ("*" segments over the deck's own names).
void absent_before(const Teuchos::ParameterList& pl, const std::vector<std::string>& seg, size_t i,
                   const std::string& prefix, const std::string& before,
                   std::vector<std::string>& out) {
  if (i + 1 == seg.size()) {
    if (!pl.isParameter(seg[i])) out.push_back(prefix + seg[i] + "=" + before);
    return;
  }
  if (seg[i] == "*") {
    for (auto it = pl.begin(); it != pl.end(); ++it)
      if (pl.entry(it).isList())
        absent_before(pl.sublist(pl.name(it)), seg, i + 1, prefix + pl.name(it) + "/", before, out);
  } else if (pl.isSublist(seg[i])) {
    absent_before(pl.sublist(seg[i]), seg, i + 1, prefix + seg[i] + "/", before, out);
  }
}
}  // namespace

std::string held_again(const std::string& held_yaml) {
  try {
    std::vector<std::string> older;
    auto top = Teuchos::getParametersFromYamlString(held_yaml);
    for (const auto& k : schema().keys()) {
      if (k.before.empty()) continue;
      std::vector<std::string> seg;
      std::stringstream ss(k.path);
      for (std::string part; std::getline(ss, part, '/');) seg.push_back(part);
      absent_before(*top, seg, 0, "", k.before, older);
    }
    return deck_to_yaml(load_deck_text(held_yaml, "held", older));
  } catch (const std::exception&) {
    return held_yaml;
  }
}

std::vector<std::string> deck_changes(const std::string& held_yaml, const Deck& now,
                                      const std::function<bool(const std::string&)>& allowed) {
  const auto was = leaves(held_again(held_yaml)), is = leaves(deck_to_yaml(now));
  std::vector<std::string> out;
  auto note = [&](const std::string& key, const std::string& a, const std::string& b) {
    if (!allowed(key)) out.push_back("key '" + key + "' was " + a + ", now " + b);
  };
  for (const auto& [k, v] : was) {
    auto it = is.find(k);
    if (it == is.end()) note(k, v, "absent");
    else if (it->second != v) note(k, v, it->second);
  }
  for (const auto& [k, v] : is)
    if (!was.count(k)) note(k, "absent", v);
  return out;
}

}  // namespace talus
