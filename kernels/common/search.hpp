#pragma once
// Lower bound in a sorted key array without data-dependent branches: the contact lists
// of two sub-steps are searched for every contact (warm start, kept colours), and a
// branchy binary search mispredicts about half of its steps.
#include "kernels/types.hpp"

namespace talus {

// First index in keys[0, n) whose key is >= want (n if none).
KOKKOS_INLINE_FUNCTION int lower_bound(const key_v& keys, int n, long long want) {
  if (n <= 0) return 0;
  int base = 0;
  while (n > 1) {
    const int half = n / 2;
    base = keys(base + half) < want ? base + half : base;
    n -= half;
  }
  return base + (keys(base) < want);
}

}  // namespace talus
