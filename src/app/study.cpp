// talus study: a study description (inputs/study/paper.yaml) expanded into a campaign
// (campaign.hpp) at one scale and a number of seeds, and its table, runs.csv, then the
// figures and the claims (tools/study_figures.py, tools/study_claims.py).
#include <Teuchos_YamlParameterListCoreHelpers.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/campaign.hpp"
#include "io/atomic.hpp"

namespace talus {

namespace {

namespace fs = std::filesystem;

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string v; std::getline(ss, v, sep);)
    if (!v.empty()) out.push_back(v);
  return out;
}

// A flow sequence of numbers: Teuchos reads [1, 2] as integers and [0.5, 8] as doubles.
std::vector<double> numbers(const Teuchos::ParameterList& pl, const std::string& key, const std::string& where) {
  std::vector<double> out;
  if (pl.isType<Teuchos::Array<double>>(key))
    for (double x : pl.get<Teuchos::Array<double>>(key)) out.push_back(x);
  else if (pl.isType<Teuchos::Array<int>>(key))
    for (int x : pl.get<Teuchos::Array<int>>(key)) out.push_back(x);
  else
    throw DeckError(where + "/" + key + ": expected a sequence of numbers, e.g. [0.5, 8]");
  return out;
}

std::string text(const Teuchos::ParameterList& pl, const std::string& key, const std::string& where,
                 const std::string& def = "\x01") {
  if (!pl.isParameter(key)) {
    if (def != "\x01") return def;
    throw DeckError(where + "/" + key + ": missing");
  }
  if (!pl.isType<std::string>(key)) throw DeckError(where + "/" + key + ": expected text");
  return pl.get<std::string>(key);
}

const Teuchos::ParameterList& sublist(const Teuchos::ParameterList& pl, const std::string& key,
                                      const std::string& where) {
  if (!pl.isSublist(key)) throw DeckError(where + "/" + key + ": missing (a map)");
  return pl.sublist(key);
}

// A deck pattern with {a} in it, relative to the study file.
std::string deck_for(const std::string& pattern, double a, const std::string& study, const std::string& where) {
  std::string p = pattern;
  const auto at = p.find("{a}");
  if (at == std::string::npos) throw DeckError(where + ": '" + pattern + "' has no {a}");
  p.replace(at, 3, number_text(a));
  const fs::path path = fs::path(study).parent_path() / p;
  if (!fs::is_regular_file(path))
    throw DeckError(where + ": no deck " + path.lexically_normal().string() + " for aspect ratio " + number_text(a));
  return path.lexically_normal().string();
}

const char* kColumns =
    "group,scale,condition,aspect_ratio,theta0,seed,grains,status,runout,Hf_H0,t_r_tau,t_f_tau,anisotropy,"
    "theta_star,U_fr,wall_seconds,threads,ranks,run";

std::string label(const CampaignRun& r, const std::string& key) {
  for (const auto& [k, v] : r.labels)
    if (k == key) return v;
  return "";
}

// Where a run stands: done (at rest), where it stopped, or not run.
std::string status_of(const std::vector<std::pair<std::string, std::string>>& s, const std::string& dir) {
  const std::string st = summary_value(s, "status", "");
  if (st.empty()) return fs::exists(dir + "/checkpoint.h5") ? "started (checkpoint)" : "not run";
  if (st == "done")
    return summary_value(s, "collapse.at_rest", "0") == "1" ? "done" : "max_time t=" + summary_value(s, "time") + " s";
  return st + " t=" + summary_value(s, "time") + " s";
}

// runs.csv: one row per run of the study in its order, whatever ran where.
void write_study_table(const Campaign& c) {
  std::ostringstream os;
  os << kColumns << "\n";
  const std::pair<const char*, const char*> values[] = {
      {"runout", "collapse.runout"},         {"Hf_H0", "collapse.Hf_over_H0"},
      {"t_r_tau", "collapse.t_r_over_tau"},  {"t_f_tau", "collapse.t_f_over_tau"},
      {"anisotropy", "fabric.anisotropy"},   {"theta_star", "fabric.theta_star"},
      {"U_fr", "collapse.U_fr"},             {"wall_seconds", "run.wall_seconds_total"},
      {"threads", "run.threads"},            {"ranks", "run.ranks"}};
  int done = 0;
  for (const auto& r : c.runs) {
    const std::string dir = c.dir + "/" + r.name;
    // A folder another deck made holds no result of this run (it reruns afresh).
    const bool stale = deck_changed(r, dir);
    const auto s = stale ? decltype(read_summary(dir)){} : read_summary(dir);
    const std::string st = stale ? "stale (deck changed)" : status_of(s, dir);
    done += st == "done";
    os << label(r, "group") << "," << label(r, "scale") << "," << label(r, "condition") << ","
       << summary_value(s, "column.aspect_ratio", label(r, "aspect_ratio")) << "," << label(r, "theta0") << ","
       << label(r, "seed") << "," << summary_value(s, "sample.grains", summary_value(s, "grains")) << "," << st;
    for (const auto& [col, key] : values) os << "," << summary_value(s, key);
    os << "," << r.name << "\n";
  }
  write_atomic(c.dir + "/runs.csv", os.str());
  std::cout << "[study] " << c.dir << "/runs.csv: " << c.runs.size() << " runs, " << done << " done at rest"
            << std::endl;
  const std::string py = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  for (const char* tool : {"study_figures.py", "study_claims.py"}) {
    const std::string script = std::string(TALUS_SOURCE_DIR) + "/tools/" + tool;
    if (!fs::exists(script)) continue;
    const std::string out = std::string(tool) == "study_figures.py" ? c.dir + "/figures" : c.dir + "/claims.md";
    std::system((py + " '" + script + "' '" + c.dir + "' '" + out + "'").c_str());
  }
}

}  // namespace

