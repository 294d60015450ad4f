// HDF5 helpers (serial use of the parallel library: one rank writes).
#include "io/h5.hpp"

#include "io/atomic.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace talus::h5 {

File::File(const std::string& path, bool write) : path_(write ? path : "") {
  errno = 0;
  if (write) {
    // Written in memory (the core driver without a backing store) and put on disk by
    // commit() with checked writes: a full disk then fails one write() call, and HDF5
    // never holds a file it could not flush (which made it crash at MPI_Finalize).
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 1 << 20, 0);
    id_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
  } else {
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  // The system's reason (no permission, no file) is otherwise only in HDF5's error stack.
  const std::string why = errno ? std::string(" (") + std::strerror(errno) + ")" : "";
  if (id_ < 0) throw std::runtime_error("HDF5: cannot " + std::string(write ? "create " : "open ") + path + why);
}
File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}
void File::commit() {
  if (path_.empty()) throw std::logic_error("HDF5: commit() of a file opened for reading");
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error("HDF5: cannot flush " + path_);
  const ssize_t size = H5Fget_file_image(id_, nullptr, 0);
  if (size < 0) throw std::runtime_error("HDF5: no file image of " + path_);
  std::string image(size_t(size), '\0');
  if (H5Fget_file_image(id_, image.data(), image.size()) != size) throw std::runtime_error("HDF5: no file image of " + path_);
  errno = 0;
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  if (out) out.write(image.data(), std::streamsize(image.size()));
  if (out) out.flush();
  if (!out) throw std::runtime_error("cannot write " + path_ + ": " + (errno ? std::strerror(errno) : "unknown error"));
}
void File::group(const std::string& name) {
  if (exists(name)) return;
  hid_t g = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("HDF5: cannot create group " + name);
  H5Gclose(g);
}
bool File::exists(const std::string& name) const { return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0; }

namespace {
void write_any(hid_t f, const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims) {
  hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
  hid_t set = H5Dcreate2(f, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  bool empty = false;
  for (auto d : dims) empty |= d == 0;
  const bool ok = set >= 0 && (empty || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
  if (set >= 0) H5Dclose(set);
  H5Sclose(space);
  if (!ok) throw std::runtime_error("HDF5: cannot write dataset " + name);
}
void read_any(hid_t f, const std::string& name, hid_t type, void* data) {
  hid_t set = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("HDF5: no dataset " + name);
  if (H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) throw std::runtime_error("HDF5: cannot read " + name);
  H5Dclose(set);
}
}  // namespace

void File::write(const std::string& n, const double* d, std::vector<hsize_t> dims) { write_any(id_, n, H5T_NATIVE_DOUBLE, d, dims); }
void File::write(const std::string& n, const int* d, std::vector<hsize_t> dims) { write_any(id_, n, H5T_NATIVE_INT, d, dims); }
void File::write(const std::string& n, const long long* d, std::vector<hsize_t> dims) { write_any(id_, n, H5T_NATIVE_LLONG, d, dims); }
void File::write(const std::string& n, const char* d, std::vector<hsize_t> dims) { write_any(id_, n, H5T_NATIVE_CHAR, d, dims); }
void File::read(const std::string& n, double* d) const { read_any(id_, n, H5T_NATIVE_DOUBLE, d); }
void File::read(const std::string& n, int* d) const { read_any(id_, n, H5T_NATIVE_INT, d); }
void File::read(const std::string& n, long long* d) const { read_any(id_, n, H5T_NATIVE_LLONG, d); }
void File::read(const std::string& n, char* d) const { read_any(id_, n, H5T_NATIVE_CHAR, d); }

std::vector<hsize_t> File::dims(const std::string& name) const {
  hid_t set = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("HDF5: no dataset " + name);
  hid_t space = H5Dget_space(set);
  int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> d(rank);
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return d;
}

void File::attr(const std::string& name, double v) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(id_, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0 || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0) throw std::runtime_error("HDF5: cannot write attribute " + name);
  H5Aclose(a);
  H5Sclose(space);
}
void File::attr(const std::string& name, const std::string& v) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, v.size() + 1);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(id_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  // HDF5 caps an attribute at 64 KiB: long texts go into datasets (write(name, const char*, ...)).
  if (a < 0 || H5Awrite(a, type, v.c_str()) < 0) throw std::runtime_error("HDF5: cannot write attribute " + name);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}
bool File::has_attr(const std::string& name) const { return H5Aexists(id_, name.c_str()) > 0; }

double File::attr_num(const std::string& name) const {
  hid_t a = H5Aopen(id_, name.c_str(), H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("HDF5: no attribute " + name);
  double v = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

void write_atomic(const std::string& path, const std::function<void(File&)>& body) {
  write_atomic_with(path, [&](const std::string& tmp) {
    File f(tmp, true);
    body(f);
    f.commit();
  });
}

}  // namespace talus::h5
