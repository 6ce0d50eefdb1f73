// FieldsWriter: fields.h5 read back with the HDF5 C API gives exactly what was written, the
// XDMF index names exactly the frames written and only datasets that exist with the shapes it
// states, and a run killed with SIGKILL at a random moment leaves an index whose every frame
// reads back completely.
#include <gtest/gtest.h>

#include "output/fields_writer.hpp"
// grip_core keeps the HDF5 include directory private; fall back to Debian's serial location.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#else
#include <hdf5/serial/hdf5.h>
#endif

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace {

namespace fs = std::filesystem;
using grip::FieldsWriter;

fs::path test_dir(const std::string& name) {
  fs::path dir = fs::path(GRIP_BINARY_DIR "/test_tmp/fields_writer") / name;
  fs::remove_all(dir);
  return dir;
}

// Two unit hexes side by side along x: 3 x 2 x 2 = 12 nodes, node (i, j, k) = i + 3 j + 6 k.
std::vector<double> mesh_x0() {
  std::vector<double> x0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) x0.insert(x0.end(), {0.5 * i, 0.25 * j, 0.125 * k});
  return x0;
}
std::vector<std::array<int, 8>> mesh_hex() {
  std::vector<std::array<int, 8>> hex;
  for (int i = 0; i < 2; ++i) hex.push_back({i, i + 1, i + 4, i + 3, i + 6, i + 7, i + 10, i + 9});
  return hex;
}

