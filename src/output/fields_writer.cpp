// src/output — FieldsWriter: frames of fields in fields.h5 (HDF5 C API) and their XDMF 2 index.
//
// Crash safety: neither fields.h5 nor fields.xdmf is ever modified in place. HDF5 1.10 has no
// journal, and a process killed while HDF5 flushes its metadata into an existing file can leave
// the whole file unreadable, mesh included (a test that kills a writer at random moments saw
// this in about 1 of 60 kills). So a frame is added to a copy, fields.h5.tmp, which is closed
// and renamed over fields.h5; only then is fields.xdmf rewritten (also as a temporary renamed
// over it) to name the frame. rename() is atomic, so a run killed at any moment leaves a
// fields.h5 that was completely written and closed, and an index naming only frames in it.
// The copy is a reflink where the file system has them (XFS, Btrfs), else a kernel-side copy
// of the whole file per frame: about 0.4 s per GB here, which matters only for large outputs.
// The file keeps HDF5's default (earliest) format: a version 3 superblock would also record
// "open for writing" in the file.
#include "output/fields_writer.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "output/hdf5_util.hpp"
#include "output/output_table.hpp"
#ifdef __linux__
#include <linux/fs.h>  // FICLONE
#endif

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace grip {
namespace {

using namespace hdf5;

namespace fs = std::filesystem;

const char* const kH5Name = "fields.h5";
const char* const kXdmfName = "fields.xdmf";

/// A temporary file that is removed again unless it was renamed into place by commit().
class Temporary {
 public:
  Temporary(fs::path tmp, fs::path final_path)
      : tmp_(std::move(tmp)), final_(std::move(final_path)) {}
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  ~Temporary() {
    std::error_code ignored;
    if (!committed_) fs::remove(tmp_, ignored);
  }
  const fs::path& path() const { return tmp_; }
  void commit() {
    std::error_code ec;
    fs::rename(tmp_, final_, ec);
    if (ec)
      throw std::runtime_error("cannot rename " + tmp_.string() + " to " + final_.string() + ": " +
                               ec.message());
    committed_ = true;
  }

 private:
  fs::path tmp_, final_;
  bool committed_ = false;
};

/// Copies from to to: a reflink (no data copied) where the file system supports it.
void clone_file(const fs::path& from, const fs::path& to) {
#ifdef FICLONE
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in >= 0) {
    const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const bool cloned = out >= 0 && ::ioctl(out, FICLONE, in) == 0;
    if (out >= 0) ::close(out);
    ::close(in);
    if (cloned) return;
  }
#endif
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw std::runtime_error("cannot copy " + from.string() + " to " + to.string() + ": " +
                             ec.message());
}

/// Writes a contiguous dataset loc/name of shape dims (1-D or 2-D) from data in memory type mem.
void write_dataset(hid_t loc, const std::string& name, const std::string& object, hid_t file_type,
                   hid_t mem_type, std::vector<hsize_t> dims, const void* data,
                   const std::string& path, hsize_t stride = 0, const int* columns = nullptr) {
  Space space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), path,
                    "create dataspace for " + object));
  Dataset set(check(
      H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      path, "create dataset " + object));
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  // HDF5 refuses a null buffer even for zero elements (an empty mesh or field)
  if (count > 0 && stride > 0 && columns) {
    // component c of each file row from memory column columns[c] of rows of `stride` values
    const hsize_t cols = dims.size() > 1 ? dims[1] : 1;
    const hsize_t mem_dims[2] = {dims[0], stride}, file_dims[2] = {dims[0], cols};
    Space mem(check(H5Screate_simple(2, mem_dims, nullptr), path, "create memory space"));
    Space file(check(H5Screate_simple(2, file_dims, nullptr), path, "create file space"));
    for (hsize_t c = 0; c < cols; ++c) {
      const hsize_t ms[2] = {0, static_cast<hsize_t>(columns[c])}, fs[2] = {0, c};
      const hsize_t block[2] = {dims[0], 1};
      check(H5Sselect_hyperslab(mem.get(), H5S_SELECT_SET, ms, nullptr, block, nullptr), path,
            "select a component of " + object);
      check(H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, fs, nullptr, block, nullptr), path,
            "select a component of " + object);
      check(H5Dwrite(set.get(), mem_type, mem.get(), file.get(), H5P_DEFAULT, data), path,
            "write dataset " + object);
    }
  } else if (count > 0 && stride > 0) {
    // memory rows of `stride` values, of which the first dims[1] (or 1) are the dataset's
    const hsize_t cols = dims.size() > 1 ? dims[1] : 1;
    const hsize_t mem_dims[2] = {dims[0], stride}, start[2] = {0, 0}, block[2] = {dims[0], cols};
    Space mem(check(H5Screate_simple(2, mem_dims, nullptr), path, "create memory space"));
    check(H5Sselect_hyperslab(mem.get(), H5S_SELECT_SET, start, nullptr, block, nullptr), path,
          "select the components of " + object);
    check(H5Dwrite(set.get(), mem_type, mem.get(), H5S_ALL, H5P_DEFAULT, data), path,
          "write dataset " + object);
  } else if (count > 0) {
    check(H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path,
          "write dataset " + object);
  }
  check(set.close(), path, "close dataset " + object);
}

