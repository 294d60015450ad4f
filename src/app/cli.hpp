#pragma once
#include <string>

namespace talus {
int cli_main(int argc, char** argv);
// talus version and git hash, Trilinos version, Kokkos execution space and
// concurrency, MPI ranks: the banner of every run and `talus --version`.
std::string version_text();
}  // namespace talus
