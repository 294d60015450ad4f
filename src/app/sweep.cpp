// talus sweep: every combination of --grid key=v1,v2,... run in turn, one table of
// the summaries (sweep.csv), then the sweep plots and power-law fits.
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "app/run.hpp"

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

// The numbers of a flat summary.json (arrays skipped).
std::vector<std::pair<std::string, std::string>> summary_numbers(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::pair<std::string, std::string>> out;
  std::regex line("^\\s*\"([^\"]+)\":\\s*(-?[0-9][0-9eE+.\\-]*|null),?\\s*$");
  for (std::string l; std::getline(f, l);) {
    std::smatch m;
    if (std::regex_match(l, m, line)) out.emplace_back(m[1], m[2]);
  }
  return out;
}

}  // namespace

int run_sweep(const RunOptions& opt, const std::vector<std::string>& grids) {
  if (grids.empty()) throw DeckError("sweep needs at least one --grid key/path=v1,v2,...");
  std::vector<Axis> axes;
  for (const auto& g : grids) axes.push_back(parse_axis(g));
  Deck base = load_deck(opt.deck, opt.overrides);
  std::string dir = opt.out.empty() ? "out/sweep_" + base.name : opt.out;
  // Validate every combination before running any.
  size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  std::vector<std::vector<std::string>> combos;
  for (size_t i = 0; i < total; ++i) {
    std::vector<std::string> sets = opt.overrides;
    size_t r = i;
    for (const auto& a : axes) {
      sets.push_back(a.key + "=" + a.values[r % a.values.size()]);
      r /= a.values.size();
    }
    load_deck(opt.deck, sets);
    combos.push_back(sets);
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int failures = 0;
  for (size_t i = 0; i < combos.size(); ++i) {
    RunOptions o = opt;
    o.overrides = combos[i];
    char name[32];
    std::snprintf(name, sizeof name, "run_%04zu", i);
    o.out = dir + "/" + name;
    Deck deck = load_deck(opt.deck, o.overrides);
    int rc = run_deck(deck, o);
    failures += rc != 0;
    std::vector<std::string> row{name};
    for (size_t a = 0; a < axes.size(); ++a) row.push_back(combos[i][opt.overrides.size() + a].substr(axes[a].key.size() + 1));
    auto nums = summary_numbers(o.out + "/summary.json");
    if (header.empty()) {
      header.push_back("run");
      for (const auto& a : axes) header.push_back(a.key);
      for (const auto& [k, v] : nums) header.push_back(k);
    }
    for (size_t h = 1 + axes.size(); h < header.size(); ++h) {
      std::string v = "nan";
      for (const auto& [k, val] : nums)
        if (k == header[h]) v = val == "null" ? "nan" : val;
      row.push_back(v);
    }
    rows.push_back(row);
  }
  if (rank == 0) {
    std::ostringstream os;
    for (size_t h = 0; h < header.size(); ++h) {
      std::string name = header[h];
      // Short column names the sweep plots expect.
      if (name == "column/aspect_ratio") name = "aspect_ratio_target";
      if (name == "collapse.runout") name = "runout";
      if (name == "collapse.Hf_over_H0") name = "Hf_over_H0";
      if (name == "collapse.t_r_over_tau") name = "t_r_over_tau";
      if (name == "collapse.U_fr") name = "U_fr";
      if (name == "column.L0") name = "L0";
      if (name == "column.H0") name = "H0";
      if (name == "column.aspect_ratio") name = "aspect_ratio";
      if (name == "run/seed") name = "seed";
      if (name == "column/theta0") name = "theta0";
      os << (h ? "," : "") << name;
    }
    os << "\n";
    for (const auto& r : rows) {
      for (size_t h = 0; h < r.size(); ++h) os << (h ? "," : "") << r[h];
      os << "\n";
    }
    write_atomic(dir + "/sweep.csv", os.str());
    std::string script = std::string(TALUS_SOURCE_DIR) + "/tools/sweep_plot.py";
    if (std::filesystem::exists(script)) {
      std::string py = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
      std::system((py + " '" + script + "' '" + dir + "/sweep.csv' '" + dir + "'").c_str());
    }
  }
  return failures ? 1 : 0;
}

}  // namespace talus