std::string frame_name(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06d", frame);
  return buf;
}

std::string full_precision(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const char* attribute_type(int components) {
  switch (components) {
    case 1:
      return "Scalar";
    case 3:
      return "Vector";
    case 6:
      return "Tensor6";  // XDMF order xx xy xz yy yz zz, which ParaView labels XX YY ZZ XY YZ XZ
    case 9:
      return "Tensor";  // row-major xx xy xz yx yy yz zx zy zz
  }
  return nullptr;
}

/// Rejects what would make a bad dataset or XDMF attribute before anything is written.
void check_fields(const std::vector<FieldsWriter::Field>& fields, int rows, const char* kind) {
  for (const auto& f : fields) {
    if (f.name.empty() || f.name.find_first_of("/&<>\"'") != std::string::npos)
      throw std::invalid_argument(std::string("FieldsWriter: bad ") + kind + " field name '" +
                                  f.name + "' (empty or has one of / & < > \" ')");
    if (!attribute_type(f.components))
      throw std::invalid_argument("FieldsWriter: field " + f.name + " has " +
                                  std::to_string(f.components) +
                                  " components (allowed: 1, 3, 6, 9)");
    if (rows > 0 && !f.values)
      throw std::invalid_argument("FieldsWriter: field " + f.name + " has no values");
  }
}

/// One <DataItem> naming a dataset of fields.h5 by relative file name, so the directory moves.
void data_item(std::ostream& os, const char* indent, const char* number_type, int precision,
               const std::string& dims, const std::string& object) {
  os << indent << "<DataItem Format=\"HDF\" NumberType=\"" << number_type << "\" Precision=\""
     << precision << "\" Dimensions=\"" << dims << "\">" << kH5Name << ':' << object
     << "</DataItem>\n";
}

/// A text attribute of dataset loc/name: its center ("Node" or "Cell", which says what a copied
/// frame's field belongs to: the row count alone does not when a mesh has as many nodes as
/// elements) and its units (from the output table).
void write_text_attribute(hid_t loc, const std::string& name, const char* attr, const char* value,
                          const std::string& object, const std::string& path) {
  Dataset set(check(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), path, "open dataset " + object));
  const hid_t type = check(H5Tcopy(H5T_C_S1), path, "create string type");
  H5Tset_size(type, std::max<size_t>(1, std::strlen(value)));
  Space scalar(check(H5Screate(H5S_SCALAR), path, "create dataspace for " + std::string(attr)));
  const hid_t a = H5Acreate2(set.get(), attr, type, scalar.get(), H5P_DEFAULT, H5P_DEFAULT);
  const herr_t w = a >= 0 ? H5Awrite(a, type, value) : -1;
  if (a >= 0) H5Aclose(a);
  H5Tclose(type);
  check(w, path, "write attribute " + object + "/" + attr);
  check(set.close(), path, "close dataset " + object);
}

