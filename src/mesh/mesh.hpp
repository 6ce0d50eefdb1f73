// src/mesh — the mesh that every part of grip reads: reference coordinates, hex8 connectivity,
// named node sets, named quad surfaces and named element sets (the parts of a scene). Built by a
// generator (box, tapered_block) or read from a Gmsh .msh 4.1 file; it is replicated on every rank
// and then partitioned (src/parallel).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace grip {

/// A named surface: quad faces of hex8 elements, each with its 4 nodes ordered so that the
/// right-hand normal points out of the body, and the element it belongs to.
struct QuadSurface {
  std::vector<std::array<int, 4>> faces;  ///< global node ids, outward counter-clockwise
  std::vector<int> elements;              ///< owning element of each face
};

/// Hex8 mesh in the reference configuration (SI units, m).
/// Node numbering of an element follows the usual convention (Abaqus C3D8, Gmsh hexahedron):
/// nodes 0-3 counter-clockwise on the bottom face (zeta = -1) seen from above, 4-7 above them.
struct Mesh {
  std::vector<double> x0;                             ///< [num_nodes][3] reference coordinates
  std::vector<std::array<int, 8>> hex;                ///< element -> 8 global node ids
  std::map<std::string, std::vector<int>> node_sets;  ///< sorted, unique global node ids
  std::map<std::string, QuadSurface> surfaces;
  /// sorted, unique global element ids (the set `all` of every element is implicit)
  std::map<std::string, std::vector<int>> element_sets;
  /// why the mesh has the sets it has, for messages that name its sets ("" for the generators)
  std::string sets_note;
  /// the mesh file's tag of each element (Gmsh), for messages; empty for the generators
  std::vector<long long> element_tags;
  /// "element E" in messages: the file's tag where there is one ("element 70 of the mesh file")
  std::string element_name(int e) const;

  int num_nodes() const { return static_cast<int>(x0.size() / 3); }
  int num_elements() const { return static_cast<int>(hex.size()); }
};

/// Local face f (0..5) of a hex8 as 4 local node indices with outward normal:
/// 0: zeta=-1 (bottom), 1: zeta=+1 (top), 2: eta=-1, 3: xi=+1, 4: eta=+1, 5: xi=-1.
extern const int kHexFaces[6][4];

/// Node sets derived from the surfaces: the node set of every surface is added under the same
/// name if not already present, and `all` (every node).
void add_surface_node_sets(Mesh& mesh);

/// Checks that every element has positive volume at its 8 corners; throws InputError naming
/// the first bad element (source describes where the mesh came from).
void check_mesh(const Mesh& mesh, const std::string& source);

/// Box [0,Lx]x[0,Ly]x[0,Lz] (x, y centred on 0: x in [-Lx/2, Lx/2], y in [-Ly/2, Ly/2],
/// z in [0, Lz]) with cells nx, ny, nz. grading > 1 makes the z cells geometrically finer
/// towards the bottom (ratio of the top cell height to the bottom cell height = grading).
/// Sets and surfaces: bottom top xmin xmax ymin ymax, and sides = xmin+xmax+ymin+ymax.
Mesh make_box(const std::array<double, 3>& size, const std::array<int, 3>& cells,
              double z_grading = 1.0);

/// Box graded in every direction: grading[d] is the ratio of the last cell to the first along
/// d (x, y: > 1 refines towards xmin / ymin; z: > 1 refines towards the bottom).
Mesh make_box(const std::array<double, 3>& size, const std::array<int, 3>& cells,
              const std::array<double, 3>& grading);

/// Tapered block: bottom face size[0] x size[1], top face top_size[0] x top_size[1], height
/// size[2], sides linear in z; same sets and surfaces as make_box.
Mesh make_tapered_block(const std::array<double, 3>& size, const std::array<double, 2>& top_size,
                        const std::array<int, 3>& cells, double z_grading = 1.0);
Mesh make_tapered_block(const std::array<double, 3>& size, const std::array<double, 2>& top_size,
                        const std::array<int, 3>& cells, const std::array<double, 3>& grading);

/// Reads a Gmsh .msh 4.1 ASCII file with hexahedra (type 5) as elements; physical groups of
/// dimension 2 (quads, type 3) become surfaces and node sets, of dimension 0/1/2 node sets,
/// of dimension 3 element sets (and node sets of their nodes). Throws InputError naming path and
/// line on bad input.
Mesh read_gmsh(const std::string& path);

}  // namespace grip
