#pragma once
// Internal to the deck reader (src/core/deck*.cpp): the key-path helpers, the validator's
// entry point (deck_validate.cpp) and the text screening before the YAML parser
// (deck_screen.cpp).
#include <Teuchos_ParameterList.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "core/deck.hpp"

namespace talus::deck_detail {

// A deck is a few kB; these bound what the reader and Teuchos' YAML parser (slow on long
// lines: a 5 MB line took more than 20 s) are given.
constexpr std::uintmax_t kMaxDeckBytes = std::uintmax_t(4) << 20;
constexpr size_t kMaxDeckLine = 10000;

std::vector<std::string> split(const std::string& path);
std::string join(const std::vector<std::string>& parts, size_t n);
bool matches(const std::string& pattern, const std::string& path);

// The parsed deck checked against the schema, the overrides and the preset applied, the
// defaults filled in.
Deck finish(Teuchos::RCP<Teuchos::ParameterList> top, const std::string& file,
            const std::vector<std::string>& overrides);

// What Teuchos' YAML reader rejects with a parser trace, or reads wrongly, answered with the
// line and the key path; the text back with a byte-order mark dropped and CRLF made LF.
std::string screen_text(std::string text, const std::string& label);

}  // namespace talus::deck_detail
