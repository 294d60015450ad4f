#pragma once
// What a run models: each scene builds only what it needs (docs/scenes.md). The
// builders count themselves here, so summary.json and the log say what was built
// (a dry deck: no mesh, no fluid solver, no coupling; a fluid-only deck: no grain engine).
#include <string>
#include <vector>

#include "core/built.hpp"
#include "core/deck.hpp"
#include "io/output.hpp"

namespace talus {

// "built: ..." in the log and model.* in summary.json.
void report_built(Output& out);

// The sections a scene kind does not read (besides run/ and scene/kind), registered by the
// scene's own unit. Returns true, for the registrar's initialiser.
bool register_unread_sections(const std::string& kind, std::vector<std::string> sections);

// The sections the deck gives (with some value other than its default) that its scene
// does not read: each named in one warning line.
std::vector<std::string> unused_sections(const Deck& deck);

}  // namespace talus
