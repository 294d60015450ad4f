// Deck validation against the schema: unknown keys (with the nearest valid one),
// types, ranges, choices, overrides and presets.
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

namespace talus::deck_detail {

std::vector<std::string> split(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '/'))
    if (!part.empty()) out.push_back(part);
  return out;
}

std::string join(const std::vector<std::string>& parts, size_t n) {
  std::string s;
  for (size_t i = 0; i < n && i < parts.size(); ++i) s += (i ? "/" : "") + parts[i];
  return s;
}

bool matches(const std::string& pattern, const std::string& path) {
  auto p = split(pattern), q = split(path);
  if (p.size() != q.size()) return false;
  for (size_t i = 0; i < p.size(); ++i)
    if (p[i] != "*" && p[i] != q[i]) return false;
  return true;
}

namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::Bool: return "a boolean (true/false)";
    case KeyType::Int: return "an integer";
    case KeyType::Double: return "a number";
    case KeyType::String: return "a string";
    case KeyType::Array: return "a list of numbers [a, b, ...]";
    case KeyType::List: return "a section (a map of keys)";
    case KeyType::Free: return "a section";
  }
  return "?";
}

class Validator {
 public:
  Validator(const Schema& s, std::string file) : s_(s), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw DeckError("deck " + file_ + ": key '" + path + "': " + what);
  }

  // The nearest valid key: case-insensitive edit distance, ties broken by the longest
  // common prefix; nothing is suggested when no key is reasonably close.
  std::string suggest(const std::string& parent, const std::string& key) const {
    auto lower = [](std::string t) {
      for (auto& ch : t) ch = char(std::tolower((unsigned char)ch));
      return t;
    };
    const std::string k = lower(key);
    std::string best;
    long best_score = -1000000;
    for (const auto& c : s_.children(parent)) {
      if (c == "*") continue;
      const std::string l = lower(c);
      size_t prefix = 0;
      while (prefix < k.size() && prefix < l.size() && k[prefix] == l[prefix]) ++prefix;
      bool contains = l.find(k) != std::string::npos || k.find(l) != std::string::npos;
      long d = long(edit_distance(k, l));
      bool close = contains || prefix >= 3 || d <= long(std::max<size_t>(2, std::min(k.size(), l.size()) / 2));
      if (!close) continue;
      long score = -10 * d + 4 * long(prefix) + (contains ? 15 : 0);
      if (score > best_score) best_score = score, best = c;
    }
    if (best.empty()) return "";
    return "; did you mean '" + (parent.empty() ? best : parent + "/" + best) + "'?";
  }

  // Checks every entry of `pl` (at `path`) against the schema, converting ints to
  // doubles where a number is expected.
  void check(Teuchos::ParameterList& pl, const std::string& path) const {
    std::vector<std::string> names;
    for (auto it = pl.begin(); it != pl.end(); ++it) names.push_back(pl.name(it));
    for (const auto& key : names) {
      std::string full = path.empty() ? key : path + "/" + key;
      if (key.find('/') != std::string::npos || key.empty())
        fail(full, "a key may not contain '/' (nest sections instead)");
      const KeySpec* spec = s_.find(full);
      if (!spec) fail(full, "unknown key" + suggest(path, key));
      auto& entry = pl.getEntry(key);
      if (spec->type == KeyType::Free) {
        if (!entry.isList()) fail(full, std::string("expected ") + type_name(spec->type));
        continue;
      }
      if (spec->type == KeyType::List) {
        if (!entry.isList()) fail(full, std::string("expected ") + type_name(spec->type));
        check(pl.sublist(key), full);
        continue;
      }
      if (entry.isList()) fail(full, std::string("expected ") + type_name(spec->type) + ", got a section");
      check_scalar(pl, key, full, *spec);
    }
  }

  void check_scalar(Teuchos::ParameterList& pl, const std::string& key, const std::string& full,
                    const KeySpec& spec) const {
    const auto& entry = pl.getEntry(key);
    std::string expect = std::string("expected ") + type_name(spec.type);
    switch (spec.type) {
      case KeyType::Bool:
        if (!entry.isType<bool>()) fail(full, expect);
        return;
      case KeyType::String: {
        if (!entry.isType<std::string>()) {
          if (!spec.choices.empty()) fail(full, expect);
          std::ostringstream os;  // free text: Teuchos read it as a number or a boolean
          os << entry.getAny(false);
          pl.set(key, os.str());
        }
        auto v = pl.get<std::string>(key);
        if (!spec.choices.empty() &&
            std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end()) {
          std::string list;
          for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
          fail(full, "'" + v + "' is not one of: " + list);
        }
        return;
      }
      case KeyType::Int: {
        if (entry.isType<long long>()) fail(full, "value " + std::to_string(pl.get<long long>(key)) + " is out of range");
        if (!entry.isType<int>()) fail(full, expect);
        range(full, pl.get<int>(key), spec);
        return;
      }
      case KeyType::Double: {
        double v;
        if (entry.isType<int>()) v = pl.get<int>(key);
        else if (entry.isType<long long>()) v = double(pl.get<long long>(key));
        else if (entry.isType<double>()) v = pl.get<double>(key);
        else if (entry.isType<std::string>()) {
          // Teuchos reads .inf / nan, and numbers past the range of a double, as text.
          const std::string t = pl.get<std::string>(key);
          char* end = nullptr;
          const double x = std::strtod(t.c_str(), &end);
          if (!t.empty() && *end == 0 && std::isinf(x) && t.find_first_of("iI") == std::string::npos)
            fail(full, "value '" + t + "' is beyond the range of a double");
          fail(full, expect + ", got '" + t + "'");
        } else fail(full, expect);
        range(full, v, spec);
        pl.set(key, v);
        return;
      }
      case KeyType::Array: {
        Teuchos::Array<double> a;
        if (entry.isType<Teuchos::Array<double>>()) a = pl.get<Teuchos::Array<double>>(key);
        else if (entry.isType<Teuchos::Array<int>>()) {
          for (int x : pl.get<Teuchos::Array<int>>(key)) a.push_back(x);
        } else if (entry.isType<int>() || entry.isType<double>()) {
          a.push_back(entry.isType<int>() ? pl.get<int>(key) : pl.get<double>(key));
        } else fail(full, expect);
        if (spec.length >= 0 && int(a.size()) != spec.length)
          fail(full, "expected " + std::to_string(spec.length) + " numbers, got " +
                         std::to_string(a.size()));
        for (double x : a) range(full, x, spec);
        pl.set(key, a);
        return;
      }
      default: return;
    }
  }

  void range(const std::string& full, double v, const KeySpec& spec) const {
    if (!std::isfinite(v)) fail(full, "expected a finite number");
    if (v < spec.lo || v > spec.hi) {
      std::ostringstream os;
      os << "value " << v << " is out of range [" << spec.lo << ", " << spec.hi << "]";
      fail(full, os.str());
    }
  }

  // Fills defaults below `pl` at `path` (and into named items), checks required keys.
  void fill(Teuchos::ParameterList& pl, const std::string& path) const {
    for (const auto& c : s_.children(path)) {
      std::string full = path.empty() ? c : path + "/" + c;
      if (c == "*") {  // named items: fill each under its own name
        for (auto it = pl.begin(); it != pl.end(); ++it)
          if (pl.entry(it).isList()) fill(pl.sublist(pl.name(it)), (path.empty() ? "" : path + "/") + pl.name(it));
        continue;
      }
      const KeySpec* spec = s_.find(full);
      if (spec->type == KeyType::List || spec->type == KeyType::Free) {
        if (!pl.isSublist(c) && spec->optional) continue;
        if (spec->type == KeyType::List) fill(pl.sublist(c), full);
        else pl.sublist(c);
        continue;
      }
      if (pl.isParameter(c)) continue;
      if (spec->def == "!") fail(full, "is required (" + spec->doc + ")");
      set_from_text(pl, c, full, *spec, spec->def);
    }
  }

  void set_from_text(Teuchos::ParameterList& pl, const std::string& key, const std::string& full,
                     const KeySpec& spec, const std::string& text) const {
    try {
      switch (spec.type) {
        case KeyType::Bool:
          if (text != "true" && text != "false" && text != "yes" && text != "no")
            fail(full, "expected true or false, got '" + text + "'");
          pl.set(key, text == "true" || text == "yes");
          break;
        case KeyType::Int: {
          size_t pos;
          int v = std::stoi(text, &pos);
          if (pos != text.size()) fail(full, "expected an integer, got '" + text + "'");
          pl.set(key, v);
          break;
        }
        case KeyType::Double: {
          size_t pos;
          double v = std::stod(text, &pos);
          if (pos != text.size()) fail(full, "expected a number, got '" + text + "'");
          pl.set(key, v);
          break;
        }
        case KeyType::String: pl.set(key, text); break;
        case KeyType::Array: {
          Teuchos::Array<double> a;
          std::string t = text;
          t.erase(std::remove_if(t.begin(), t.end(), [](char ch) { return ch == '[' || ch == ']' || ch == ' '; }),
                  t.end());
          auto parts = split_commas(t);
          if (std::count(t.begin(), t.end(), ',') + 1 != long(parts.size()))
            fail(full, "expected a list of numbers [a, b, ...], got '" + text + "'");
          for (const auto& part : parts) {
            size_t pos;
            a.push_back(std::stod(part, &pos));
            if (pos != part.size()) fail(full, "expected a list of numbers [a, b, ...], got '" + text + "'");
          }
          if (spec.length >= 0 && int(a.size()) != spec.length)
            fail(full, "expected " + std::to_string(spec.length) + " numbers, got " + std::to_string(a.size()));
          pl.set(key, a);
          break;
        }
        default: fail(full, "cannot set a section from the command line");
      }
    } catch (const std::invalid_argument&) {
      fail(full, std::string("expected ") + type_name(spec.type) + ", got '" + text + "'");
    } catch (const std::out_of_range&) {
      fail(full, "value '" + text + "' is out of range");
    }
  }

  static std::vector<std::string> split_commas(const std::string& t) {
    std::vector<std::string> out;
    std::stringstream ss(t);
    std::string part;
    while (std::getline(ss, part, ',')) if (!part.empty()) out.push_back(part);
    return out;
  }

  // run/accuracy: the preset's keys, set where the deck leaves them unset (before defaults).
  void apply_preset(Teuchos::ParameterList& root) const {
    auto list_of = [&](const std::string& path, bool make) -> Teuchos::ParameterList* {
      auto parts = split(path);
      Teuchos::ParameterList* pl = &root;
      for (size_t i = 0; i + 1 < parts.size(); ++i) {
        if (!make && !pl->isSublist(parts[i])) return nullptr;
        pl = &pl->sublist(parts[i]);
      }
      return pl;
    };
    auto given = [&](const std::string& path) {
      auto* pl = list_of(path, false);
      return pl && pl->isParameter(split(path).back());
    };
    auto value = [&](const std::string& path) {
      if (!given(path)) return s_.find(path)->def;
      std::ostringstream os;
      os << std::setprecision(17) << list_of(path, false)->getEntry(split(path).back()).getAny(false);
      return os.str();
    };
    auto set = [&](const std::string& path, const std::string& text) {
      set_from_text(*list_of(path, true), split(path).back(), path, *s_.find(path), text);
    };
    apply_accuracy_preset(value("run/accuracy"), given, value, set);
  }

  void apply_override(Teuchos::ParameterList& root, const std::string& ov) const {
    auto eq = ov.find('=');
    if (eq == std::string::npos) throw DeckError("--set '" + ov + "': expected key/path=value");
    std::string path = ov.substr(0, eq), value = ov.substr(eq + 1);
    auto parts = split(path);
    if (parts.empty()) throw DeckError("--set '" + ov + "': empty key");
    const KeySpec* spec = s_.find(path);
    Teuchos::ParameterList* pl = &root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) pl = &pl->sublist(parts[i]);
    if (!spec) {
      // Inside a sublist passed as is (fluid/belos, fluid/ifpack2) any key may be set: its
      // package's validator judges it when the deck is checked.
      for (size_t n = parts.size() - 1; n > 0; --n) {
        const KeySpec* up = s_.find(join(parts, n));
        if (up && up->type == KeyType::Free) return set_free(*pl, parts.back(), value);
      }
      Validator v(s_, file_ + " (--set)");
      v.fail(path, "unknown key" + suggest(join(parts, parts.size() - 1), parts.back()));
    }
    Validator v(s_, file_ + " (--set)");
    v.set_from_text(*pl, parts.back(), path, *spec, value);
  }

 private:
  // As YAML would type the text: a bool, an integer, a number, else a string.
  static void set_free(Teuchos::ParameterList& pl, const std::string& key, const std::string& text) {
    if (text == "true" || text == "false") return void(pl.set(key, text == "true"));
    char* end = nullptr;
    const long i = std::strtol(text.c_str(), &end, 10);
    if (!text.empty() && *end == '\0' && i >= INT_MIN && i <= INT_MAX) return void(pl.set(key, int(i)));
    const double d = std::strtod(text.c_str(), &end);
    if (!text.empty() && *end == '\0') return void(pl.set(key, d));
    pl.set(key, text);
  }

  const Schema& s_;
  std::string file_;
};

}  // namespace

Deck finish(Teuchos::RCP<Teuchos::ParameterList> top, const std::string& file,
            const std::vector<std::string>& overrides) {
  if (top->name() != "talus")
    throw DeckError("deck " + file + ": the top-level key must be 'talus:' (found '" + top->name() + "')");
  Validator v(schema(), file);
  v.check(*top, "");
  for (const auto& ov : overrides) v.apply_override(*top, ov);
  v.check(*top, "");
  v.apply_preset(*top);
  v.fill(*top, "");
  Deck d;
  d.file = file;
  auto slash = file.find_last_of('/');
  std::string base = slash == std::string::npos ? file : file.substr(slash + 1);
  d.name = base.substr(0, base.find_last_of('.'));
  d.root = top;
  return d;
}

}  // namespace talus::deck_detail
