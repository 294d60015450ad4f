// The deck: the schema and its registries, reading a deck file, and the Deck API
// (validation in deck_validate.cpp, text screening in deck_screen.cpp).
#include "core/deck.hpp"

#include "core/deck_internal.hpp"
#include "core/presets.hpp"

#include <Teuchos_YamlParameterListHelpers.hpp>
#include <algorithm>
#include <climits>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <utility>
#include <sstream>

namespace talus {

using deck_detail::finish;
using deck_detail::join;
using deck_detail::kMaxDeckBytes;
using deck_detail::matches;
using deck_detail::screen_text;
using deck_detail::split;

KeySpec& Schema::add(KeySpec k) {
  keys_.push_back(std::move(k));
  return keys_.back();
}
KeySpec& Schema::num(const std::string& p, double def, const std::string& doc, double lo, double hi) {
  std::ostringstream os;
  os.precision(15);
  os << def;
  return add({p, KeyType::Double, os.str(), doc, lo, hi, {}, -1, false});
}
KeySpec& Schema::integer(const std::string& p, int def, const std::string& doc, int lo, int hi) {
  return add({p, KeyType::Int, std::to_string(def), doc, double(lo), double(hi), {}, -1, false});
}
KeySpec& Schema::flag(const std::string& p, bool def, const std::string& doc) {
  return add({p, KeyType::Bool, def ? "true" : "false", doc, -HUGE_VAL, HUGE_VAL, {}, -1, false});
}
KeySpec& Schema::text(const std::string& p, const std::string& def, const std::string& doc,
                      std::vector<std::string> choices) {
  return add({p, KeyType::String, def, doc, -HUGE_VAL, HUGE_VAL, std::move(choices), -1, false});
}
KeySpec& Schema::array(const std::string& p, const std::string& def, const std::string& doc, int length) {
  return add({p, KeyType::Array, def, doc, -HUGE_VAL, HUGE_VAL, {}, length, false});
}
KeySpec& Schema::section(const std::string& p, const std::string& doc, bool optional) {
  return add({p, KeyType::List, "", doc, -HUGE_VAL, HUGE_VAL, {}, -1, optional});
}
KeySpec& Schema::free(const std::string& p, const std::string& doc) {
  return add({p, KeyType::Free, "", doc, -HUGE_VAL, HUGE_VAL, {}, -1, true});
}

const KeySpec* Schema::find(const std::string& path) const {
  for (const auto& k : keys_)
    if (k.path == path) return &k;
  for (const auto& k : keys_)
    if (matches(k.path, path)) return &k;
  return nullptr;
}

std::vector<std::string> Schema::children(const std::string& parent) const {
  std::vector<std::string> out;
  size_t depth = split(parent).size();
  for (const auto& k : keys_) {
    auto parts = split(k.path);
    if (parts.size() != depth + 1) continue;
    if (depth > 0 && !matches(join(parts, depth), parent) && join(parts, depth) != parent) continue;
    if (std::find(out.begin(), out.end(), parts.back()) == out.end()) out.push_back(parts.back());
  }
  return out;
}

namespace {
// Built on first use: the registrars run during static initialisation, in any order.
std::vector<std::pair<int, SchemaPart>>& schema_parts() {
  static std::vector<std::pair<int, SchemaPart>> parts;
  return parts;
}
}  // namespace

bool register_schema(int order, SchemaPart part) {
  schema_parts().emplace_back(order, part);
  return true;
}

const Schema& schema() {
  static Schema s = [] {
    auto parts = schema_parts();
    std::stable_sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    Schema t;
    for (const auto& p : parts) p.second(t);
    return t;
  }();
  return s;
}

namespace {
// Built on first use: the registrars run during static initialisation, in any order.
std::vector<std::pair<std::string, DeckCheck>>& deck_checks() {
  static std::vector<std::pair<std::string, DeckCheck>> checks;
  return checks;
}
}  // namespace

bool register_deck_check(const std::string& kind, DeckCheck check) {
  deck_checks().emplace_back(kind, check);
  return true;
}

Deck load_deck(const std::string& file, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  auto bad = [&](const std::string& why) { throw DeckError("deck " + file + ": " + why); };
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) bad("cannot open the file (no such file)");
  if (fs::is_directory(st)) bad("cannot open the file (a directory, not a deck)");
  // A FIFO or a device (/dev/zero) would be read without end: a deck is a regular file.
  if (!fs::is_regular_file(st)) bad("not a regular file (a FIFO, device or socket): a deck is read from a file");
  const auto bytes = fs::file_size(file, ec);
  if (!ec && bytes > kMaxDeckBytes)
    bad(std::to_string(bytes) + " bytes, more than a deck can be (the limit is " + std::to_string(kMaxDeckBytes >> 20) +
        " MiB)");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) bad(std::string("cannot open the file (") + (errno ? std::strerror(errno) : "unreadable") + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_deck_text(ss.str(), file, overrides);
}