/// "Node", "Cell" or "" (no attribute: a file of an earlier grip)
std::string read_center(hid_t set) {
  if (H5Aexists(set, "center") <= 0) return "";
  const hid_t a = H5Aopen(set, "center", H5P_DEFAULT);
  if (a < 0) return "";
  const hid_t type = H5Aget_type(a);
  std::string value(type >= 0 ? H5Tget_size(type) : 0, '\0');
  if (type < 0 || H5Aread(a, type, value.data()) < 0) value.clear();
  if (type >= 0) H5Tclose(type);
  H5Aclose(a);
  return value.c_str();  // up to a terminating zero, if any
}

/// Rows and components of a 1-D or 2-D dataset (components 1 for 1-D).
std::pair<hsize_t, hsize_t> shape(hid_t set) {
  Space sp(H5Dget_space(set));
  hsize_t dims[2] = {0, 1};
  const int rank = sp.get() >= 0 ? H5Sget_simple_extent_ndims(sp.get()) : -1;
  if (rank < 1 || rank > 2) return {0, 0};
  H5Sget_simple_extent_dims(sp.get(), dims, nullptr);
  return {dims[0], rank == 2 ? dims[1] : 1};
}

using FieldNames = std::vector<std::pair<std::string, int>>;
struct CarriedFrames {
  std::vector<double> times;
  std::vector<FieldNames> node_names, element_names;
};

/// Copies the frames of earlier.file before earlier.before into file (a restart's fields.h5);
/// returns their times and fields, for the index.
CarriedFrames copy_earlier(hid_t file, const FieldsWriter::Earlier& earlier, int num_nodes,
                           int num_elements) {
  CarriedFrames w;
  const std::string& src_path = earlier.file;
  File src(check(H5Fopen(src_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), src_path, "open file"));
  {
    Dataset c(check(H5Dopen2(src.get(), "/mesh/coordinates", H5P_DEFAULT), src_path,
                    "open dataset /mesh/coordinates"));
    Dataset h(check(H5Dopen2(src.get(), "/mesh/connectivity", H5P_DEFAULT), src_path,
                    "open dataset /mesh/connectivity"));
    if (shape(c.get()).first != hsize_t(num_nodes) || shape(h.get()).first != hsize_t(num_elements))
      throw std::runtime_error(src_path + ": the mesh has other counts than this run's");
  }
  const double limit = earlier.before * (1 - 1e-12);
  for (int f = 0;; ++f) {
    const std::string group = frame_name(f), where = "/" + group;
    if (H5Lexists(src.get(), group.c_str(), H5P_DEFAULT) <= 0) break;
    Group g(
        check(H5Gopen2(src.get(), group.c_str(), H5P_DEFAULT), src_path, "open group " + where));
    double t = 0;
    {
      Attribute time(check(H5Aopen(g.get(), "time", H5P_DEFAULT), src_path,
                           "open attribute " + where + "/time"));
      check(H5Aread(time.get(), H5T_NATIVE_DOUBLE, &t), src_path,
            "read attribute " + where + "/time");
    }
    if (!(t < limit)) break;  // frames are in time order: the rest is at or after `before`
    std::vector<std::string> names;
    auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
      static_cast<std::vector<std::string>*>(out)->push_back(name);
      return 0;
    };
    hsize_t idx = 0;
    check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect, &names), src_path,
          "list group " + where);
    std::vector<std::pair<std::string, int>> node_names, element_names;
    for (const auto& n : names) {
      Dataset set(check(H5Dopen2(g.get(), n.c_str(), H5P_DEFAULT), src_path,
                        "open dataset " + where + "/" + n));
      const auto [rows, comps] = shape(set.get());
      std::string center = read_center(set.get());
      if (center.empty()) center = rows == hsize_t(num_nodes) ? "Node" : "Cell";
      if ((center == "Node" && rows != hsize_t(num_nodes)) ||
          (center == "Cell" && rows != hsize_t(num_elements)) || !attribute_type(int(comps)))
        throw std::runtime_error(src_path + ": " + where + "/" + n +
                                 " is not a field of this mesh");
      (center == "Node" ? node_names : element_names).emplace_back(n, static_cast<int>(comps));
    }
    check(H5Ocopy(src.get(), group.c_str(), file, group.c_str(), H5P_DEFAULT, H5P_DEFAULT),
          src_path, "copy group " + where);
    w.times.push_back(t);
    w.node_names.push_back(std::move(node_names));
    w.element_names.push_back(std::move(element_names));
  }
  return w;
}

}  // namespace

