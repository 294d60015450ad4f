// The deck's text screened before Teuchos' YAML parser sees it.
#include "core/deck_internal.hpp"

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

}  // namespace talus::deck_detail
