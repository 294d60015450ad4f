// Deck reading and validation against the schema.
#include "core/deck.hpp"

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

namespace {
// A deck is a few kB; these bound what the reader and Teuchos' YAML parser (slow on long
// lines: a 5 MB line took more than 20 s) are given.
constexpr std::uintmax_t kMaxDeckBytes = std::uintmax_t(4) << 20;
constexpr size_t kMaxDeckLine = 10000;
}  // namespace
namespace {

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

}  // namespace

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

namespace {

// What Teuchos' YAML reader rejects with a parser trace, or reads wrongly, answered
// here with the line and, where there is one, the key path. Returns the text with a
// UTF-8 byte-order mark dropped and CRLF line ends made LF (both load as without).
std::string screen_text(std::string text, const std::string& label) {
  auto fail = [&](int line, const std::string& what) {
    throw DeckError("deck " + label + ": line " + std::to_string(line) + ": " + what);
  };
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  if (text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0)
    fail(1, "UTF-16 text (a byte-order mark): save the deck as ASCII (or UTF-8) text");
  // Bytes: text only, and ASCII (Teuchos refuses any other byte, even in comments).
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0, line = 1, column = 1; i < text.size(); ++i, ++column) {
    const unsigned char ch = (unsigned char)text[i];
    if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    if (ch == '\r') fail(int(line), "a lone carriage return (old Mac line ends): end lines with LF or CRLF");
    if (column > kMaxDeckLine)
      fail(int(line), "longer than " + std::to_string(kMaxDeckLine) + " characters: no deck value needs that");
    out += char(ch);
    if (ch == '\n') {
      ++line;
      column = 0;
      continue;
    }
    if (ch >= 0x20 && ch < 0x7F) continue;
    if (ch == '\t') continue;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02x", ch);
    const std::string at = "column " + std::to_string(column) + ": ";
    if (ch <= 0x7F) fail(int(line), at + (ch ? "control character " + std::string(hex) : "a NUL byte") +
                                       ": binary data, not a text deck");
    const int n = ch >= 0xC2 && ch <= 0xDF ? 1 : ch >= 0xE0 && ch <= 0xEF ? 2 : ch >= 0xF0 && ch <= 0xF4 ? 3 : 0;
    bool utf8 = n > 0;
    for (int k = 1; utf8 && k <= n; ++k) utf8 = i + k < text.size() && ((unsigned char)text[i + k] & 0xC0) == 0x80;
    fail(int(line), at + (utf8 ? "a non-ASCII character" : "invalid UTF-8 (byte " + std::string(hex) + ")") +
                        ": a deck is ASCII text");
  }
  // Lines: one document, no block sequences, anchors or tags, no key twice.
  std::istringstream lines(out);
  std::vector<std::pair<size_t, std::string>> open;  // indentation and key of the enclosing sections
  std::map<std::string, int> seen;                   // full key path -> line
  bool content = false;
  int line = 0;
  for (std::string raw; std::getline(lines, raw);) {
    ++line;
    // The line without its comment (# at the start or after a blank, outside quotes).
    std::string l;
    char quote = 0;
    for (size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      if (quote) quote = c == quote ? 0 : quote;
      else if (c == '"' || c == '\'') quote = c;
      else if (c == '#' && (i == 0 || raw[i - 1] == ' ')) break;
      l += c;
    }
    if (l.find_first_not_of(" \t") == std::string::npos) continue;
    const size_t indent = l.find_first_not_of(' ');
    const std::string body = l.substr(indent, l.find_last_not_of(" \t") + 1 - indent);
    if (indent == 0 && body.rfind("---", 0) == 0) {
      if (content) fail(line, "a second YAML document ('---'): a deck is one document");
      continue;
    }
    if (indent == 0 && (body[0] == '%' || body == "...")) continue;
    content = true;
    if (body == "-" || body.rfind("- ", 0) == 0) fail(line, "a block sequence ('- item'): write a list as [a, b]");
    const size_t colon = body.find(':');
    const std::string key = body.substr(0, colon);
    std::string value = colon == std::string::npos ? "" : body.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    if (key.find_first_of("&*!") == 0 || key.rfind("<<", 0) == 0 || value.find_first_of("&*!") == 0)
      fail(line, "a YAML anchor, alias or tag ('&', '*', '!'): write every value out");
    if (colon == std::string::npos || key.empty() || key[0] == '"' || key[0] == '\'' || key[0] == '[') continue;
    while (!open.empty() && open.back().first >= indent) open.pop_back();
    std::string full;
    for (const auto& o : open) full += o.second + "/";
    full += key;
    const std::string path = full.rfind("talus/", 0) == 0 ? full.substr(6) : full;  // as the validator names it
    auto [first, fresh] = seen.emplace(full, line);
    if (!fresh)
      throw DeckError("deck " + label + ": key '" + path + "' is given twice (lines " + std::to_string(first->second) +
                      " and " + std::to_string(line) + ")");
    std::string word = value;
    for (auto& c : word) c = char(std::tolower((unsigned char)c));
    if (word == "-.inf" || word == "+.inf" || word == "-.nan" || word == "+.nan")
      throw DeckError("deck " + label + ": key '" + path + "': expected a finite number, got '" + value + "' (line " +
                      std::to_string(line) + ")");
    open.push_back({indent, key});
  }
  if (!content)
    throw DeckError("deck " + label + ": no 'talus:' section (the file is " +
                    (text.empty() ? "empty)" : "blank or comments only)"));
  return out;
}

}  // namespace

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
