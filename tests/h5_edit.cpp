// h5_edit: makes the checkpoint of an older talus from a current one, for restart tests.
//   h5_edit FILE unlink NAME          removes a dataset or group (e.g. the fluid state)
//   h5_edit FILE drop-column NAME K   removes column K of a 2-D double dataset (e.g. the series)
#include <hdf5.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

static int drop_column(hid_t f, const char* name, hsize_t k) {
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  if (d < 0) return 1;
  const hid_t sp = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  const bool ok = H5Sget_simple_extent_ndims(sp) == 2 && H5Sget_simple_extent_dims(sp, dims, nullptr) == 2 && k < dims[1];
  std::vector<double> a(dims[0] * dims[1]), b;
  if (ok && !a.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data());
  H5Sclose(sp);
  H5Dclose(d);
  if (!ok) return 1;
  for (hsize_t i = 0; i < dims[0]; ++i)
    for (hsize_t j = 0; j < dims[1]; ++j)
      if (j != k) b.push_back(a[i * dims[1] + j]);
  if (H5Ldelete(f, name, H5P_DEFAULT) < 0) return 1;
  hsize_t nd[2] = {dims[0], dims[1] - 1};
  const hid_t s2 = H5Screate_simple(2, nd, nullptr);
  const hid_t d2 = H5Dcreate2(f, name, H5T_NATIVE_DOUBLE, s2, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t rc = b.empty() ? 0 : H5Dwrite(d2, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, b.data());
  H5Dclose(d2);
  H5Sclose(s2);
  return rc < 0 ? 1 : 0;
}

int main(int argc, char** argv) {
  const std::string op = argc > 2 ? argv[2] : "";
  if (!((op == "unlink" && argc == 4) || (op == "drop-column" && argc == 5))) {
    std::fprintf(stderr, "usage: h5_edit FILE unlink NAME | h5_edit FILE drop-column NAME K\n");
    return 2;
  }
  const hid_t f = H5Fopen(argv[1], H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return 1;
  const int rc = op == "unlink" ? (H5Ldelete(f, argv[3], H5P_DEFAULT) < 0 ? 1 : 0)
                                : drop_column(f, argv[3], std::strtoull(argv[4], nullptr, 10));
  H5Fclose(f);
  return rc;
}
