// The engine's state hash (state_hash.hpp).
#include "grains/state_hash.hpp"

#include <cstdio>

namespace talus {

std::string state_hash(const Engine& e) {
  auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.q);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), e.bodies.v);
  unsigned long long h = 1469598103934665603ull;
  auto mix = [&](const double* p, size_t n) {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n * sizeof(double); ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (int k = 0; k < e.bodies.n; ++k)
    for (int c = 0; c < 3; ++c) {
      mix(&q(k, c), 1);
      mix(&v(k, c), 1);
    }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

}  // namespace talus
