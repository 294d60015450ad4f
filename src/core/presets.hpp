#pragma once
// Accuracy presets (run/accuracy): measured bundles of solver settings (docs/accuracy.md).
// A preset fills only the keys a deck leaves unset, so an explicit key (or --set) wins,
// and the resolved deck.yaml records every value it chose.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace talus {

struct Preset {
  std::string name;
  std::string doc;
  std::vector<std::pair<std::string, std::string>> keys;  // key path -> value text
};

// "none" (the keys' own defaults) first, then fast, balanced, accurate.
const std::vector<Preset>& accuracy_presets();
// One line per preset for the schema's documentation of run/accuracy.
std::string accuracy_presets_doc();

// Applies the preset `name` through `given` (is the key in the deck?), `value` (its text,
// given or default) and `set`. A preset that moves nscd/tol of a column deck pins
// column/preparation_tol to the tolerance the sample would have had, so every preset
// collapses the same sample.
void apply_accuracy_preset(const std::string& name, const std::function<bool(const std::string&)>& given,
                           const std::function<std::string(const std::string&)>& value,
                           const std::function<void(const std::string&, const std::string&)>& set);

}  // namespace talus
