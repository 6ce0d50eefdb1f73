#pragma once
// Small RAII and error helpers over HDF5's C API, shared by the writers of fields.h5 and of
// checkpoints. Include after <hdf5.h> is available (grip_core's private include path).
#include <hdf5.h>

#include <stdexcept>
#include <string>

namespace grip::hdf5 {

/// Owns one HDF5 identifier and closes it with Close, so that nothing stays open on a throw.
/// close() is for the normal path, where a failing close must be reported.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) Close(id_);
  }
  hid_t get() const { return id_; }
  herr_t close() {
    herr_t status = id_ >= 0 ? Close(id_) : 0;
    id_ = -1;
    return status;
  }

 private:
  hid_t id_;
};
using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Space = Handle<H5Sclose>;
using Dataset = Handle<H5Dclose>;
using Attribute = Handle<H5Aclose>;

/// HDF5 prints its error stack to stderr by default; we report errors as exceptions instead.
inline void silence_hdf5() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

/// The innermost message of HDF5's error stack (the most specific one, e.g. "name already
/// exists" or an errno text), to append to our own message.
inline std::string hdf5_detail() {
  std::string detail;
  auto first = [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
    if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, first, &detail);
  return detail.empty() ? std::string() : " (" + detail + ")";
}

/// Throws "<path>: cannot <what> (<hdf5 detail>)" if an HDF5 call returned a negative value.
template <typename T>
T check(T status, const std::string& path, const std::string& what) {
  if (status < 0) throw std::runtime_error(path + ": cannot " + what + hdf5_detail());
  return status;
}

}  // namespace grip::hdf5
