#pragma once
// Running decks: the scene kinds, plots and sweeps.
#include <string>
#include <vector>

#include "core/deck.hpp"
#include "io/output.hpp"

namespace talus {

struct RunOptions {
  std::string deck;
  std::string out;  // default out/<deck name>
  std::vector<std::string> overrides;
  bool restart = false;
  bool quiet = false;
};

int run_deck(const Deck& deck, const RunOptions& opt);
int run_plot(const std::string& dir);

}  // namespace talus
