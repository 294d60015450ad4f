#pragma once
// Exclusive scans and compressed rows, the count -> scan -> fill pattern of every
// variable-length list (contacts per disk, contacts per body, elements per node, disks
// per element). Integer sums: the offsets are the same for any thread count.
#include <Kokkos_Sort.hpp>

#include "kernels/types.hpp"

namespace talus {

// offsets(i) = count(0) + ... + count(i - 1) for i in [0, n] (offsets holds n + 1);
// returns the total. count(i) runs on the device, possibly more than once per i; fill(i,
// offsets(i)) once per i in the final pass (a stream compaction writes item i there).
template <class Count, class Fill>
inline int exclusive_scan(const char* label, int n, const int_v& offsets, const Count& count, const Fill& fill) {
  int total = 0;
  Kokkos::parallel_scan(
      label, range_t(0, n + 1),  // i = n writes the total (also when n = 0)
      KOKKOS_LAMBDA(int i, int& acc, bool final) {
        if (final) offsets(i) = acc;
        if (i == n) return;
        if (final) fill(i, acc);
        acc += count(i);
      },
      total);
  return total;
}

template <class Count>
inline int exclusive_scan(const char* label, int n, const int_v& offsets, const Count& count) {
  return exclusive_scan(label, n, offsets, count, KOKKOS_LAMBDA(int, int){});
}

// Compressed rows: items of row r are item(begin(r)) ... item(begin(r) + count(r) - 1).
struct Rows {
  int_v begin, count, item;
};

// BinSort operator for integer keys: bin = key (negative keys in the last bin), and
// entries of a bin kept in ascending index order, which makes every row deterministic.
struct KeyBinOp {
  int n = 1;
  template <class V>
  KOKKOS_INLINE_FUNCTION int bin(V& keys, const int& i) const {
    return keys(i) < 0 ? n : int(keys(i));
  }
  KOKKOS_INLINE_FUNCTION int max_bins() const { return n + 1; }
  template <class V, class I1, class I2>
  KOKKOS_INLINE_FUNCTION bool operator()(V&, I1& a, I2& b) const {
    return a < b;
  }
};

// Rows of `keys` (one key per item, values in [0, nbins), negative: no row), each row's
// items in ascending order.
inline Rows rows_by_key(const int_v& keys, int nbins) {
  KeyBinOp op;
  op.n = nbins;
  Kokkos::BinSort<int_v, KeyBinOp, device_t, int> sorter(keys, op, true);
  sorter.create_permute_vector();
  Rows r;
  r.begin = sorter.get_bin_offsets();
  r.item = sorter.get_permute_vector();
  auto c = sorter.get_bin_count();
  r.count = int_v("Rows::count", c.extent(0));
  Kokkos::deep_copy(r.count, c);
  return r;
}

}  // namespace talus
