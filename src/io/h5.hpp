#pragma once
// Small HDF5 helpers: write and read contiguous arrays and scalar attributes, and
// Kokkos Views through host mirrors. Files are written by one rank.
#include <hdf5.h>

#include <Kokkos_Core.hpp>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace talus::h5 {

class File {
 public:
  // write: made in memory; commit() puts it at `path` (a File destroyed uncommitted
  // leaves nothing there). Use write_atomic below unless the caller renames itself.
  File(const std::string& path, bool write);
  ~File();
  void commit();
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  hid_t id() const { return id_; }
  void group(const std::string& name);  // creates if missing (one level)
  bool exists(const std::string& name) const;

  void write(const std::string& name, const double* data, std::vector<hsize_t> dims);
  void write(const std::string& name, const int* data, std::vector<hsize_t> dims);
  void write(const std::string& name, const long long* data, std::vector<hsize_t> dims);
  void write(const std::string& name, const char* data, std::vector<hsize_t> dims);  // text of any length
  std::vector<hsize_t> dims(const std::string& name) const;
  void read(const std::string& name, double* data) const;
  void read(const std::string& name, int* data) const;
  void read(const std::string& name, long long* data) const;
  void read(const std::string& name, char* data) const;

  void attr(const std::string& name, double v);
  void attr(const std::string& name, const std::string& v);
  double attr_num(const std::string& name) const;
  bool has_attr(const std::string& name) const;

  // Views (rank 1 or 2, any memory space), first `n` rows.
  template <class V>
  void write_view(const std::string& name, const V& v, size_t n) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
    std::vector<hsize_t> d{hsize_t(n)};
    if (V::rank == 2) d.push_back(v.extent(1));
    using T = typename V::non_const_value_type;
    std::vector<T> buf(n * (V::rank == 2 ? v.extent(1) : 1));
    copy_out(h, buf, n);
    write(name, buf.data(), d);
  }
  // Reads into a freshly allocated View of the given label; returns rows read.
  template <class V>
  V read_view(const std::string& name, const std::string& label) const {
    auto d = dims(name);
    V v(label, d.empty() ? 0 : d[0]);
    auto h = Kokkos::create_mirror_view(v);
    using T = typename V::non_const_value_type;
    size_t cols = V::rank == 2 ? v.extent(1) : 1;
    std::vector<T> buf(h.extent(0) * cols);
    if (!buf.empty()) read(name, buf.data());
    copy_in(h, buf);
    Kokkos::deep_copy(v, h);
    return v;
  }

 private:
  template <class H, class T>
  static void copy_out(const H& h, std::vector<T>& buf, size_t n) {
    if constexpr (H::rank == 1) {
      for (size_t i = 0; i < n; ++i) buf[i] = h(i);
    } else {
      size_t c = h.extent(1);
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < c; ++j) buf[i * c + j] = h(i, j);
    }
  }
  template <class H, class T>
  static void copy_in(const H& h, const std::vector<T>& buf) {
    if constexpr (H::rank == 1) {
      for (size_t i = 0; i < h.extent(0); ++i) h(i) = buf[i];
    } else {
      size_t c = h.extent(1);
      for (size_t i = 0; i < h.extent(0); ++i)
        for (size_t j = 0; j < c; ++j) h(i, j) = buf[i * c + j];
    }
  }
  hid_t id_ = -1;
  std::string path_;  // where commit() writes (empty: opened for reading)
};

// Writes an HDF5 file whole or not at all (io/atomic.hpp): body fills it under a temporary name.
void write_atomic(const std::string& path, const std::function<void(File&)>& body);

}  // namespace talus::h5
