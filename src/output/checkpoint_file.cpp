#include "output/checkpoint_file.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "output/hdf5_util.hpp"

namespace grip {

using namespace hdf5;

const std::vector<double>& CheckpointFile::get(const std::string& name) const {
  const auto it = data_.find(name);
  if (it == data_.end()) throw std::runtime_error("the checkpoint has no dataset '" + name + "'");
  return it->second;
}

std::string CheckpointFile::text(const std::string& name) const {
  const auto it = text_.find(name);
  return it == text_.end() ? std::string() : it->second;
}

namespace {

void write_text(hid_t loc, const std::string& name, const std::string& value,
                const std::string& path) {
  Handle<H5Tclose> type(check(H5Tcopy(H5T_C_S1), path, "create a string type"));
  check(H5Tset_size(type.get(), value.size() + 1), path, "size a string type");
  Space space(check(H5Screate(H5S_SCALAR), path, "create a scalar space"));
  Attribute a(
      check(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), path,
            "create attribute " + name));
  check(H5Awrite(a.get(), type.get(), value.c_str()), path, "write attribute " + name);
}

}  // namespace

void CheckpointFile::write(const std::string& path) const {
  silence_hdf5();
  const std::string tmp = path + ".tmp";
  {
    File f(check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), path,
                 "create the checkpoint"));
    write_text(f.get(), "format", "grip checkpoint " + std::to_string(kFormat), path);
    for (const auto& [name, value] : text_) write_text(f.get(), name, value, path);
    for (const auto& [name, values] : data_) {
      const hsize_t n = values.size();
      Space space(check(H5Screate_simple(1, &n, nullptr), path, "create a space for " + name));
      Dataset d(check(H5Dcreate2(f.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT),
                      path, "create dataset " + name));
      if (n > 0)
        check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              path, "write dataset " + name);
      check(d.close(), path, "close dataset " + name);
    }
    check(f.close(), path, "close the checkpoint");
  }
  std::filesystem::rename(tmp, path);
}

CheckpointFile CheckpointFile::read(const std::string& path) {
  silence_hdf5();
  CheckpointFile c;
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error(path + ": not an HDF5 file");
  File f(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "open"));
  // attributes: text
  struct Ctx {
    CheckpointFile* c;
    const std::string* path;
  } ctx{&c, &path};
  auto attr = [](hid_t loc, const char* name, const H5A_info_t*, void* p) -> herr_t {
    Ctx& x = *static_cast<Ctx*>(p);
    Attribute a(H5Aopen(loc, name, H5P_DEFAULT));
    Handle<H5Tclose> type(H5Aget_type(a.get()));
    if (H5Tget_class(type.get()) != H5T_STRING) return 0;
    std::string value(H5Tget_size(type.get()), '\0');
    if (H5Aread(a.get(), type.get(), value.data()) < 0) return -1;
    value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
    x.c->text_[name] = value;
    return 0;
  };
  check(H5Aiterate2(f.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, attr, &ctx), path,
        "read its attributes");
  auto dataset = [](hid_t loc, const char* name, const H5L_info_t*, void* p) -> herr_t {
    Ctx& x = *static_cast<Ctx*>(p);
    Dataset d(H5Dopen2(loc, name, H5P_DEFAULT));
    if (d.get() < 0) return -1;
    Space s(H5Dget_space(d.get()));
    const hssize_t n = H5Sget_simple_extent_npoints(s.get());
    if (n < 0) return -1;
    std::vector<double> v(static_cast<size_t>(n));
    if (n > 0 && H5Dread(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      return -1;
    x.c->data_[name] = std::move(v);
    return 0;
  };
  check(H5Literate(f.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, dataset, &ctx), path,
        "read its datasets");
  const std::string fmt = c.text("format");
  const std::string prefix = "grip checkpoint ";
  if (fmt.rfind(prefix, 0) != 0) throw std::runtime_error(path + ": not a grip checkpoint");
  c.format_ = std::stoi(fmt.substr(prefix.size()));
  c.text_.erase("format");
  return c;
}

}  // namespace grip