Deck load_deck_text(const std::string& raw, const std::string& label,
                    const std::vector<std::string>& overrides) {
  const std::string yaml = screen_text(raw, label);
  // Teuchos drops top-level scalars silently: catch a mis-indented key here.
  {
    std::istringstream lines(yaml);
    int no = 0;
    bool seen_top = false;
    for (std::string line; std::getline(lines, line);) {
      ++no;
      if (line.empty() || line[0] == ' ' || line[0] == '#' || line[0] == '\r' || line[0] == '\t') continue;
      if (line.rfind("%YAML", 0) == 0 || line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) continue;
      if (line.rfind("talus:", 0) == 0 && !seen_top) {
        std::string rest = line.substr(6);
        rest = rest.substr(0, rest.find('#'));
        rest.erase(0, rest.find_first_not_of(" \t"));
        rest.erase(rest.find_last_not_of(" \t\r") + 1);
        if (!rest.empty() && rest[0] != '{')  // a flow mapping is a section too
          throw DeckError("deck " + label + ": key 'talus': expected a section, got '" + rest + "'");
        seen_top = true;
        continue;
      }
      if (!seen_top) {
        std::string key = line.substr(0, line.find(':'));
        throw DeckError("deck " + label + ": the top-level key must be 'talus:' (found '" + key + "')");
      }
      throw DeckError("deck " + label + ": line " + std::to_string(no) + " ('" + line +
                      "') is outside the top-level 'talus:' section (indent it)");
    }
  }
  Teuchos::RCP<Teuchos::ParameterList> top;
  try {
    top = Teuchos::getParametersFromYamlString(yaml);
  } catch (const std::exception& e) {
    std::string msg = e.what();
    if (msg.size() > 400) msg = msg.substr(0, 400) + " ...";
    throw DeckError("deck " + label + ": not a valid YAML deck: " + msg);
  }
  Deck deck = finish(top, label, overrides);
  if (deck.num("nscd/overlap_projection") > 0 && deck.text("nscd/solver") != "gauss_seidel")
    throw DeckError("deck " + label + ": key 'nscd/overlap_projection': needs nscd/solver gauss_seidel (the projection "
                    "sweeps the colours of the Gauss-Seidel solve)");
  for (const std::string& kind : {std::string("*"), deck.text("scene/kind")})
    for (const auto& [k, check] : deck_checks())
      if (k == kind) check(deck);
  return deck;
}

namespace {
const Teuchos::ParameterList& walk(const Teuchos::ParameterList& root, const std::vector<std::string>& parts,
                                   size_t n) {
  const Teuchos::ParameterList* pl = &root;
  for (size_t i = 0; i < n; ++i) pl = &pl->sublist(parts[i]);
  return *pl;
}
}  // namespace

bool Deck::has(const std::string& path) const {
  auto p = split(path);
  const Teuchos::ParameterList* pl = root.get();
  for (size_t i = 0; i < p.size(); ++i) {
    if (!pl->isParameter(p[i])) return false;
    if (i + 1 < p.size()) {
      if (!pl->isSublist(p[i])) return false;
      pl = &pl->sublist(p[i]);
    }
  }
  return true;
}
double Deck::num(const std::string& path) const {
  auto p = split(path);
  return walk(*root, p, p.size() - 1).get<double>(p.back());
}
int Deck::integer(const std::string& path) const {
  auto p = split(path);
  return walk(*root, p, p.size() - 1).get<int>(p.back());
}
bool Deck::flag(const std::string& path) const {
  auto p = split(path);
  return walk(*root, p, p.size() - 1).get<bool>(p.back());
}
std::string Deck::text(const std::string& path) const {
  auto p = split(path);
  return walk(*root, p, p.size() - 1).get<std::string>(p.back());
}
std::vector<double> Deck::array(const std::string& path) const {
  auto p = split(path);
  auto a = walk(*root, p, p.size() - 1).get<Teuchos::Array<double>>(p.back());
  return std::vector<double>(a.begin(), a.end());
}
const Teuchos::ParameterList& Deck::list(const std::string& path) const {
  auto p = split(path);
  return walk(*root, p, p.size());
}
std::vector<std::string> Deck::names(const std::string& path) const {
  std::vector<std::string> out;
  if (!has(path)) return out;
  const auto& pl = list(path);
  for (auto it = pl.begin(); it != pl.end(); ++it)
    if (pl.entry(it).isList()) out.push_back(pl.name(it));
  return out;
}

std::string deck_to_yaml(const Deck& d) {
  std::ostringstream os;
  os.precision(17);  // the resolved deck must reproduce the run exactly
  os << std::showpoint;
  Teuchos::writeParameterListToYamlOStream(*d.root, os);
  return os.str();
}

std::string schema_to_yaml() {
  const Schema& s = schema();
  std::ostringstream os;
  os << "# talus deck schema: every key with its default and one line of documentation.\n"
        "# Optional sections are shown commented out; uncomment to use them.\n"
        "talus:\n";
  // Emit keys depth-first in declaration order.
  std::function<void(const std::string&, int, bool)> emit = [&](const std::string& parent, int depth,
                                                                  bool commented) {
    for (const auto& c : s.children(parent)) {
      std::string full = parent.empty() ? c : parent + "/" + c;
      const KeySpec* k = s.find(full);
      bool com = commented || k->optional || c == "*";
      std::string ind(2 * (depth + 1), ' ');
      std::string pre = com ? "#" + ind.substr(1) : ind;
      std::string name = c == "*" ? "<name>" : c;
      if (k->type == KeyType::List || k->type == KeyType::Free) {
        os << pre << name << ":    # " << k->doc << "\n";
        if (k->type == KeyType::List) emit(full, depth + 1, com);
        continue;
      }
      std::string val = k->def;
      if (k->type == KeyType::String) val = "'" + val + "'";
      if (k->def == "!") val = "<required>";
      std::string extra;
      if (!k->choices.empty()) {
        for (const auto& ch : k->choices) extra += (extra.empty() ? " [" : "|") + ch;
        extra += "]";
      }
      if (std::isfinite(k->lo) || std::isfinite(k->hi)) {
        std::ostringstream r;
        r << " range [" << k->lo << ", " << k->hi << "]";
        extra += r.str();
      }
      os << pre << name << ": " << val << "    # " << k->doc << extra << "\n";
    }
  };
  emit("", 0, false);
  return os.str();
}

}  // namespace talus
