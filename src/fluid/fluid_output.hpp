#pragma once
// Fluid snapshots: one HDF5 file for the mesh, one per snapshot (velocity, pressure,
// porosity on the nodes), and the XDMF temporal collection snapshots/fluid.xdmf that
// ParaView opens. Rank 0 writes; every file goes to a temporary name first.
#include <string>
#include <vector>

#include "fluid/fluid_solver.hpp"
#include "io/output.hpp"

namespace talus::fluid {

class SnapshotWriter {
 public:
  explicit SnapshotWriter(Output& out) : out_(out) {}
  void write(const FluidSolver& solver, double time);  // collective
  int count() const { return static_cast<int>(times_.size()); }
  // A restarted run goes on numbering and listing the snapshots written before.
  const std::vector<double>& times() const { return times_; }
  void resume(const std::vector<double>& times);

 private:
  Output& out_;
  bool mesh_written_ = false;
  long long nodes_ = 0, triangles_ = 0;
  std::vector<double> times_;
  std::vector<std::string> files_;
};

// Low-level helper: an HDF5 file of named double/int64 datasets, written atomically.
struct H5Dataset {
  std::string name;
  std::vector<double> real;  // used when ints is empty
  std::vector<long long> ints;
  long long rows = 0, cols = 1;
};
void write_h5_atomic(const std::string& path, const std::vector<H5Dataset>& sets);

}  // namespace talus::fluid
