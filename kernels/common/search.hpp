#pragma once
// Lower bounds in a sorted key array: the contact lists of two sub-steps are searched for
// every contact (warm start, kept colours). The binary search has no data-dependent
// branches (a branchy one mispredicts about half of its steps); the search from a guess
// branches only while it brackets the key, a few steps.
#include "kernels/types.hpp"

namespace talus {

// First index in keys[begin, begin + n) whose key is >= want (begin + n if none).
KOKKOS_INLINE_FUNCTION int lower_bound(const key_v& keys, int begin, int n, long long want) {
  if (n <= 0) return begin;
  int base = begin;
  while (n > 1) {
    const int half = n / 2;
    base = keys(base + half) < want ? base + half : base;
    n -= half;
  }
  return base + (keys(base) < want);
}

// First index in keys[0, n) whose key is >= want (n if none).
KOKKOS_INLINE_FUNCTION int lower_bound(const key_v& keys, int n, long long want) {
  return lower_bound(keys, 0, n, want);
}

// The same index, searched outwards from a guess: two sorted contact lists of consecutive
// sub-steps differ by a few contacts, so contact k's key sits near k k_old / k_new in the
// old list. Doubling steps bracket it, then a binary search within the bracket: a few
// neighbouring loads instead of log2(n) scattered ones over the whole list.
KOKKOS_INLINE_FUNCTION int lower_bound_near(const key_v& keys, int n, long long want, int guess) {
  if (n <= 0) return 0;
  guess = guess < 0 ? 0 : (guess >= n ? n - 1 : guess);
  int lo, hi;  // the answer lies in (lo, hi]: keys(lo) < want (or lo = -1), keys(hi) >= want (or hi = n)
  if (keys(guess) < want) {
    lo = guess;
    hi = guess + 1;
    for (int step = 2; hi < n && keys(hi) < want; step *= 2) {
      lo = hi;
      hi = lo + step < n ? lo + step : n;
    }
  } else {
    hi = guess;
    lo = guess - 1;
    for (int step = 2; lo >= 0 && keys(lo) >= want; step *= 2) {
      hi = lo;
      lo = hi - step >= -1 ? hi - step : -1;
    }
  }
  return lower_bound(keys, lo + 1, hi - lo - 1, want);
}

// Contact k (key want) of a sorted list of n, looked up in the last sub-step's sorted list
// of on keys from its proportional place: its index there, or -1 if it is new.
KOKKOS_INLINE_FUNCTION int find_previous(const key_v& old_keys, int on, long long want, int k, int n) {
  const int lo = lower_bound_near(old_keys, on, want, int((long long)k * on / n));
  return lo < on && old_keys(lo) == want ? lo : -1;
}

}  // namespace talus
