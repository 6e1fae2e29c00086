// Writes the HDF5 seeds in fuzz/corpus/hdf5 (PySPH layout: /particles/fluid/arrays/{x,y,z,rho,tag}; 3D,
// 2D float32, and chunked + deflated), since no h5py is needed for the build. Usage: make_hdf5_seeds DIR [outside]
//   gcc make_hdf5_seeds.c -I/usr/include/hdf5/serial -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5
// It also writes the seeds of data outside the file (fuzz/corpus/hdf5_outside, also in hdf5): external
// links, HDF5 external storage and virtual datasets whose targets are named relatively ("target.h5",
// "raw.bin"), which the hdf5_outside harness places beside each input so that following one would succeed.
#include <hdf5.h>
#include <stdio.h>
#include <string.h>
static void ds(hid_t g, const char* name, hid_t type, const void* v, hsize_t n, int chunked) {
  hid_t s = H5Screate_simple(1, &n, NULL);
  hid_t p = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked) { hsize_t c = 2; H5Pset_chunk(p, 1, &c); H5Pset_deflate(p, 1); }
  hid_t d = H5Dcreate2(g, name, type, s, H5P_DEFAULT, p, H5P_DEFAULT);
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Dclose(d); H5Pclose(p); H5Sclose(s);
}
static void file(const char* path, int dim, int chunked, int floats) {
  hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t p = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t fl = H5Gcreate2(p, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t a = H5Gcreate2(fl, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  double x[4] = {0, 1, 0, 1}, y[4] = {0, 0, 1, 1}, z[4] = {0, 0.5, 0.25, 1}, rho[4] = {1000, 1001, 999, 1000.5};
  float xf[4] = {0, 1, 0, 1}, yf[4] = {0, 0, 1, 1};
  int tag[4] = {0, 1, 2, -1};
  if (floats) { ds(a, "x", H5T_NATIVE_FLOAT, xf, 4, chunked); ds(a, "y", H5T_NATIVE_FLOAT, yf, 4, chunked); }
  else { ds(a, "x", H5T_NATIVE_DOUBLE, x, 4, chunked); ds(a, "y", H5T_NATIVE_DOUBLE, y, 4, chunked); }
  if (dim == 3) ds(a, "z", H5T_NATIVE_DOUBLE, z, 4, chunked);
  ds(a, "rho", H5T_NATIVE_DOUBLE, rho, 4, chunked);
  ds(a, "tag", H5T_NATIVE_INT, tag, 4, chunked);
  H5Gclose(a); H5Gclose(fl); H5Gclose(p); H5Fclose(f);
}
// The arrays group of a 3-D file whose `name` dataset is left to the caller; *f gets the file.
static hid_t arrays_without(const char* path, const char* name, hid_t* f) {
  double x[4] = {0, 1, 0, 1}, y[4] = {0, 0, 1, 1}, z[4] = {0, 0.5, 0.25, 1};
  *f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  hid_t p = H5Gcreate2(*f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t fl = H5Gcreate2(p, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t a = H5Gcreate2(fl, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (strcmp(name, "x")) ds(a, "x", H5T_NATIVE_DOUBLE, x, 4, 0);
  if (strcmp(name, "y")) ds(a, "y", H5T_NATIVE_DOUBLE, y, 4, 0);
  if (strcmp(name, "z")) ds(a, "z", H5T_NATIVE_DOUBLE, z, 4, 0);
  H5Gclose(fl); H5Gclose(p);
  return a;
}
static void external_link(const char* path, const char* name) {
  hid_t f, a = arrays_without(path, name, &f);
  H5Lcreate_external("target.h5", "/particles/fluid/arrays/x", a, name, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(a); H5Fclose(f);
}
// A soft link whose path runs through an external link to the target's arrays group.
static void soft_through_external(const char* path) {
  hid_t f, a = arrays_without(path, "x", &f);
  H5Lcreate_external("target.h5", "/particles/fluid/arrays", f, "/elsewhere", H5P_DEFAULT, H5P_DEFAULT);
  H5Lcreate_soft("/elsewhere/x", a, "x", H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(a); H5Fclose(f);
}
// The frame time's group beside the particles, an external link.
static void external_solver_data(const char* path) {
  hid_t f, a = arrays_without(path, "", &f);
  H5Lcreate_external("target.h5", "/particles", f, "/solver_data", H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(a); H5Fclose(f);
}
static void external_storage(const char* path, const char* name) {
  hid_t f, a = arrays_without(path, name, &f);
  double v[4] = {0, 1, 0, 1};
  hsize_t n = 4;
  hid_t s = H5Screate_simple(1, &n, NULL);
  hid_t p = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_external(p, "raw.bin", 0, sizeof v);
  hid_t d = H5Dcreate2(a, name, H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, p, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Dclose(d); H5Pclose(p); H5Sclose(s); H5Gclose(a); H5Fclose(f);
}
// x mapped from `source`'s x ("." is this file's own y).
static void virtual_dataset(const char* path, const char* source) {
  hid_t f, a = arrays_without(path, "x", &f);
  hsize_t n = 4;
  hid_t s = H5Screate_simple(1, &n, NULL);
  hid_t p = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_virtual(p, s, source, strcmp(source, ".") ? "/particles/fluid/arrays/x" : "/particles/fluid/arrays/y", s);
  hid_t d = H5Dcreate2(a, "x", H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, p, H5P_DEFAULT);
  H5Dclose(d); H5Pclose(p); H5Sclose(s); H5Gclose(a); H5Fclose(f);
}
int main(int argc, char** argv) {
  char path[4096];
  if (argc == 3 && !strcmp(argv[2], "outside")) {
    snprintf(path, sizeof path, "%s/external_link_x.h5", argv[1]); external_link(path, "x");
    snprintf(path, sizeof path, "%s/external_link_rho.h5", argv[1]); external_link(path, "rho");
    snprintf(path, sizeof path, "%s/soft_through_external.h5", argv[1]); soft_through_external(path);
    snprintf(path, sizeof path, "%s/external_solver_data.h5", argv[1]); external_solver_data(path);
    snprintf(path, sizeof path, "%s/external_storage_x.h5", argv[1]); external_storage(path, "x");
    snprintf(path, sizeof path, "%s/external_storage_rho.h5", argv[1]); external_storage(path, "rho");
    snprintf(path, sizeof path, "%s/virtual_other.h5", argv[1]); virtual_dataset(path, "target.h5");
    snprintf(path, sizeof path, "%s/virtual_same.h5", argv[1]); virtual_dataset(path, ".");
    snprintf(path, sizeof path, "%s/fluid3d.h5", argv[1]); file(path, 3, 0, 0);
    return 0;
  }
  snprintf(path, sizeof path, "%s/fluid3d.h5", argv[1]); file(path, 3, 0, 0);
  snprintf(path, sizeof path, "%s/fluid2d_float.h5", argv[1]); file(path, 2, 0, 1);
  snprintf(path, sizeof path, "%s/fluid3d_chunked.h5", argv[1]); file(path, 3, 1, 0);
  return 0;
}
