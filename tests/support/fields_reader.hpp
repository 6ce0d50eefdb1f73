#pragma once
// Test support: reads datasets of fields.h5 (the reference coordinates and the fields of the
// last frame, or of every frame with its time) with the HDF5 C API, for tests that check field
// outputs.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace grip_test {

inline std::vector<double> read_dataset(hid_t f, const std::string& path) {
  hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("no dataset " + path);
  hid_t sp = H5Dget_space(d);
  std::vector<double> v(H5Sget_simple_extent_npoints(sp));
  const herr_t st = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(sp);
  H5Dclose(d);
  if (st < 0) throw std::runtime_error("cannot read " + path);
  return v;
}

/// Reference coordinates [n][3] and the named node field of the last frame.
struct LastFrame {
  std::vector<double> x;
  std::vector<double> field;
};

inline LastFrame read_last_frame(const std::string& file, const std::string& field) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  int last = -1;
  for (int i = 0; i < 100000; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d", i);
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) break;
    last = i;
  }
  LastFrame out;
  char name[64];
  std::snprintf(name, sizeof name, "/frame_%06d/", last);
  out.x = read_dataset(f, "/mesh/coordinates");
  out.field = read_dataset(f, std::string(name) + field);
  H5Fclose(f);
  return out;
}

/// The time of every frame and the named node fields of each (fields[k][frame]).
struct Frames {
  std::vector<double> time;
  std::vector<std::vector<std::vector<double>>> fields;
};

inline Frames read_frames(const std::string& file, const std::vector<std::string>& names) {
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  Frames out;
  out.fields.resize(names.size());
  for (int i = 0; i < 100000; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d", i);
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) break;
    double t = 0;
    hid_t a = H5Aopen_by_name(f, name, "time", H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = a < 0 ? -1 : H5Aread(a, H5T_NATIVE_DOUBLE, &t);
    if (a >= 0) H5Aclose(a);
    if (st < 0) {
      H5Fclose(f);
      throw std::runtime_error(std::string("no time attribute on ") + name);
    }
    out.time.push_back(t);
    for (size_t k = 0; k < names.size(); ++k)
      out.fields[k].push_back(read_dataset(f, std::string(name) + "/" + names[k]));
  }
  H5Fclose(f);
  return out;
}

}  // namespace grip_test
