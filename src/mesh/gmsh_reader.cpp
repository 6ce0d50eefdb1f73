// src/mesh — reader for Gmsh .msh 4.1 ASCII files (hex8 meshes with physical groups).
// The whole file is read into memory and scanned with a cursor that counts lines, so that every
// error names path:line; numbers are parsed with std::from_chars (no locale, no streams).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "mesh/mesh.hpp"

namespace grip {
namespace {

constexpr int kPoint = 15;  // Gmsh element types used here
constexpr int kLine = 1;
constexpr int kQuad = 3;
constexpr int kHex = 5;

int nodes_per_element(int type) {
  switch (type) {
    case kPoint:
      return 1;
    case kLine:
      return 2;
    case kQuad:
      return 4;
    case kHex:
      return 8;
    default:
      return 0;
  }
}

bool is_space(char c) {
  return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/// Token scanner over the file text that knows the current line number.
class Cursor {
 public:
  Cursor(const std::string& path, const std::string& text)
      : path_(path), begin_(text.data()), p_(text.data()), end_(text.data() + text.size()) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(error_line()) + ": " + what);
  }

  bool at_end() {
    skip_space();
    return p_ == end_;
  }

  /// Next whitespace-delimited token; fails with "expected <what>" at end of file.
  std::string_view token(const char* what) {
    skip_space();
    if (p_ == end_) fail(std::string("expected ") + what + ", got end of file");
    const char* start = p_;
    while (p_ != end_ && !is_space(*p_)) ++p_;
    return {start, static_cast<std::size_t>(p_ - start)};
  }

  std::int64_t integer(const char* what) {
    std::string_view t = token(what);
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size()) bad_token(what, t);
    return v;
  }

  /// An integer in [lo, hi], e.g. a count or a tag that must fit an int.
  std::int64_t integer(const char* what, std::int64_t lo, std::int64_t hi) {
    std::string_view t = token(what);
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || v < lo || v > hi) bad_token(what, t);
    return v;
  }

  double real(const char* what) {
    std::string_view t = token(what);
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) bad_token(what, t);
    return v;
  }

  /// A double-quoted string on the current line (physical names may contain spaces).
  std::string quoted(const char* what) {
    skip_space();
    if (p_ == end_ || *p_ != '"') {
      if (p_ == end_) fail(std::string("expected ") + what + ", got end of file");
      fail(std::string("expected ") + what + " in double quotes");
    }
    const char* start = ++p_;
    while (p_ != end_ && *p_ != '"' && *p_ != '\n') ++p_;
    if (p_ == end_ || *p_ != '"') fail(std::string("expected closing '\"' after ") + what);
    std::string s(start, p_);
    ++p_;
    return s;
  }

  void expect(std::string_view keyword) {
    std::string what(keyword);
    std::string_view t = token(what.c_str());
    if (t != keyword) fail("expected " + what + ", got '" + std::string(t) + "'");
  }

  /// Skips an unknown section up to and including its "$End..." line.
  void skip_section(std::string_view name) {
    std::string end_tag = "$End" + std::string(name.substr(1));
    for (;;) {
      skip_space();
      if (p_ == end_) fail("expected " + end_tag + ", got end of file");
      std::string_view t = token(end_tag.c_str());
      if (t == end_tag) return;
      // Not the end tag: skip the rest of this line without tokenizing it.
      while (p_ != end_ && *p_ != '\n') ++p_;
    }
  }

 private:
  void skip_space() {
    while (p_ != end_ && is_space(*p_)) {
      if (*p_ == '\n') ++line_;
      ++p_;
    }
  }

  [[noreturn]] void bad_token(const char* what, std::string_view t) const {
    fail(std::string("expected ") + what + ", got '" + std::string(t) + "'");
  }

  /// Line of the token just read or about to be read; at end of file, the last line of the file
  /// rather than the empty "line" after its final newline.
  int error_line() const {
    if (p_ == end_ && p_ != begin_ && *(p_ - 1) == '\n') return line_ - 1;
    return line_;
  }

  const std::string& path_;
  const char* begin_;
  const char* p_;
  const char* end_;
  int line_ = 1;
};

