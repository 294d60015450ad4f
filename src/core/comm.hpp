#pragma once
// The communicator of the run in progress: MPI_COMM_WORLD for `talus run`, one group's
// communicator when a sweep or study splits the world into groups (like LAMMPS'
// -partition). Everything a run does collectively (the fluid's Tpetra maps, the stop
// vote, which rank writes) goes through it, so runs in different groups never meet.
#include <mpi.h>

namespace talus {

MPI_Comm run_comm();
int run_rank();  // rank inside run_comm()
int run_size();

// Sets run_comm() for the life of the object, then restores the previous one.
class RunCommScope {
 public:
  explicit RunCommScope(MPI_Comm comm);
  ~RunCommScope();
  RunCommScope(const RunCommScope&) = delete;
  RunCommScope& operator=(const RunCommScope&) = delete;

 private:
  MPI_Comm previous_;
};

}  // namespace talus
