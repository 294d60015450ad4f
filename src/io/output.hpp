#pragma once
// The output folder of a run: every file is written to a temporary name, then
// renamed, so an interrupted run never leaves a half-written file under its name.
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "io/atomic.hpp"

namespace talus {


// summary.json: flat or dotted keys, numbers or strings, written in key order.
class Summary {
 public:
  void set(const std::string& key, double value);
  void set(const std::string& key, const std::string& value);
  void set_array(const std::string& key, const std::vector<double>& values);
  std::string json() const;
  bool has(const std::string& key) const { return entries_.count(key) > 0; }

 private:
  std::map<std::string, std::string> entries_;  // key -> JSON text
};

// series.csv: fixed columns declared before the first row.
class Series {
 public:
  void columns(const std::vector<std::string>& names);
  void row(const std::vector<double>& values);
  std::string csv() const;
  const std::vector<std::string>& names() const { return names_; }
  size_t rows() const { return rows_.size(); }
  const std::vector<double>& row_at(size_t i) const { return rows_[i]; }
  void truncate(size_t n) { rows_.resize(n); }  // restart: drop rows after the checkpoint

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

class Output {
 public:
  // rank0: only rank 0 writes files; other ranks keep everything in memory.
  Output(const std::string& dir, bool rank0, bool quiet = false);
  const std::string& dir() const { return dir_; }
  std::string path(const std::string& rel) const { return dir_ + "/" + rel; }
  bool writer() const { return rank0_; }
  void log(const std::string& line);  // stdout (rank 0) and log.txt
  void write(const std::string& rel, const std::string& content);  // atomic
  void flush();  // series.csv, summary.json, log.txt
  Summary& summary() { return summary_; }
  Series& series() { return series_; }

 private:
  std::string dir_;
  bool rank0_;
  bool quiet_;
  std::string log_;
  Summary summary_;
  Series series_;
};

// What the run built (core/built.hpp's counters): "built: ..." in the log and model.* in
// summary.json, so a dry deck shows no mesh, no fluid solver and no coupler.
void report_built(Output& out);

}  // namespace talus
