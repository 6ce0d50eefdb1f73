// src/mesh — the tire generator: a cross-section (carcass strip from bead to bead, tread on the
// crown) revolved about the spin axis into hex8 cells, with a tread pattern cut out of the
// tread's pattern layer. Geometry, sets and patterns: docs/tire.md.
#pragma once

#include <array>
#include <vector>

#include "mesh/mesh.hpp"

namespace grip {

/// The tread pattern: cells of the pattern layer removed (the base is never cut).
struct TirePattern {
  enum class Type { Smooth, Ribs, Blocks, Lugs };
  Type type = Type::Smooth;
  int grooves = 4;               ///< ribs, blocks: circumferential grooves
  int groove_width = 1;          ///< cells across per circumferential groove
  int pitches = 40;              ///< blocks, lugs: lateral grooves around (divides cells_around)
  int lateral_groove_width = 1;  ///< cells around per lateral groove
  double lug_angle = 30.0;       ///< lugs: angle of the lateral grooves to the axis (deg)
};

/// Dimensions (SI) and cell counts; defaults are a 225/45R17 tire on an 8 in rim.
struct TireParams {
  double outer_radius = 0.317;       ///< tread outer surface at the crown
  double rim_diameter = 0.4318;      ///< 17 in: the bead faces lie at rim_diameter / 2
  double rim_width = 0.203;          ///< 8 in: outer faces of the carcass at the beads
  double section_width = 0.225;      ///< outer faces of the carcass at the widest point
  double tread_width = 0.18;         ///< width of the tread (flat crown)
  double tread_depth = 0.008;        ///< pattern layer (groove depth)
  double tread_base = 0.0015;        ///< uncut layer under the grooves
  double carcass_thickness = 0.009;  ///< constant thickness of the carcass strip
  double widest_height = 0.5;        ///< height of the widest point, fraction rim -> crown
  std::array<double, 3> center = {0.0, 0.0, 0.317};  ///< a point of the spin axis (y axis)
  int cells_around = 160;
  int cells_across = 12;   ///< across the tread width (the flat crown)
  int cells_depth = 2;     ///< through the pattern layer
  int cells_base = 1;      ///< through the tread base
  int cells_carcass = 2;   ///< through the carcass thickness (>= 2: `ply` is inside)
  int cells_sidewall = 3;  ///< along each sidewall, tread edge to bead
  int cells_apex = 0;      ///< carcass cells from each bead in `bead_apex` (0: no such set)
  TirePattern pattern;
};

/// The cross-section in the (y, r) plane: y along the axis from the centre, r the distance
/// from the axis. The revolved mesh's node (j, n) sits at angle 2 pi j / cells_around of
/// section node n. Quads are counter-clockwise in (y, r) (the order of the profile, then
/// outwards).
struct TireSection {
  std::vector<std::array<double, 2>> nodes;  ///< (y, r)
  std::vector<std::array<int, 4>> carcass;   ///< quads of the carcass strip
  std::vector<std::array<int, 4>> tread;     ///< quads of the tread (base and pattern layer)
  /// section edges (node pairs) of the curves that become surfaces when revolved
  std::vector<std::array<int, 2>> inner, belt, ply;
  double crown_radius = 0;  ///< r of the carcass mid-line under the tread
};

/// The cross-section of `p` (throws InputError naming the scene.mesh.tire key at fault).
TireSection tire_section(const TireParams& p);

/// removed[j * cells_across + i]: pattern-layer column (around j, across i) cut out.
/// Throws InputError naming the scene.mesh.pattern key that cannot be honoured.
std::vector<char> tire_pattern_removed(const TireParams& p);

/// The revolved mesh: element sets tread, carcass, tread_base, tread_pattern (and with
/// cells_apex > 0 bead_apex, carcass_body partitioning carcass); surfaces
/// tread_surface, sidewall, inner, belt, ply, bead, and their node sets (docs/tire.md).
Mesh make_tire(const TireParams& p);

}  // namespace grip