/// Gmsh node tag -> 0-based node id. Dense vector over [min_tag, max_tag] for the usual
/// (nearly contiguous) numbering; sorted (tag, id) pairs if the tags are very sparse, so that a
/// file with a few huge tags does not allocate gigabytes.
class NodeTagMap {
 public:
  void init(std::int64_t min_tag, std::int64_t max_tag, std::int64_t num_nodes) {
    min_ = min_tag;
    const std::int64_t range = num_nodes > 0 ? max_tag - min_tag + 1 : 0;
    dense_ = range <= 4 * num_nodes + 1024;
    if (dense_) {
      index_.assign(static_cast<std::size_t>(range), -1);
    } else {
      pairs_.reserve(static_cast<std::size_t>(num_nodes));
    }
  }

  /// Returns false if the tag was already defined (only detected here in dense mode).
  bool add(std::int64_t tag, int id) {
    if (dense_) {
      int& slot = index_[static_cast<std::size_t>(tag - min_)];
      if (slot >= 0) return false;
      slot = id;
    } else {
      pairs_.emplace_back(tag, id);
    }
    return true;
  }

  /// Sorts the sparse table; returns a duplicated tag, or -1 if there is none.
  std::int64_t finish() {
    if (dense_) return -1;
    std::sort(pairs_.begin(), pairs_.end());
    for (std::size_t i = 1; i < pairs_.size(); ++i) {
      if (pairs_[i].first == pairs_[i - 1].first) return pairs_[i].first;
    }
    return -1;
  }

  int find(std::int64_t tag) const {
    if (dense_) {
      if (tag < min_ || tag - min_ >= static_cast<std::int64_t>(index_.size())) return -1;
      return index_[static_cast<std::size_t>(tag - min_)];
    }
    auto it = std::lower_bound(pairs_.begin(), pairs_.end(), std::make_pair(tag, -1));
    return it != pairs_.end() && it->first == tag ? it->second : -1;
  }

 private:
  bool dense_ = true;
  std::int64_t min_ = 0;
  std::vector<int> index_;
  std::vector<std::pair<std::int64_t, int>> pairs_;
};

/// What the elements of one physical group contribute.
struct Group {
  std::vector<int> elements;              // dimension 3: 0-based hexahedra
  std::vector<int> nodes;                 // 0-based, with repeats until the end
  std::vector<std::array<int, 4>> quads;  // dimension 2 only, 0-based, Gmsh orientation
  std::vector<std::int64_t> quad_tags;    // Gmsh element tag of each quad, for messages
};

using EntityPhysicals = std::map<int, std::vector<int>>;  // entity tag -> physical tags

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path + ": cannot open mesh file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path + ": cannot read mesh file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(text.data(), size)) throw InputError(path + ": cannot read mesh file");
  return text;
}

void read_mesh_format(Cursor& c, const std::string& path) {
  const std::string version(c.token("the format version"));
  const std::string unsupported = path + ": only Gmsh .msh 4.1 ASCII is supported (got version ";
  if (version != "4.1") throw InputError(unsupported + version + ")");
  const std::int64_t file_type = c.integer("the file type (0 for ASCII)");
  if (file_type != 0) throw InputError(unsupported + version + " binary)");
  c.integer("the data size");
  c.expect("$EndMeshFormat");
}

void read_physical_names(Cursor& c, std::map<std::pair<int, int>, std::string>& names) {
  const std::int64_t n = c.integer("the number of physical names", 0, INT32_MAX);
  for (std::int64_t i = 0; i < n; ++i) {
    const int dim = static_cast<int>(c.integer("a physical group dimension (0-3)", 0, 3));
    const int tag = static_cast<int>(c.integer("a physical tag", INT32_MIN, INT32_MAX));
    names[{dim, std::abs(tag)}] = c.quoted("a physical name");
  }
  c.expect("$EndPhysicalNames");
}

void read_entities(Cursor& c, std::array<EntityPhysicals, 4>& physicals) {
  std::array<std::int64_t, 4> count{};
  const char* count_what[4] = {"the number of point entities", "the number of curve entities",
                               "the number of surface entities", "the number of volume entities"};
  for (int d = 0; d < 4; ++d) count[d] = c.integer(count_what[d], 0, INT32_MAX);
  for (int d = 0; d < 4; ++d) {
    for (std::int64_t i = 0; i < count[d]; ++i) {
      const int tag = static_cast<int>(c.integer("an entity tag", INT32_MIN, INT32_MAX));
      // Points have a position, higher entities a bounding box.
      const int num_coords = d == 0 ? 3 : 6;
      for (int k = 0; k < num_coords; ++k) c.real("an entity coordinate");
      const std::int64_t np = c.integer("the number of physical tags", 0, INT32_MAX);
      std::vector<int>& phys = physicals[d][tag];
      for (std::int64_t k = 0; k < np; ++k) {
        phys.push_back(
            std::abs(static_cast<int>(c.integer("a physical tag", INT32_MIN, INT32_MAX))));
      }
      if (d > 0) {
        const std::int64_t nb = c.integer("the number of bounding entities", 0, INT32_MAX);
        for (std::int64_t k = 0; k < nb; ++k) c.integer("a bounding entity tag");
      }
    }
  }
  c.expect("$EndEntities");
}

