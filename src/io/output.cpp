// Output folder: atomic writes, summary.json, series.csv, log.txt.
#include "io/output.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "core/built.hpp"

namespace talus {

namespace {
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}
std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') { o += "\\n"; continue; }
    o += c;
  }
  return o + "\"";
}
}  // namespace

void Summary::set(const std::string& key, double value) { entries_[key] = json_number(value); }
void Summary::set(const std::string& key, const std::string& value) { entries_[key] = json_string(value); }
void Summary::set_array(const std::string& key, const std::vector<double>& values) {
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + json_number(values[i]);
  entries_[key] = s + "]";
}
std::string Summary::json() const {
  std::string s = "{\n";
  size_t i = 0;
  for (const auto& [k, v] : entries_) s += "  " + json_string(k) + ": " + v + (++i < entries_.size() ? ",\n" : "\n");
  return s + "}\n";
}

void Series::columns(const std::vector<std::string>& names) {
  if (!names_.empty() && names_ != names) throw std::logic_error("series columns changed");
  names_ = names;
}
void Series::row(const std::vector<double>& values) {
  if (values.size() != names_.size()) throw std::logic_error("series row has the wrong width");
  rows_.push_back(values);
}
std::string Series::csv() const {
  std::ostringstream os;
  for (size_t i = 0; i < names_.size(); ++i) os << (i ? "," : "") << names_[i];
  os << "\n" << std::setprecision(10);
  for (const auto& r : rows_) {
    for (size_t i = 0; i < r.size(); ++i) os << (i ? "," : "") << r[i];
    os << "\n";
  }
  return os.str();
}

// A run killed inside a write leaves its temporary (NAME.tmp, NAME.tmp.PID): never a result,
// so the next run into the folder removes them.
static void remove_temporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const auto k = n.rfind(".tmp");
    if (k != std::string::npos && e.is_regular_file(ec) &&
        n.find_first_not_of("0123456789", k + 4 + (n.size() > k + 4 && n[k + 4] == '.')) == std::string::npos)
      std::filesystem::remove(e.path(), ec);
  }
}

Output::Output(const std::string& dir, bool rank0, bool quiet) : dir_(dir), rank0_(rank0), quiet_(quiet) {
  if (!rank0_) return;
  std::filesystem::create_directories(dir_);
  remove_temporaries(dir_);
  remove_temporaries(std::filesystem::path(dir_) / "snapshots");
}
void Output::log(const std::string& line) {
  log_ += line + "\n";
  if (rank0_ && !quiet_) std::cout << line << std::endl;
}
void Output::write(const std::string& rel, const std::string& content) {
  if (rank0_) write_atomic(path(rel), content);
}
void Output::flush() {
  if (!rank0_) return;
  if (!series_.names().empty()) write("series.csv", series_.csv());
  write("summary.json", summary_.json());
  write("log.txt", log_);
}

void report_built(Output& out) {
  const Built& b = built();
  auto& s = out.summary();
  s.set("model.grain_engines", double(b.grain_engines));
  s.set("model.meshes", double(b.meshes));
  s.set("model.fluid_solvers", double(b.fluid_solvers));
  s.set("model.couplers", double(b.couplers));
  out.log("built: " + std::to_string(b.grain_engines) + " grain engine(s), " + std::to_string(b.meshes) +
          " mesh(es), " + std::to_string(b.fluid_solvers) + " fluid solver(s), " + std::to_string(b.couplers) +
          " coupler(s)");
}

}  // namespace talus
