/* Writes suction_sliding_block.h5 for the case tests of the `hdf5` field type
 * (tests/cases/test_fields.cpp): dataset "suction", 114 doubles (one per node
 * of cases/sliding_block: base 14 x 5 nodes + block 11 x 4 nodes), all
 * 1.0e4 Pa, and dataset "too_short", 10 doubles, for the size check.
 * Build and run:  h5cc -o make_suction make_suction.c && ./make_suction */
#include <hdf5.h>

static void write(hid_t file, const char* name, int n, double v) {
  double data[200];
  for (int i = 0; i < n; ++i) data[i] = v;
  hsize_t dims[1] = {(hsize_t)n};
  hid_t space = H5Screate_simple(1, dims, NULL);
  hid_t set = H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
}

int main(void) {
  hid_t file = H5Fcreate("suction_sliding_block.h5", H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  write(file, "suction", 114, 1.0e4);
  write(file, "too_short", 10, 1.0e4);
  H5Fclose(file);
  return 0;
}