int run_study(const RunOptions& opt, const StudyOptions& so, const CampaignOptions& co) {
  const std::string& file = opt.deck;
  if (!fs::is_regular_file(file)) throw DeckError("study " + file + ": no such file");
  Teuchos::RCP<Teuchos::ParameterList> top;
  try {
    top = Teuchos::getParametersFromYamlFile(file);
  } catch (const std::exception& e) {
    throw DeckError("study " + file + ": not a valid YAML study: " + std::string(e.what()).substr(0, 300));
  }
  const std::string where = "study " + file + ": study";  // the keys' paths start with it
  // Teuchos names the list after the document's one top-level key.
  if (top->name() != "study")
    throw DeckError("study " + file + ": the top-level key must be 'study:' (found '" + top->name() + "')");
  const auto& st = *top;
  const std::string name = text(st, "name", where);
  if (st.isParameter("seeds") && !st.isType<int>("seeds")) throw DeckError(where + "/seeds: expected a whole number");
  const int seeds = so.seeds > 0 ? so.seeds : st.isParameter("seeds") ? st.get<int>("seeds") : 3;
  const auto& scale = sublist(sublist(st, "scales", where), so.scale, where + "/scales");
  const std::string swhere = where + "/scales/" + so.scale;
  Campaign c{"study", opt.out.empty() ? "out/study_" + name + "_" + so.scale : opt.out, {}};
  std::vector<std::string> common = split(text(st, "set", where, ""), ';');
  common.push_back("column/sample_dir=" + c.dir + "/samples");  // one cache, beside the runs
  const auto& groups = sublist(st, "groups", where);
  for (auto it = groups.begin(); it != groups.end(); ++it) {
    const std::string g = groups.name(it), gwhere = where + "/groups/" + g;
    if (!groups.isSublist(g)) throw DeckError(gwhere + ": expected a map");
    const auto& gl = groups.sublist(g);
    std::vector<std::string> gsets = split(text(gl, "set", gwhere, ""), ';');
    std::vector<std::string> thetas{"random"};
    if (gl.isParameter("theta0")) {
      thetas.clear();
      for (double t : numbers(gl, "theta0", gwhere)) thetas.push_back(number_text(t));
    }
    for (double a : numbers(gl, "aspect_ratios", gwhere))
      for (const auto& th : thetas)
        for (int seed = 1; seed <= seeds; ++seed)
          for (const char* cond : {"dry", "immersed"}) {  // dry first: it makes the shared sample
            CampaignRun r;
            r.name = g + "/" + cond + "_a" + number_text(a) + (th == "random" ? "" : "_t" + th) + "_s" +
                     std::to_string(seed);
            r.labels = {{"group", g},          {"scale", so.scale},    {"condition", cond},
                        {"aspect_ratio", number_text(a)}, {"theta0", th}, {"seed", std::to_string(seed)}};
            bool keep = true;
            for (const auto& [k, vals] : so.select) {
              const std::string v = label(r, k);
              keep = keep && std::find(vals.begin(), vals.end(), v) != vals.end();
            }
            if (!keep) continue;
            r.deck = deck_for(text(scale, cond, swhere), a, file, swhere + "/" + cond);
            r.sets = common;
            r.sets.insert(r.sets.end(), gsets.begin(), gsets.end());
            if (th != "random") r.sets.push_back("column/theta0=" + th);
            r.sets.push_back("run/seed=" + std::to_string(seed));
            r.sets.insert(r.sets.end(), opt.overrides.begin(), opt.overrides.end());
            estimate(r);
            c.runs.push_back(r);
          }
  }
  if (c.runs.empty()) throw DeckError("study " + file + ": --select leaves no run");
  return run_campaign(c, opt, co, write_study_table);
}

void parse_select(const std::string& s, StudyOptions& so) {
  const auto eq = s.find('=');
  static const char* keys[] = {"group", "condition", "aspect_ratio", "theta0", "seed"};
  const std::string k = eq == std::string::npos ? "" : s.substr(0, eq);
  if (std::find_if(std::begin(keys), std::end(keys), [&](const char* x) { return k == x; }) == std::end(keys))
    throw DeckError("--select '" + s + "': expected group|condition|aspect_ratio|theta0|seed=v1,v2,...");
  auto vals = split(s.substr(eq + 1), ',');
  if (vals.empty()) throw DeckError("--select '" + s + "': no values");
  so.select.emplace_back(k, vals);
}

}  // namespace talus
