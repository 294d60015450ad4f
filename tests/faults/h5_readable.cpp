// h5_readable FILE: exit 0 when HDF5 opens FILE and reads every dataset and root attribute
// whole (prints the root attribute "step" if any), 1 otherwise. The fault test's judge of
// a checkpoint or snapshot left by a killed run, independent of talus' own reader.
#include <hdf5.h>

#include <cstdio>
#include <string_view>
#include <vector>

namespace {

herr_t read_dataset(hid_t loc, const char* name, const H5O_info_t* info, void* failed) {
  if (info->type != H5O_TYPE_DATASET) return 0;
  hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
  hid_t t = d < 0 ? -1 : H5Dget_type(d);
  hid_t s = d < 0 ? -1 : H5Dget_space(d);
  const hssize_t n = s < 0 ? -1 : H5Sget_simple_extent_npoints(s);
  bool ok = n >= 0 && t >= 0;
  if (ok && n > 0) {
    std::vector<char> buf(size_t(n) * H5Tget_size(t));
    ok = H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
  }
  if (!ok) std::printf("dataset %s unreadable\n", name);
  *static_cast<bool*>(failed) |= !ok;
  if (s >= 0) H5Sclose(s);
  if (t >= 0) H5Tclose(t);
  if (d >= 0) H5Dclose(d);
  return 0;
}

herr_t read_attribute(hid_t loc, const char* name, const H5A_info_t*, void* failed) {
  hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  hid_t t = a < 0 ? -1 : H5Aget_type(a);
  hid_t s = a < 0 ? -1 : H5Aget_space(a);
  bool ok = t >= 0 && s >= 0;
  if (ok) {
    std::vector<char> buf(size_t(H5Sget_simple_extent_npoints(s)) * H5Tget_size(t) + 1);
    ok = H5Aread(a, t, buf.data()) >= 0;
    double step = 0;
    if (ok && std::string_view(name) == "step" && H5Aread(a, H5T_NATIVE_DOUBLE, &step) >= 0)
      std::printf("step %.0f\n", step);
  }
  if (!ok) std::printf("attribute %s unreadable\n", name);
  *static_cast<bool*>(failed) |= !ok;
  if (s >= 0) H5Sclose(s);
  if (t >= 0) H5Tclose(t);
  if (a >= 0) H5Aclose(a);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t f = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    std::printf("%s: not an HDF5 file HDF5 can open\n", argv[1]);
    return 1;
  }
  bool failed = false;
  if (H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, read_dataset, &failed) < 0) failed = true;
  if (H5Aiterate2(f, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, read_attribute, &failed) < 0) failed = true;
  H5Fclose(f);
  return failed ? 1 : 0;
}