// Field values of frame f that no rounding could reproduce by accident.
struct FrameData {
  double t;
  std::vector<double> displacement, pressure, stress;
};
FrameData frame_data(int f) {
  FrameData d;
  d.t = (f + 1) / 3.0e3;
  for (int i = 0; i < 12 * 3; ++i) d.displacement.push_back(f + i / 7.0);
  for (int i = 0; i < 12; ++i) d.pressure.push_back(-f * 1e6 + i / 11.0);
  for (int i = 0; i < 2 * 6; ++i) d.stress.push_back(f * 1e8 + i / 13.0);
  return d;
}
void write_frame_data(FieldsWriter& w, const FrameData& d) {
  w.write_frame(
      d.t, {{"displacement", 3, d.displacement.data()}, {"contact_pressure", 1, d.pressure.data()}},
      {{"stress", 6, d.stress.data()}});
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every element closes in order and the root is <Xdmf>: enough XML for what the writer emits.
bool tags_balanced(const std::string& xml) {
  static const std::regex tag(R"(<(/?)([A-Za-z_][\w:.-]*)[^>]*?(/?)>)");
  std::vector<std::string> open;
  bool root_seen = false;
  for (std::sregex_iterator it(xml.begin(), xml.end(), tag), end; it != end; ++it) {
    const std::string name = (*it)[2];
    if ((*it)[1].length() > 0) {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if ((*it)[3].length() == 0) {
      if (open.empty()) {
        if (root_seen || name != "Xdmf") return false;
        root_seen = true;
      }
      open.push_back(name);
    }
  }
  return root_seen && open.empty();
}

std::vector<double> times_of(const std::string& xml) {
  static const std::regex time(R"re(<Time Value="([^"]+)")re");
  std::vector<double> times;
  for (std::sregex_iterator it(xml.begin(), xml.end(), time), end; it != end; ++it)
    times.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  return times;
}

// Each <DataItem> of the index: the dataset it names and the dimensions it states.
struct Reference {
  std::string object;
  std::vector<hsize_t> dims;
};
std::vector<Reference> references_of(const std::string& xml) {
  static const std::regex item(
      R"re(<DataItem[^>]*Dimensions="([0-9 ]+)"[^>]*>\s*fields\.h5:(/[\w/]+)\s*</DataItem>)re");
  std::vector<Reference> refs;
  for (std::sregex_iterator it(xml.begin(), xml.end(), item), end; it != end; ++it) {
    Reference r{(*it)[2], {}};
    std::istringstream dims((*it)[1]);
    for (hsize_t d; dims >> d;) r.dims.push_back(d);
    refs.push_back(r);
  }
  return refs;
}

// The frame groups an index names, from its DataItem references.
std::set<std::string> frames_of(const std::vector<Reference>& refs) {
  std::set<std::string> frames;
  for (const auto& r : refs)
    if (r.object.rfind("/frame_", 0) == 0) frames.insert(r.object.substr(1, 12));
  return frames;
}

// Whether every link along the path exists (H5Lexists fails on a missing intermediate group).
bool object_exists(hid_t file, const std::string& object) {
  for (size_t pos = object.find('/', 1);; pos = object.find('/', pos + 1)) {
    const std::string prefix = object.substr(0, pos);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

std::vector<hsize_t> dims_of(hid_t set) {
  hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(H5Sget_simple_extent_ndims(space), 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  return dims;
}

// Reads a whole dataset as double (or int when T = int); fails the test if it cannot.
template <typename T>
std::vector<T> read_all(hid_t file, const std::string& object, std::vector<hsize_t>* dims) {
  std::vector<T> values;
  hid_t set = H5Dopen2(file, object.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << object;
  if (set < 0) return values;
  *dims = dims_of(set);
  hsize_t count = 1;
  for (hsize_t d : *dims) count *= d;
  values.resize(count);
  hid_t type = std::is_same<T, int>::value ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
  EXPECT_GE(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << object;
  H5Dclose(set);
  return values;
}

double time_attribute(hid_t file, const std::string& group) {
  double t = -1;
  hid_t a = H5Aopen_by_name(file, group.c_str(), "time", H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << group;
  if (a >= 0) {
    EXPECT_GE(H5Aread(a, H5T_NATIVE_DOUBLE, &t), 0) << group;
    H5Aclose(a);
  }
  return t;
}

// Checks fields.h5 and fields.xdmf in dir: the index is well formed, names frames 0..n-1
// (n >= min_frames, or exactly `exact` when >= 0), every dataset it names exists with the
// stated dimensions and holds exactly the values of frame_data(f), with the time attribute and
// <Time> both equal to frame_data(f).t. Returns the number of frames named.
int check_output(const fs::path& dir, int min_frames, int exact) {
  const std::string xml = read_text(dir / "fields.xdmf");
  EXPECT_TRUE(tags_balanced(xml)) << xml.substr(0, 2000);
  EXPECT_NE(xml.find("<Xdmf Version=\"2.0\">"), std::string::npos);
  EXPECT_NE(xml.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  const auto refs = references_of(xml);
  const auto frames = frames_of(refs);
  const auto times = times_of(xml);
  const int n = static_cast<int>(frames.size());
  EXPECT_GE(n, min_frames);
  if (exact >= 0) {
    EXPECT_EQ(n, exact);
  }
  // before the first frame the index holds the bare mesh as one grid at time 0
  EXPECT_EQ(times.size(), static_cast<size_t>(std::max(n, 1)));
  if (n == 0 && !times.empty()) {
    EXPECT_EQ(times[0], 0.0);
  }
  // frames are numbered 0..n-1 and each carries 2 mesh + 3 field references
  for (int f = 0; f < n; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d", f);
    EXPECT_EQ(frames.count(name), 1u) << name;
  }
  EXPECT_EQ(refs.size(), static_cast<size_t>(n == 0 ? 2 : 5 * n));

  hid_t file = H5Fopen((dir / "fields.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0);
  if (file < 0) return n;
  for (const auto& r : refs) {
    if (!object_exists(file, r.object)) {
      ADD_FAILURE() << "index names a missing dataset " << r.object;
      continue;
    }
    hid_t obj = H5Oopen(file, r.object.c_str(), H5P_DEFAULT);
    EXPECT_GE(obj, 0) << r.object;
    EXPECT_EQ(H5Iget_type(obj), H5I_DATASET) << r.object;
    H5Oclose(obj);
    std::vector<hsize_t> dims;
    if (r.object == "/mesh/connectivity") {
      std::vector<int> conn = read_all<int>(file, r.object, &dims);
      std::vector<int> expected;
      for (const auto& h : mesh_hex()) expected.insert(expected.end(), h.begin(), h.end());
      EXPECT_EQ(conn, expected);
    } else {
      std::vector<double> values = read_all<double>(file, r.object, &dims);
      if (r.object == "/mesh/coordinates") {
        EXPECT_EQ(values, mesh_x0());
      } else {
        const int f = std::atoi(r.object.substr(7, 6).c_str());
        const FrameData d = frame_data(f);
        const std::string field = r.object.substr(14);
        if (field == "displacement")
          EXPECT_EQ(values, d.displacement);
        else if (field == "contact_pressure")
          EXPECT_EQ(values, d.pressure);
        else if (field == "stress")
          EXPECT_EQ(values, d.stress);
        else
          ADD_FAILURE() << "unexpected dataset " << r.object;
      }
    }
    EXPECT_EQ(dims, r.dims) << r.object;
  }
  for (int f = 0; f < std::min(n, static_cast<int>(times.size())); ++f) {
    char group[32];
    std::snprintf(group, sizeof group, "/frame_%06d", f);
    EXPECT_EQ(time_attribute(file, group), frame_data(f).t) << group;
    EXPECT_EQ(times[f], frame_data(f).t) << group;
  }
  EXPECT_GE(H5Fclose(file), 0);
  return n;
}

TEST(FieldsWriter, ConstructorWritesMeshAndIndexWithoutFrames) {
  const fs::path dir = test_dir("mesh_only") / "nested";  // directory is created
  FieldsWriter w(dir.string(), mesh_x0(), mesh_hex());
  EXPECT_EQ(w.frames_written(), 0);
  EXPECT_EQ(check_output(dir, 0, 0), 0);
  // the bare mesh, so that ParaView opens the index before the first frame
  const std::string xml = read_text(dir / "fields.xdmf");
  EXPECT_NE(xml.find("fields.h5:/mesh/coordinates"), std::string::npos);
  EXPECT_NE(xml.find("fields.h5:/mesh/connectivity"), std::string::npos);
  EXPECT_EQ(xml.find("<Attribute"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "fields.xdmf.tmp"));
  EXPECT_FALSE(fs::exists(dir / "fields.h5.tmp"));
}

TEST(FieldsWriter, ThreeFramesReadBackExactly) {
  const fs::path dir = test_dir("three_frames");
  FieldsWriter w(dir.string(), mesh_x0(), mesh_hex());
  for (int f = 0; f < 3; ++f) write_frame_data(w, frame_data(f));
  EXPECT_EQ(w.frames_written(), 3);
  EXPECT_EQ(check_output(dir, 3, 3), 3);
  EXPECT_FALSE(fs::exists(dir / "fields.xdmf.tmp"));
  EXPECT_FALSE(fs::exists(dir / "fields.h5.tmp"));

  // 1-D scalar, 2-D vector and tensor datasets, 64-bit floats
  hid_t file = H5Fopen((dir / "fields.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::map<std::string, std::vector<hsize_t>> shapes = {
      {"/frame_000002/displacement", {12, 3}},
      {"/frame_000002/contact_pressure", {12}},
      {"/frame_000002/stress", {2, 6}},
      {"/mesh/coordinates", {12, 3}}};
  for (const auto& [object, shape] : shapes) {
    hid_t set = H5Dopen2(file, object.c_str(), H5P_DEFAULT);
    ASSERT_GE(set, 0) << object;
    EXPECT_EQ(dims_of(set), shape) << object;
    hid_t type = H5Dget_type(set);
    EXPECT_EQ(H5Tget_class(type), H5T_FLOAT) << object;
    EXPECT_EQ(H5Tget_size(type), 8u) << object;
    H5Tclose(type);
    H5Dclose(set);
  }
  H5Fclose(file);

  // what ParaView needs: types, centring, relative file name, full-precision time
  const std::string xml = read_text(dir / "fields.xdmf");
  const std::map<std::string, std::string> expected = {
      {"displacement", R"(AttributeType="Vector" Center="Node")"},
      {"contact_pressure", R"(AttributeType="Scalar" Center="Node")"},
      {"stress", R"(AttributeType="Tensor6" Center="Cell")"}};
  static const std::regex attribute(R"re(<Attribute Name="(\w+)"[^>]*>)re");
  int attributes = 0;
  for (std::sregex_iterator it(xml.begin(), xml.end(), attribute), end; it != end; ++it) {
    ++attributes;
    ASSERT_EQ(expected.count((*it)[1]), 1u) << it->str();
    EXPECT_NE(it->str().find(expected.at((*it)[1])), std::string::npos) << it->str();
  }
  EXPECT_EQ(attributes, 9);
  EXPECT_NE(xml.find(R"(<Topology TopologyType="Hexahedron" NumberOfElements="2">)"),
            std::string::npos);
  EXPECT_NE(xml.find(R"(<Geometry GeometryType="XYZ">)"), std::string::npos);
  EXPECT_NE(xml.find(R"(NumberType="Int" Precision="4" Dimensions="2 8")"), std::string::npos);
  EXPECT_EQ(xml.find(dir.string()), std::string::npos) << "file names must be relative";
  EXPECT_NE(xml.find("<Time Value=\"0.00033333333333333332\"/>"), std::string::npos);
}

// Fields written from columns of a larger array: a stride alone (the first components of each
// row), and a stride with a column map (a symmetric tensor stored as 6 values written as its 9
// row-major components; a column of it as a scalar): read back exactly.
TEST(FieldsWriter, StridedAndMappedColumnsReadBackExactly) {
  const fs::path dir = test_dir("columns");
  FieldsWriter w(dir.string(), mesh_x0(), mesh_hex());
  // two elements, xx yy zz xy yz xz each
  const std::vector<double> sym = {1, 2, 3, 4, 5, 6, 11, 12, 13, 14, 15, 16};
  static const int kFull[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};
  std::vector<double> nodal(12 * 4);
  for (size_t k = 0; k < nodal.size(); ++k) nodal[k] = 0.5 * double(k);
  w.write_frame(1e-3, {{"displacement", 3, nodal.data(), 4}},
                {{"stress", 9, sym.data(), 6, kFull}, {"stress_yz", 1, sym.data() + 4, 6}});
  hid_t file = H5Fopen((dir / "fields.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  std::vector<hsize_t> dims;
  EXPECT_EQ(read_all<double>(file, "/frame_000000/stress", &dims),
            (std::vector<double>{1, 4, 6, 4, 2, 5, 6, 5, 3, 11, 14, 16, 14, 12, 15, 16, 15, 13}));
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 9}));
  EXPECT_EQ(read_all<double>(file, "/frame_000000/stress_yz", &dims), (std::vector<double>{5, 15}));
  std::vector<double> u;
  for (int i = 0; i < 12; ++i)
    for (int c = 0; c < 3; ++c) u.push_back(nodal[4 * i + c]);
  EXPECT_EQ(read_all<double>(file, "/frame_000000/displacement", &dims), u);
  EXPECT_EQ(dims, (std::vector<hsize_t>{12, 3}));
  H5Fclose(file);
}

// A restart's writer starts with the frames of an earlier fields.h5 before a time: copied with
// their values, times and centres, numbered on, and named by the index; in another directory
// or in place (the earlier file is the one being replaced).
TEST(FieldsWriter, EarlierFramesBeforeATimeAreCarried) {
  const fs::path a = test_dir("earlier_a"), b = test_dir("earlier_b");
  {
    FieldsWriter w(a.string(), mesh_x0(), mesh_hex());
    for (int f = 0; f < 4; ++f) write_frame_data(w, frame_data(f));
  }
  {
    FieldsWriter w(b.string(), mesh_x0(), mesh_hex(),
                   FieldsWriter::Earlier{(a / "fields.h5").string(), frame_data(2).t});
    EXPECT_EQ(w.carried(), 2);  // frames 0 and 1: strictly before frame 2's time
    EXPECT_EQ(w.frames_written(), 2);
    EXPECT_EQ(check_output(b, 2, 2), 2);
    write_frame_data(w, frame_data(2));
    write_frame_data(w, frame_data(3));
  }
  EXPECT_EQ(check_output(b, 4, 4), 4);
  const std::string xml = read_text(b / "fields.xdmf");
  static const std::regex stress(R"re(<Attribute Name="stress"[^>]*Center="Cell">)re");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(xml.begin(), xml.end(), stress), std::sregex_iterator()),
      4);
  // a file of an earlier grip has no centre attribute: the row count decides
  hid_t file = H5Fopen((a / "fields.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* set : {"/frame_000000/stress", "/frame_000000/displacement"})
    ASSERT_GE(H5Adelete_by_name(file, set, "center", H5P_DEFAULT), 0) << set;
  H5Fclose(file);
  {
    FieldsWriter w(a.string(), mesh_x0(), mesh_hex(),
                   FieldsWriter::Earlier{(a / "fields.h5").string(), frame_data(1).t});
    EXPECT_EQ(w.carried(), 1);
  }
  EXPECT_EQ(check_output(a, 1, 1), 1);
  EXPECT_NE(
      read_text(a / "fields.xdmf").find(R"(Name="stress" AttributeType="Tensor6" Center="Cell")"),
      std::string::npos);
  // another mesh: refused, nothing replaced
  std::vector<std::array<int, 8>> one = {mesh_hex()[0]};
  try {
    FieldsWriter w(b.string(), mesh_x0(), one,
                   FieldsWriter::Earlier{(a / "fields.h5").string(), 1.0});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the mesh has other counts than this run's"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(check_output(b, 4, 4), 4);
}

TEST(FieldsWriter, ErrorsThrowAndLeaveNothingOpen) {
  const fs::path dir = test_dir("errors");
  FieldsWriter w(dir.string(), mesh_x0(), mesh_hex());
  const FrameData d = frame_data(0);
  const std::string before = read_text(dir / "fields.xdmf");
  const std::string h5_before = read_text(dir / "fields.h5");

  EXPECT_THROW(w.write_frame(0.0, {{"u", 4, d.displacement.data()}}, {}), std::invalid_argument);
  EXPECT_THROW(w.write_frame(0.0, {{"a/b", 1, d.pressure.data()}}, {}), std::invalid_argument);

  // a failure inside HDF5 half-way through a frame: the second dataset of the same name
  try {
    w.write_frame(0.0, {{"p", 1, d.pressure.data()}}, {{"p", 6, d.stress.data()}});
    ADD_FAILURE() << "duplicate field name accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fields.h5: cannot create dataset /frame_000000/p"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "HDF5 objects leaked on a throw";
  EXPECT_EQ(w.frames_written(), 0);
  EXPECT_EQ(read_text(dir / "fields.xdmf"), before);
  EXPECT_EQ(read_text(dir / "fields.h5"), h5_before) << "a failed frame changed fields.h5";
  EXPECT_FALSE(fs::exists(dir / "fields.h5.tmp"));

  // the next good frame is frame 0
  write_frame_data(w, d);
  EXPECT_EQ(check_output(dir, 1, 1), 1);

  // a fields.h5 that is not HDF5 any more
  std::ofstream(dir / "fields.h5", std::ios::trunc) << "not hdf5";
  try {
    write_frame_data(w, frame_data(1));
    ADD_FAILURE() << "wrote into a non-HDF5 file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fields.h5: cannot open file"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);
  EXPECT_EQ(w.frames_written(), 1);
  EXPECT_FALSE(fs::exists(dir / "fields.h5.tmp"));
}

// A child writes frames as fast as it can and is killed with SIGKILL at a random moment after
// its first frame; whatever the index names must then read back completely and exactly. (When
// frames were added to fields.h5 in place, about 1 kill in 60 left the whole file unreadable.)
TEST(FieldsWriter, SigkillLeavesReadableIndex) {
  std::random_device seed;
  std::mt19937 random(seed());
  std::uniform_int_distribution<int> delay_ms(20, 200);
  for (int run = 0; run < 5; ++run) {
    const int delay = delay_ms(random);
    SCOPED_TRACE("run " + std::to_string(run) + ", killed after " + std::to_string(delay) + " ms");
    const fs::path dir = test_dir("sigkill_" + std::to_string(run));
    int ready[2];
    ASSERT_EQ(pipe(ready), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(ready[0]);
      try {
        FieldsWriter w(dir.string(), mesh_x0(), mesh_hex());
        for (int f = 0;; ++f) {
          write_frame_data(w, frame_data(f));
          if (f == 0) {
            const char c = 1;
            if (write(ready[1], &c, 1) != 1) _exit(2);
            close(ready[1]);
          }
        }
      } catch (...) {
        _exit(3);
      }
    }
    close(ready[1]);
    // the delay counts from the first finished frame, so that at least one frame is named
    char c = 0;
    const ssize_t got = read(ready[0], &c, 1);
    close(ready[0]);
    if (got == 1) std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_EQ(got, 1) << "child ended before its first frame, status " << status;
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "child ended on its own, status " << status;

    ASSERT_TRUE(fs::exists(dir / "fields.xdmf"));
    const int frames = check_output(dir, 1, -1);
    std::printf("run %d: killed after %d ms with %d frames named%s%s\n", run, delay, frames,
                fs::exists(dir / "fields.h5.tmp") ? ", fields.h5.tmp left" : "",
                fs::exists(dir / "fields.xdmf.tmp") ? ", fields.xdmf.tmp left" : "");
  }
}

}  // namespace