void read_nodes(Cursor& c, Mesh& mesh, NodeTagMap& tags) {
  const std::int64_t num_blocks = c.integer("the number of node entity blocks", 0, INT32_MAX);
  const std::int64_t num_nodes = c.integer("the number of nodes", 0, INT32_MAX / 3);
  const std::int64_t min_tag = c.integer("the minimum node tag");
  const std::int64_t max_tag = c.integer("the maximum node tag");
  if (num_nodes > 0 && (min_tag < 1 || max_tag < min_tag || max_tag - min_tag + 1 < num_nodes)) {
    c.fail("expected node tags 1 <= min <= max with room for " + std::to_string(num_nodes) +
           " nodes");
  }
  tags.init(min_tag, max_tag, num_nodes);
  mesh.x0.resize(static_cast<std::size_t>(3 * num_nodes));
  std::int64_t next = 0;
  for (std::int64_t b = 0; b < num_blocks; ++b) {
    const int dim = static_cast<int>(c.integer("an entity dimension (0-3)", 0, 3));
    c.integer("an entity tag");
    const int parametric = static_cast<int>(c.integer("the parametric flag (0 or 1)", 0, 1));
    const std::int64_t n = c.integer("the number of nodes in the block", 0, num_nodes - next);
    for (std::int64_t i = 0; i < n; ++i) {
      const std::int64_t tag = c.integer("a node tag", min_tag, max_tag);
      if (!tags.add(tag, static_cast<int>(next + i))) {
        c.fail("node tag " + std::to_string(tag) + " is defined twice");
      }
    }
    // Parametric coordinates, one per dimension of the entity, follow x y z when present.
    const int extra = parametric ? dim : 0;
    for (std::int64_t i = 0; i < n; ++i) {
      double* x = &mesh.x0[static_cast<std::size_t>(3 * (next + i))];
      for (int k = 0; k < 3; ++k) x[k] = c.real("a node coordinate");
      for (int k = 0; k < extra; ++k) c.real("a parametric node coordinate");
    }
    next += n;
  }
  if (next != num_nodes) {
    c.fail("expected " + std::to_string(num_nodes) + " nodes in $Nodes, got " +
           std::to_string(next));
  }
  const std::int64_t dup = tags.finish();
  if (dup >= 0) c.fail("node tag " + std::to_string(dup) + " is defined twice in $Nodes");
  c.expect("$EndNodes");
}

