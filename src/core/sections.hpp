#pragma once
// The deck sections each scene kind reads: a section a deck sets for a scene that does not
// read it is reported, not silently ignored (docs/scenes.md).
#include <string>
#include <vector>

#include "core/deck.hpp"

namespace talus {

// The sections a scene kind does not read (besides run/ and scene/kind), registered by the
// scene's own unit. Returns true, for the registrar's initialiser.
bool register_unread_sections(const std::string& kind, std::vector<std::string> sections);

// The sections the deck gives (with some value other than its default) that its scene
// does not read: each named in one warning line.
std::vector<std::string> unused_sections(const Deck& deck);

}  // namespace talus
