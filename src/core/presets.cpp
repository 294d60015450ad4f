// Accuracy presets (see presets.hpp). The bundles and their measured cost and error are in
// docs/accuracy.md; the overlap projection is what holds the largest overlap under 1 % of d.
#include "core/presets.hpp"

namespace talus {

const std::vector<Preset>& accuracy_presets() {
  static const std::vector<Preset> p = {
      {"none", "every key at its own default (the paper's solver settings)", {}},
      {"fast", "nscd/tol 1e-5, overlap projection at 0.5 % of d",
       {{"nscd/tol", "1e-5"}, {"nscd/overlap_projection", "0.005"}}},
      {"balanced", "overlap projection at 0.5 % of d (largest overlap below 1 % of d)",
       {{"nscd/overlap_projection", "0.005"}}},
      {"accurate", "nscd/tol 1e-7, overlap projection at 0.2 % of d",
       {{"nscd/tol", "1e-7"}, {"nscd/overlap_projection", "0.002"}}},
  };
  return p;
}

std::string accuracy_presets_doc() {
  std::string s;
  for (const auto& p : accuracy_presets()) s += (s.empty() ? "" : "; ") + p.name + ": " + p.doc;
  return s;
}

void apply_accuracy_preset(const std::string& name, const std::function<bool(const std::string&)>& given,
                           const std::function<std::string(const std::string&)>& value,
                           const std::function<void(const std::string&, const std::string&)>& set) {
  for (const auto& p : accuracy_presets()) {
    if (p.name != name) continue;
    for (const auto& [key, v] : p.keys) {
      if (given(key)) continue;
      if (key == "nscd/tol" && value("scene/kind") == "column" && !given("column/preparation_tol"))
        set("column/preparation_tol", value("nscd/tol"));
      set(key, v);
    }
  }
}

}  // namespace talus