void read_elements(Cursor& c, const std::string& path, const NodeTagMap& tags,
                   const std::array<EntityPhysicals, 4>& physicals,
                   std::map<std::pair<int, int>, Group>& groups, Mesh& mesh) {
  const std::int64_t num_blocks = c.integer("the number of element entity blocks", 0, INT32_MAX);
  const std::int64_t num_elements = c.integer("the number of elements", 0, INT32_MAX);
  c.integer("the minimum element tag");
  c.integer("the maximum element tag");
  std::int64_t seen = 0;
  std::vector<Group*> block_groups;
  for (std::int64_t b = 0; b < num_blocks; ++b) {
    const int dim = static_cast<int>(c.integer("an entity dimension (0-3)", 0, 3));
    const int entity = static_cast<int>(c.integer("an entity tag", INT32_MIN, INT32_MAX));
    const int type = static_cast<int>(c.integer("an element type", INT32_MIN, INT32_MAX));
    const std::int64_t n = c.integer("the number of elements in the block", 0, num_elements - seen);
    const int nn = nodes_per_element(type);
    if (nn == 0) {
      throw InputError(path + ": element type " + std::to_string(type) +
                       " is not supported (hex8 only)");
    }
    // Physical groups this block contributes to (volumes: element sets).
    block_groups.clear();
    {
      auto it = physicals[dim].find(std::abs(entity));
      if (it != physicals[dim].end()) {
        for (int p : it->second) block_groups.push_back(&groups[{dim, p}]);
      }
    }
    const bool is_surface_quad = type == kQuad && dim == 2;
    // Grow geometrically: many small volume blocks must not reallocate once per block.
    if (type == kHex && mesh.hex.capacity() < mesh.hex.size() + static_cast<std::size_t>(n)) {
      mesh.hex.reserve(
          std::max(mesh.hex.size() + static_cast<std::size_t>(n), 2 * mesh.hex.capacity()));
    }
    std::array<int, 8> conn{};
    for (std::int64_t e = 0; e < n; ++e) {
      const std::int64_t etag = c.integer("an element tag");
      for (int k = 0; k < nn; ++k) {
        const std::int64_t t = c.integer("a node tag");
        const int id = tags.find(t);
        if (id < 0) c.fail("node tag " + std::to_string(t) + " is not defined in $Nodes");
        conn[k] = id;
      }
      if (type == kHex) {
        mesh.hex.push_back(conn);
        mesh.element_tags.push_back(etag);
      }
      for (Group* g : block_groups) {
        g->nodes.insert(g->nodes.end(), conn.begin(), conn.begin() + nn);
        if (type == kHex && dim == 3) g->elements.push_back(mesh.num_elements() - 1);
        if (is_surface_quad) {
          g->quads.push_back({conn[0], conn[1], conn[2], conn[3]});
          g->quad_tags.push_back(etag);
        }
      }
    }
    seen += n;
  }
  if (seen != num_elements) {
    c.fail("expected " + std::to_string(num_elements) + " elements in $Elements, got " +
           std::to_string(seen));
  }
  c.expect("$EndElements");
}

/// True if b is a cyclic shift of a (same winding, hence the same normal direction).
bool same_winding(const std::array<int, 4>& a, const std::array<int, 4>& b) {
  for (int s = 0; s < 4; ++s) {
    if (a[0] == b[s] && a[1] == b[(s + 1) % 4] && a[2] == b[(s + 2) % 4] &&
        a[3] == b[(s + 3) % 4]) {
      return true;
    }
  }
  return false;
}

/// Turns each group's quads into hex faces with outward order. Faces are found through a
/// node -> hexes table (CSR), so that each quad checks only the few hexes at its first node.
void build_surfaces(const std::string& path, const std::map<std::pair<int, int>, Group>& groups,
                    const std::map<std::pair<int, int>, std::string>& names, Mesh& mesh) {
  const int num_nodes = mesh.num_nodes();
  std::vector<int> start(static_cast<std::size_t>(num_nodes) + 1, 0);
  for (const auto& h : mesh.hex) {
    for (int v : h) ++start[static_cast<std::size_t>(v) + 1];
  }
  for (int i = 0; i < num_nodes; ++i) start[i + 1] += start[i];
  std::vector<int> node_hexes(static_cast<std::size_t>(start[num_nodes]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int e = 0; e < mesh.num_elements(); ++e) {
      for (int v : mesh.hex[e]) node_hexes[static_cast<std::size_t>(fill[v]++)] = e;
    }
  }

  // the faces of each surface so far: groups of one name merge as a union (a face once)
  std::map<std::string, std::set<std::pair<int, std::array<int, 4>>>> seen;
  for (const auto& [key, group] : groups) {
    if (key.first != 2 || group.quads.empty()) continue;
    auto nit = names.find(key);
    const std::string name =
        nit != names.end() ? nit->second : "surface_" + std::to_string(key.second);
    QuadSurface& surface = mesh.surfaces[name];
    surface.faces.reserve(surface.faces.size() + group.quads.size());
    surface.elements.reserve(surface.elements.size() + group.quads.size());
    for (std::size_t q = 0; q < group.quads.size(); ++q) {
      const std::array<int, 4>& quad = group.quads[q];
      std::array<int, 4> sorted_quad = quad;
      std::sort(sorted_quad.begin(), sorted_quad.end());
      int found_elem = -1;
      std::array<int, 4> found_face{};
      for (int k = start[quad[0]]; k < start[quad[0] + 1]; ++k) {
        const int e = node_hexes[static_cast<std::size_t>(k)];
        const auto& h = mesh.hex[e];
        for (int f = 0; f < 6; ++f) {
          const std::array<int, 4> face = {h[kHexFaces[f][0]], h[kHexFaces[f][1]],
                                           h[kHexFaces[f][2]], h[kHexFaces[f][3]]};
          std::array<int, 4> sorted_face = face;
          std::sort(sorted_face.begin(), sorted_face.end());
          if (sorted_face != sorted_quad) continue;
          // An interior face belongs to two hexes: take the one whose outward normal agrees
          // with the Gmsh quad's winding, so the user can choose the side; else the first.
          if (found_elem < 0 || (same_winding(face, quad) && !same_winding(found_face, quad))) {
            found_elem = e;
            found_face = face;
          }
        }
      }
      if (found_elem < 0) {
        throw InputError(path + ": quad element " + std::to_string(group.quad_tags[q]) +
                         " of physical group '" + name + "' is not a face of any hexahedron");
      }
      if (!seen[name].insert({found_elem, found_face}).second) continue;
      surface.faces.push_back(found_face);
      surface.elements.push_back(found_elem);
    }
  }
}