FieldsWriter::FieldsWriter(const std::string& directory, const std::vector<double>& x0,
                           const std::vector<std::array<int, 8>>& hex)
    : FieldsWriter(directory, x0, hex, Earlier{}) {}

FieldsWriter::FieldsWriter(const std::string& directory, const std::vector<double>& x0,
                           const std::vector<std::array<int, 8>>& hex, const Earlier& earlier)
    : dir_(directory),
      num_nodes_(static_cast<int>(x0.size() / 3)),
      num_elements_(static_cast<int>(hex.size())) {
  static_assert(sizeof(std::array<int, 8>) == 8 * sizeof(int), "hex rows must be contiguous");
  if (x0.size() % 3 != 0)
    throw std::invalid_argument("FieldsWriter: coordinates are not [num_nodes][3]");
  try {
    fs::create_directories(dir_);
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error("cannot create output directory " + dir_ + ": " + e.what());
  }
  silence_hdf5();
  const std::string path = dir_ + "/" + kH5Name;
  Temporary tmp(path + ".tmp", path);
  File file(check(H5Fcreate(tmp.path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), path,
                  "create file"));
  Group mesh(check(H5Gcreate2(file.get(), "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                   "create group /mesh"));
  const auto n = static_cast<hsize_t>(num_nodes_), e = static_cast<hsize_t>(num_elements_);
  write_dataset(mesh.get(), "coordinates", "/mesh/coordinates", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                {n, 3}, x0.data(), path);
  write_dataset(mesh.get(), "connectivity", "/mesh/connectivity", H5T_STD_I32LE, H5T_NATIVE_INT,
                {e, 8}, hex.data(), path);
  check(mesh.close(), path, "close group /mesh");
  // the earlier file is read before the rename below replaces it (a restart in place)
  if (!earlier.file.empty()) {
    CarriedFrames c = copy_earlier(file.get(), earlier, num_nodes_, num_elements_);
    times_ = std::move(c.times);
    node_names_ = std::move(c.node_names);
    element_names_ = std::move(c.element_names);
    carried_ = frames_written();
  }
  check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), path, "flush file");
  check(file.close(), path, "close file");
  // An index left by an earlier run in this directory would name frames about to be lost
  // (removed only now: a failure above leaves the directory as it was).
  std::error_code ec;
  fs::remove(fs::path(dir_) / kXdmfName, ec);
  if (ec) throw std::runtime_error("cannot remove old " + dir_ + "/" + kXdmfName);
  tmp.commit();
  write_xdmf();
}

void FieldsWriter::write_frame(double t, const std::vector<Field>& node_fields,
                               const std::vector<Field>& element_fields) {
  check_fields(node_fields, num_nodes_, "node");
  check_fields(element_fields, num_elements_, "element");
  silence_hdf5();
  const int frame = frames_written();
  const std::string path = dir_ + "/" + kH5Name, group = frame_name(frame);
  const std::string where = "/" + group;

  // The frame goes into a copy (see the top of this file); on a throw the copy is removed and
  // fields.h5 is as it was. Messages name fields.h5, the file the user knows.
  Temporary tmp(path + ".tmp", path);
  clone_file(path, tmp.path());
  File file(check(H5Fopen(tmp.path().c_str(), H5F_ACC_RDWR, H5P_DEFAULT), path, "open file"));
  Group g(check(H5Gcreate2(file.get(), group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                "create group " + where));
  {
    Space scalar(check(H5Screate(H5S_SCALAR), path, "create dataspace for time"));
    Attribute time(
        check(H5Acreate2(g.get(), "time", H5T_IEEE_F64LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
              path, "create attribute " + where + "/time"));
    check(H5Awrite(time.get(), H5T_NATIVE_DOUBLE, &t), path, "write attribute " + where + "/time");
    check(time.close(), path, "close attribute " + where + "/time");
  }
  std::vector<std::pair<std::string, int>> node_names, element_names;
  const char* center = nullptr;
  auto write = [&](const std::vector<Field>& fields, int rows, auto& names) {
    for (const auto& f : fields) {
      std::vector<hsize_t> dims{static_cast<hsize_t>(rows)};
      if (f.components > 1) dims.push_back(static_cast<hsize_t>(f.components));
      // rows of memory wider than the field, or a column map: a strided write
      const bool strided = f.stride > 0 && (f.stride > f.components || f.columns);
      const hsize_t stride = strided ? static_cast<hsize_t>(f.stride) : 0;
      write_dataset(g.get(), f.name, where + "/" + f.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims,
                    f.values, path, stride, stride ? f.columns : nullptr);
      write_text_attribute(g.get(), f.name, "center", center, where + "/" + f.name, path);
      const OutputEntry* e = find_output(
          std::strcmp(center, "Node") == 0 ? "fields.h5 (nodes)" : "fields.h5 (elements)", f.name);
      if (e)
        write_text_attribute(g.get(), f.name, "units", e->unit.c_str(), where + "/" + f.name, path);
      names.emplace_back(f.name, f.components);
    }
  };
  center = "Node";
  write(node_fields, num_nodes_, node_names);
  center = "Cell";
  write(element_fields, num_elements_, element_names);
  check(g.close(), path, "close group " + where);
  check(H5Fflush(file.get(), H5F_SCOPE_LOCAL), path, "flush file");
  check(file.close(), path, "close file");
  tmp.commit();

  // Only now, with the frame closed in fields.h5, may the index name it.
  times_.push_back(t);
  node_names_.push_back(std::move(node_names));
  element_names_.push_back(std::move(element_names));
  write_xdmf();
}

void FieldsWriter::write_xdmf() const {
  const std::string n = std::to_string(num_nodes_), e = std::to_string(num_elements_);
  std::ostringstream os;
  os << "<?xml version=\"1.0\" ?>\n"
     << "<Xdmf Version=\"2.0\">\n"
     << "  <Domain>\n"
     << "    <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  // Before the first frame the collection holds the bare mesh at time 0, so that ParaView has
  // a grid to show (the mesh can be checked while the run starts) instead of an empty collection.
  const bool mesh_only = times_.empty();
  const int grids = mesh_only ? 1 : frames_written();
  for (int f = 0; f < grids; ++f) {
    const std::string name = mesh_only ? "mesh" : frame_name(f);
    os << "      <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << full_precision(mesh_only ? 0.0 : times_[f]) << "\"/>\n"
       << "        <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"" << e << "\">\n";
    data_item(os, "          ", "Int", 4, e + " 8", "/mesh/connectivity");
    os << "        </Topology>\n"
       << "        <Geometry GeometryType=\"XYZ\">\n";
    data_item(os, "          ", "Float", 8, n + " 3", "/mesh/coordinates");
    os << "        </Geometry>\n";
    if (!mesh_only) {
      auto attributes = [&](const auto& names, const char* center, const std::string& rows) {
        for (const auto& [field, components] : names) {
          os << "        <Attribute Name=\"" << field << "\" AttributeType=\""
             << attribute_type(components) << "\" Center=\"" << center << "\">\n";
          data_item(os, "          ", "Float", 8,
                    components == 1 ? rows : rows + " " + std::to_string(components),
                    "/" + name + "/" + field);
          os << "        </Attribute>\n";
        }
      };
      attributes(node_names_[f], "Node", n);
      attributes(element_names_[f], "Cell", e);
    }
    os << "      </Grid>\n";
  }
  os << "    </Grid>\n"
     << "  </Domain>\n"
     << "</Xdmf>\n";

  // Written in full to a temporary and renamed over the index: rename is atomic, so a reader
  // (or a killed run) sees either the old index or the new one, never a partial file.
  const std::string path = dir_ + "/" + kXdmfName;
  Temporary tmp(path + ".tmp", path);
  {
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    const std::string text = os.str();
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error(tmp.path().string() + ": cannot write");
  }
  tmp.commit();
}

}  // namespace grip
