#pragma once
// The benchmarks' runtime: Kokkos under MPI in talus' build (as talus runs it), Kokkos alone
// in a build of the grains module on Kokkos alone (TALUS_KOKKOS_ONLY). Finalised on scope exit.
#ifndef TALUS_KOKKOS_ONLY
#include <mpi.h>
#endif

#include <Kokkos_Core.hpp>

struct BenchEnv {
  BenchEnv(int& argc, char**& argv) {
#ifndef TALUS_KOKKOS_ONLY
    MPI_Init(&argc, &argv);
#endif
    Kokkos::initialize(argc, argv);
  }
  ~BenchEnv() {
    Kokkos::finalize();
#ifndef TALUS_KOKKOS_ONLY
    MPI_Finalize();
#endif
  }
};
