// talus sweep: every combination of --grid key=v1,v2,... as a campaign (campaign.hpp), one
// table of the summaries (sweep.csv), then the sweep plots and power-law fits.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/campaign.hpp"
#include "io/atomic.hpp"

namespace talus {

namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

Axis parse_axis(const std::string& g) {
  auto eq = g.find('=');
  if (eq == std::string::npos) throw DeckError("--grid '" + g + "': expected key/path=v1,v2,...");
  Axis a{g.substr(0, eq), {}};
  std::stringstream ss(g.substr(eq + 1));
  for (std::string v; std::getline(ss, v, ',');)
    if (!v.empty()) a.values.push_back(v);
  if (a.values.empty()) throw DeckError("--grid '" + g + "': no values");
  return a;
}

// The short column names the sweep plots expect.
std::string column_name(const std::string& key) {
  static const std::pair<const char*, const char*> names[] = {
      {"column/aspect_ratio", "aspect_ratio_target"}, {"collapse.runout", "runout"},
      {"collapse.Hf_over_H0", "Hf_over_H0"},         {"collapse.t_r_over_tau", "t_r_over_tau"},
      {"collapse.U_fr", "U_fr"},                     {"column.L0", "L0"},
      {"column.H0", "H0"},                           {"column.aspect_ratio", "aspect_ratio"},
      {"run/seed", "seed"},                          {"column/theta0", "theta0"}};
  for (const auto& [k, v] : names)
    if (key == k) return v;
  return key;
}

// The table's columns: the numbers, and the texts that identify a result.
bool tabled(const std::string& key, const std::string& v) {
  if (key == "status" || key == "state_hash" || key == "fluid.state_hash") return true;
  char* end = nullptr;
  std::strtod(v.c_str(), &end);
  return !v.empty() && *end == '\0';
}

// One row per run in grid order, whatever ran where: the axes, then the union of the
// summaries' keys in order of first appearance (a run without one: nan).
void write_sweep_table(const Campaign& c) {
  std::vector<std::string> keys;
  std::vector<std::vector<std::pair<std::string, std::string>>> sums;
  for (const auto& r : c.runs) {
    const std::string dir = c.dir + "/" + r.name;  // another deck's folder: no result
    if (deck_changed(r, dir)) sums.push_back({{"status", "stale"}});
    else sums.push_back(read_summary(dir));
    for (const auto& [k, v] : sums.back())
      if (tabled(k, v))
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  std::ostringstream os;
  os << "run";
  for (const auto& [k, v] : c.runs.at(0).labels) os << "," << column_name(k);
  for (const auto& k : keys) os << "," << column_name(k);
  os << "\n";
  for (size_t i = 0; i < c.runs.size(); ++i) {
    os << c.runs[i].name;
    for (const auto& [k, v] : c.runs[i].labels) os << "," << v;
    for (const auto& k : keys) os << "," << summary_value(sums[i], k);
    os << "\n";
  }
  write_atomic(c.dir + "/sweep.csv", os.str());
  std::string script = std::string(TALUS_SOURCE_DIR) + "/tools/sweep_plot.py";
  if (std::filesystem::exists(script)) {
    std::string py = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    std::system((py + " '" + script + "' '" + c.dir + "/sweep.csv' '" + c.dir + "' > /dev/null").c_str());
  }
}

}  // namespace

int run_sweep(const RunOptions& opt, const std::vector<std::string>& grids, const CampaignOptions& co) {
  if (grids.empty()) throw DeckError("sweep needs at least one --grid key/path=v1,v2,...");
  std::vector<Axis> axes;
  for (const auto& g : grids) axes.push_back(parse_axis(g));
  Deck base = load_deck(opt.deck, opt.overrides);
  Campaign c{"sweep", opt.out.empty() ? "out/sweep_" + base.name : opt.out, {}};
  // Every combination is validated (and costed) before any runs.
  size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  for (size_t i = 0; i < total; ++i) {
    CampaignRun r;
    char name[32];
    std::snprintf(name, sizeof name, "run_%04zu", i);
    r.name = name;
    r.deck = opt.deck;
    r.sets = opt.overrides;
    size_t rest = i;
    for (const auto& a : axes) {
      const std::string& v = a.values[rest % a.values.size()];
      r.sets.push_back(a.key + "=" + v);
      r.labels.emplace_back(a.key, v);
      rest /= a.values.size();
    }
    estimate(r);
    c.runs.push_back(r);
  }
  return run_campaign(c, opt, co, write_sweep_table);
}

}  // namespace talus
