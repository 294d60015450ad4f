#include "core/comm.hpp"

namespace talus {

namespace {
MPI_Comm current = MPI_COMM_WORLD;
}

MPI_Comm run_comm() { return current; }

int run_rank() {
  int r = 0;
  MPI_Comm_rank(current, &r);
  return r;
}

int run_size() {
  int n = 1;
  MPI_Comm_size(current, &n);
  return n;
}

RunCommScope::RunCommScope(MPI_Comm comm) : previous_(current) { current = comm; }
RunCommScope::~RunCommScope() { current = previous_; }

}  // namespace talus
