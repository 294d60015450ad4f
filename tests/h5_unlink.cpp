// h5_unlink FILE NAME: removes the dataset or group NAME from an HDF5 file, so a test can
// make the checkpoint of an older talus (one without the fluid state) from a current one.
#include <hdf5.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: h5_unlink FILE NAME\n");
    return 2;
  }
  const hid_t f = H5Fopen(argv[1], H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) return 1;
  const herr_t rc = H5Ldelete(f, argv[2], H5P_DEFAULT);
  H5Fclose(f);
  return rc < 0 ? 1 : 0;
}