void build_node_sets(std::map<std::pair<int, int>, Group>& groups,
                     const std::map<std::pair<int, int>, std::string>& names, Mesh& mesh) {
  static const char* const kPrefix[4] = {"point_", "curve_", "surface_", "volume_"};
  for (auto& [key, group] : groups) {
    auto nit = names.find(key);
    const std::string name =
        nit != names.end() ? nit->second : kPrefix[key.first] + std::to_string(key.second);
    // Groups of different dimensions may share a name: their nodes are merged.
    std::vector<int>& set = mesh.node_sets[name];
    set.insert(set.end(), group.nodes.begin(), group.nodes.end());
    std::vector<int>().swap(group.nodes);
  }
  for (auto& [name, set] : mesh.node_sets) {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
}

}  // namespace

Mesh read_gmsh(const std::string& path) {
  const std::string text = read_file(path);
  Cursor c(path, text);
  Mesh mesh;
  std::map<std::pair<int, int>, std::string> names;  // (dim, physical tag) -> name
  std::array<EntityPhysicals, 4> physicals;
  std::map<std::pair<int, int>, Group> groups;  // (dim, physical tag) -> contents
  NodeTagMap tags;
  bool have_nodes = false;
  bool have_elements = false;

  c.expect("$MeshFormat");
  read_mesh_format(c, path);
  while (!c.at_end()) {
    const std::string_view section = c.token("a section name");
    if (section == "$PhysicalNames") {
      read_physical_names(c, names);
    } else if (section == "$Entities") {
      read_entities(c, physicals);
    } else if (section == "$Nodes") {
      if (have_nodes) c.fail("expected one $Nodes section, got a second one");
      read_nodes(c, mesh, tags);
      have_nodes = true;
    } else if (section == "$Elements") {
      if (!have_nodes) c.fail("expected $Nodes before $Elements");
      if (have_elements) c.fail("expected one $Elements section, got a second one");
      read_elements(c, path, tags, physicals, groups, mesh);
      have_elements = true;
    } else if (section == "$PartitionedEntities") {
      // the element blocks then name partition entities, which carry no physical groups
      throw InputError(path +
                       ": a partitioned mesh ($PartitionedEntities) is not read; write it "
                       "without partitions (grip splits the mesh over its ranks itself)");
    } else if (!section.empty() && section[0] == '$' && section.substr(0, 4) != "$End") {
      c.skip_section(section);  // $Periodic, $NodeData, ...
    } else {
      c.fail("expected a section name such as $Nodes, got '" + std::string(section) + "'");
    }
  }
  if (!have_nodes) throw InputError(path + ": no $Nodes section");
  if (!have_elements) throw InputError(path + ": no $Elements section");
  if (mesh.hex.empty()) throw InputError(path + ": no hexahedra (type 5) in the mesh");

  if (groups.empty())
    mesh.sets_note =
        "; the Gmsh file has no physical groups, so no sets but `all`: name the surfaces, "
        "nodes and volumes the scene uses with Physical Surface, Physical Point and Physical "
        "Volume";
  build_surfaces(path, groups, names, mesh);
  build_node_sets(groups, names, mesh);
  // physical volumes: element sets of their hexahedra, named like the group (or by its tag)
  for (auto& [key, g] : groups) {
    if (key.first != 3 || g.elements.empty()) continue;
    const auto it = names.find(key);
    const std::string name =
        it != names.end() ? it->second : "volume_" + std::to_string(key.second);
    std::vector<int>& set = mesh.element_sets[name];
    set.insert(set.end(), g.elements.begin(), g.elements.end());
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  add_surface_node_sets(mesh);
  check_mesh(mesh, path);
  return mesh;
}

}  // namespace grip
