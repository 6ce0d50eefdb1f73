// The tire generator (src/mesh/tire.cpp, docs/tire.md): volumes and areas against the closed
// form of the revolved section (Pappus), element quality, sets and surfaces with their
// orientation, the patterns' void ratios, and the input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "input/schema.hpp"
#include "mesh/tire.hpp"

namespace {

using grip::Mesh;
using grip::TireParams;
using grip::TirePattern;
using V3 = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;

V3 sub(const V3& a, const V3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const V3& a) {
  return std::sqrt(dot(a, a));
}
V3 node(const Mesh& m, int n) {
  return {m.x0[3 * n], m.x0[3 * n + 1], m.x0[3 * n + 2]};
}

// Volume of a trilinear hex by 2x2x2 Gauss (exact: det J is of degree <= 2 in each variable).
double hex_volume(const Mesh& m, int e) {
  static const double xi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double g = 1.0 / std::sqrt(3.0);
  double v = 0;
  for (int q = 0; q < 8; ++q) {
    const double p[3] = {g * xi[q][0], g * xi[q][1], g * xi[q][2]};
    double J[3][3] = {};
    for (int a = 0; a < 8; ++a) {
      const V3 x = node(m, m.hex[e][a]);
      for (int d = 0; d < 3; ++d) {
        double dN = 0.125 * xi[a][d];
        for (int o = 0; o < 3; ++o)
          if (o != d) dN *= 1 + xi[a][o] * p[o];
        for (int c = 0; c < 3; ++c) J[c][d] += x[c] * dN;
      }
    }
    v += J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
         J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
  }
  return v;
}

double set_volume(const Mesh& m, const std::string& set) {
  double v = 0;
  for (int e : m.element_sets.at(set)) v += hex_volume(m, e);
  return v;
}

// Area vector of a planar quad (every face of the tire mesh is planar: in a plane of constant
// angle, or a trapezoid whose two edges around are parallel chords).
V3 face_normal(const Mesh& m, const std::array<int, 4>& f) {
  const V3 n = cross(sub(node(m, f[2]), node(m, f[0])), sub(node(m, f[3]), node(m, f[1])));
  return {0.5 * n[0], 0.5 * n[1], 0.5 * n[2]};
}
double surface_area(const Mesh& m, const std::string& s) {
  double a = 0;
  for (const auto& f : m.surfaces.at(s).faces) a += norm(face_normal(m, f));
  return a;
}
V3 centroid(const Mesh& m, const int* nodes, int count) {
  V3 c = {0, 0, 0};
  for (int a = 0; a < count; ++a)
    for (int d = 0; d < 3; ++d) c[d] += node(m, nodes[a])[d] / count;
  return c;
}

// Pappus on the section polygon, in closed form: 2 pi times the first moment about the axis,
// int r dA = 1/6 sum (r_i + r_i+1)(y_i r_i+1 - y_i+1 r_i) over the edges of each quad.
double pappus_volume(const grip::TireSection& s, const std::vector<std::array<int, 4>>& quads) {
  double v = 0;
  for (const auto& q : quads) {
    double m1 = 0;
    for (int a = 0; a < 4; ++a) {
      const auto& p = s.nodes[q[a]];
      const auto& n = s.nodes[q[(a + 1) % 4]];
      m1 += (p[1] + n[1]) * (p[0] * n[1] - n[0] * p[1]) / 6.0;
    }
    v += 2 * kPi * std::abs(m1);
  }
  return v;
}
// Pappus for the revolved polyline: 2 pi r_mid L per edge.
double pappus_area(const grip::TireSection& s, const std::vector<std::array<int, 2>>& edges) {
  double a = 0;
  for (const auto& e : edges) {
    const auto &p = s.nodes[e[0]], &n = s.nodes[e[1]];
    a += 2 * kPi * 0.5 * (p[1] + n[1]) * std::hypot(n[0] - p[0], n[1] - p[1]);
  }
  return a;
}

TireParams coarse(int around) {
  TireParams p;
  p.cells_around = around;
  p.cells_across = 6;
  p.cells_depth = 1;
  p.cells_sidewall = 3;
  p.pattern.pitches = around / 4;
  return p;
}

TEST(TireMesh, DefaultsCountAndFootprintResolution) {
  const TireParams p;
  const Mesh m = grip::make_tire(p);
  // per sector: tread 12 x (2 + 1), carcass (2 x 3 + 12) x 2 -> 72, times 160
  EXPECT_EQ(m.num_elements(), 160 * 72);
  // at least 8 cells along a 100 mm footprint: the cell length around at the outer radius
  const double ds = 2 * kPi * p.outer_radius / p.cells_around;
  EXPECT_LE(ds, 0.0125);
  EXPECT_GE(0.1 / ds, 8.0);
  // one node per (section node, angle): nothing dropped without a pattern
  EXPECT_EQ(m.num_nodes() % p.cells_around, 0);
}

TEST(TireMesh, SectionSizes) {
  const TireParams p;
  const Mesh m = grip::make_tire(p);
  double r_max = 0, y_max = 0, z_min = 1e9;
  for (int n = 0; n < m.num_nodes(); ++n) {
    const V3 x = node(m, n);
    const double r = std::hypot(x[0] - p.center[0], x[2] - p.center[2]);
    r_max = std::max(r_max, r);
    y_max = std::max(y_max, std::abs(x[1] - p.center[1]));
    z_min = std::min(z_min, x[2]);
  }
  // round-off of sin/cos of the angles: 1e-12 m
  EXPECT_NEAR(r_max, p.outer_radius, 1e-12);
  EXPECT_NEAR(2 * y_max, p.section_width, 1e-12);
  EXPECT_NEAR(z_min, 0.0, 1e-12);  // the tread touches the road plane z = 0 (at x = 0)
  // the bead nodes: on the rim radius, the two faces at +-(rim_width/2 - carcass_thickness)..
  // rim_width/2
  const auto& bead = m.node_sets.at("bead");
  ASSERT_EQ(bead.size(), size_t(2 * (p.cells_carcass + 1) * p.cells_around));
  for (int n : bead) {
    const V3 x = node(m, n);
    EXPECT_NEAR(std::hypot(x[0] - p.center[0], x[2] - p.center[2]), 0.5 * p.rim_diameter, 1e-12);
    const double y = std::abs(x[1] - p.center[1]);
    EXPECT_GE(y, 0.5 * p.rim_width - p.carcass_thickness - 1e-12);
    EXPECT_LE(y, 0.5 * p.rim_width + 1e-12);
  }
  // the node set carcass: exactly the nodes of the carcass's elements, each once, sorted; the
  // bead and belt node sets inside it, and a tread node that is not on belt outside it
  {
    std::set<int> want;
    for (int e : m.element_sets.at("carcass"))
      for (int n : m.hex[e]) want.insert(n);
    const auto& cs = m.node_sets.at("carcass");
    EXPECT_EQ(std::vector<int>(want.begin(), want.end()), cs);
    for (const char* sub : {"bead", "belt", "ply", "inner"})
      for (int n : m.node_sets.at(sub)) EXPECT_TRUE(want.count(n)) << sub << " " << n;
    const std::set<int> belt(m.node_sets.at("belt").begin(), m.node_sets.at("belt").end());
    int tread_only = 0;
    for (int e : m.element_sets.at("tread"))
      for (int n : m.hex[e]) tread_only += !belt.count(n) && !want.count(n);
    EXPECT_GT(tread_only, 0);
  }
  // tread width: the tread's nodes span it
  double yt = 0;
  for (int e : m.element_sets.at("tread"))
    for (int n : m.hex[e]) yt = std::max(yt, std::abs(node(m, n)[1] - p.center[1]));
  EXPECT_NEAR(2 * yt, p.tread_width, 1e-12);
  std::printf(
      "defaults: tread %.6g m^3, carcass %.6g m^3, inner %.4g m^2, belt %.4g m^2, "
      "ply %.4g m^2, tread_surface %.4g m^2\n",
      set_volume(m, "tread"), set_volume(m, "carcass"), surface_area(m, "inner"),
      surface_area(m, "belt"), surface_area(m, "ply"), surface_area(m, "tread_surface"));
}

TEST(TireMesh, VolumesAndAreasConvergeToPappusAtSecondOrder) {
  // The faceted mesh replaces each arc of angle h = 2 pi / N by its chord: its volume is
  // sin(h)/h of the revolved section's exactly (the map's Jacobian is r sin h per unit of
  // section area and angle step), so the error is h^2/6 + O(h^4): second order.
  const int levels[3] = {16, 32, 64};
  double ev[2][3], ea[3][3];
  for (int L = 0; L < 3; ++L) {
    const TireParams p = coarse(levels[L]);
    const grip::TireSection s = grip::tire_section(p);
    const Mesh m = grip::make_tire(p);
    const double h = 2 * kPi / levels[L];
    const double exact[2] = {pappus_volume(s, s.tread), pappus_volume(s, s.carcass)};
    const double mesh[2] = {set_volume(m, "tread"), set_volume(m, "carcass")};
    for (int k = 0; k < 2; ++k) {
      ev[k][L] = std::abs(mesh[k] - exact[k]) / exact[k];
      // the faceting's closed form, to round-off of the sums (1e-12 relative)
      EXPECT_NEAR(mesh[k] / exact[k], std::sin(h) / h, 1e-12) << k << " N " << levels[L];
    }
    const char* names[3] = {"inner", "belt", "ply"};
    const std::vector<std::array<int, 2>>* edges[3] = {&s.inner, &s.belt, &s.ply};
    for (int k = 0; k < 3; ++k) {
      const double ex = pappus_area(s, *edges[k]);
      ea[k][L] = std::abs(surface_area(m, names[k]) - ex) / ex;
      EXPECT_EQ(m.surfaces.at(names[k]).faces.size(), edges[k]->size() * levels[L]);
    }
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(ev[k][2], 2e-3);  // h^2/6 = 1.6e-3 at N = 64
    for (int L = 0; L < 2; ++L) {
      const double rate = std::log2(ev[k][L] / ev[k][L + 1]);
      EXPECT_NEAR(rate, 2.0, 0.02) << "volume " << k << " level " << L;  // h^4 terms: < 0.01
    }
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(ea[k][2], 2e-3);  // a trapezoid's area: (1 - h^2/24) .. (1 - h^2/6) of the band's
    for (int L = 0; L < 2; ++L) {
      const double rate = std::log2(ea[k][L] / ea[k][L + 1]);
      EXPECT_NEAR(rate, 2.0, 0.02) << "area " << k << " level " << L;
    }
  }
}

// Corner Jacobians (triple products of the three edges at each corner) of every element.
void quality(const Mesh& m, double& worst_ratio, double& worst_aspect, double& min_det) {
  static const int ce[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                               {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  static const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                   {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  worst_ratio = 1, worst_aspect = 1, min_det = 1e300;
  for (int e = 0; e < m.num_elements(); ++e) {
    const auto& h = m.hex[e];
    double lo = 1e300, hi = -1e300;
    for (int c = 0; c < 8; ++c) {
      const V3 x = node(m, h[c]);
      const double det = dot(cross(sub(node(m, h[ce[c][0]]), x), sub(node(m, h[ce[c][1]]), x)),
                             sub(node(m, h[ce[c][2]]), x));
      lo = std::min(lo, det), hi = std::max(hi, det);
    }
    min_det = std::min(min_det, lo);
    worst_ratio = std::min(worst_ratio, lo / hi);
    double emin = 1e300, emax = 0;
    for (const auto& ed : edges) {
      const double l = norm(sub(node(m, h[ed[1]]), node(m, h[ed[0]])));
      emin = std::min(emin, l), emax = std::max(emax, l);
    }
    worst_aspect = std::max(worst_aspect, emax / emin);
  }
}

TEST(TireMesh, ElementQuality) {
  // Every corner Jacobian positive, for the defaults and a coarse mesh. Defaults: the
  // corner-Jacobian ratio (min / max over an element's corners) >= 0.45 and the edge aspect
  // ratio <= 10.5; measured 0.498 (the shoulder cells: a quarter ellipse in 2 cells bends
  // each cell by 45 deg, its outer edges longer than its inner ones) and 10.0 (the 1.5 mm
  // tread base under 15 mm cells across). The coarse mesh (16 sectors, 124 mm around) is
  // checked for validity and the ratio only: its aspect is 80 by construction.
  for (const TireParams& p : {TireParams(), coarse(16)}) {
    double ratio, aspect, det;
    quality(grip::make_tire(p), ratio, aspect, det);
    std::printf("cells_around %d: worst corner-Jacobian ratio %.3f, worst aspect %.2f\n",
                p.cells_around, ratio, aspect);
    EXPECT_GT(det, 0.0);
    EXPECT_GE(ratio, 0.45);
    if (p.cells_around == 160) EXPECT_LE(aspect, 10.5);
  }
}

// Whether x lies in element e: every face of the tire's hexes is planar and the hexes convex,
// so inside = on the inner side of all six face planes.
bool inside(const Mesh& m, int e, const V3& x) {
  const int* h = m.hex[e].data();
  for (int f = 0; f < 6; ++f) {
    const std::array<int, 4> q = {h[grip::kHexFaces[f][0]], h[grip::kHexFaces[f][1]],
                                  h[grip::kHexFaces[f][2]], h[grip::kHexFaces[f][3]]};
    if (dot(face_normal(m, q), sub(x, centroid(m, q.data(), 4))) > 0) return false;
  }
  return true;
}
bool in_any(const Mesh& m, const V3& x) {
  for (int e = 0; e < m.num_elements(); ++e)
    if (inside(m, e, x)) return true;
  return false;
}

using FaceKey = std::array<int, 4>;
FaceKey sorted(std::array<int, 4> f) {
  std::sort(f.begin(), f.end());
  return f;
}

void check_sets_and_orientation(const TireParams& p) {
  const Mesh m = grip::make_tire(p);
  // parts: tread and carcass partition the elements; base and pattern partition the tread
  const auto &tread = m.element_sets.at("tread"), &carcass = m.element_sets.at("carcass");
  const auto &base = m.element_sets.at("tread_base"), &pat = m.element_sets.at("tread_pattern");
  ASSERT_FALSE(tread.empty());
  ASSERT_FALSE(carcass.empty());
  EXPECT_EQ(tread.size() + carcass.size(), size_t(m.num_elements()));
  EXPECT_EQ(base.size() + pat.size(), tread.size());
  std::vector<int> both;
  std::set_intersection(tread.begin(), tread.end(), carcass.begin(), carcass.end(),
                        std::back_inserter(both));
  EXPECT_TRUE(both.empty());
  EXPECT_EQ(base.size(), size_t(p.cells_around * p.cells_across * p.cells_base));
  // no orphan node
  std::vector<char> used(m.num_nodes(), 0);
  for (const auto& h : m.hex)
    for (int n : h) used[n] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), m.num_nodes());
  for (const char* s : {"tread_surface", "sidewall", "inner", "belt", "ply", "bead"}) {
    ASSERT_TRUE(m.surfaces.count(s)) << s;
    EXPECT_FALSE(m.surfaces.at(s).faces.empty()) << s;
    EXPECT_FALSE(m.node_sets.at(s).empty()) << s;
  }
  // The boundary of the mesh (faces of one element only) is exactly tread_surface + sidewall
  // + inner + bead, each face once: tread_surface has every exposed face of the tread.
  std::map<FaceKey, int> count;
  for (int e = 0; e < m.num_elements(); ++e)
    for (const auto& lf : grip::kHexFaces) {
      std::array<int, 4> f;
      for (int a = 0; a < 4; ++a) f[a] = m.hex[e][lf[a]];
      ++count[sorted(f)];
    }
  std::set<FaceKey> boundary, named;
  for (const auto& [k, c] : count)
    if (c == 1) boundary.insert(k);
  size_t total = 0;
  for (const char* s : {"tread_surface", "sidewall", "inner", "bead"}) {
    for (const auto& f : m.surfaces.at(s).faces) named.insert(sorted(f));
    total += m.surfaces.at(s).faces.size();
  }
  EXPECT_EQ(total, named.size());  // no face twice
  EXPECT_TRUE(named == boundary) << named.size() << " named, " << boundary.size() << " boundary";
  // Orientation: a point 0.1 mm (a fraction of the thinnest cell, 0.75 mm) behind each face lies
  // in its owning element, 0.1 mm in front of it in no element (out of the rubber) for the
  // outer surfaces and in another element for the internal belt and ply.
  const double eps = 1e-4;
  const V3 c0 = p.center;
  for (const char* s : {"tread_surface", "sidewall", "inner", "bead", "belt", "ply"}) {
    const auto& sf = m.surfaces.at(s);
    const bool internal = std::string(s) == "belt" || std::string(s) == "ply";
    for (size_t k = 0; k < sf.faces.size(); ++k) {
      const V3 c = centroid(m, sf.faces[k].data(), 4), n = face_normal(m, sf.faces[k]);
      const double l = norm(n);
      const V3 front = {c[0] + eps * n[0] / l, c[1] + eps * n[1] / l, c[2] + eps * n[2] / l};
      const V3 back = {c[0] - eps * n[0] / l, c[1] - eps * n[1] / l, c[2] - eps * n[2] / l};
      ASSERT_TRUE(inside(m, sf.elements[k], back)) << s << " face " << k;
      ASSERT_EQ(in_any(m, front), internal) << s << " face " << k;
      // radial component of the normal: tread tops and belt outwards, inner's crown inwards
      const V3 er = {c[0] - c0[0], 0.0, c[2] - c0[2]};
      const double nr = dot(n, er) / (l * norm(er));
      if (std::string(s) == "belt") EXPECT_NEAR(nr, 1.0, 1e-9);
      if (std::string(s) == "tread_surface" && std::abs(norm(er) - p.outer_radius) < 0.01 &&
          nr > 0.5)
        EXPECT_GT(nr, 0.99);  // a top face is normal to the radius up to the half angle
    }
  }
  // inner: the point in front of each face is in the air cavity, the region of the section
  // enclosed by the inner profile and the rim line r = rim_diameter/2
  const grip::TireSection s = grip::tire_section(p);
  std::vector<std::array<double, 2>> cavity;
  for (const auto& e : s.inner) cavity.push_back(s.nodes[e[0]]);
  cavity.push_back(s.nodes[s.inner.back()[1]]);
  auto in_cavity = [&](double y, double r) {
    bool in = false;  // even-odd rule over the closed polygon
    for (size_t a = 0, b = cavity.size() - 1; a < cavity.size(); b = a++) {
      const auto &A = cavity[a], &B = cavity[b];
      if ((A[1] > r) != (B[1] > r) && y < (B[0] - A[0]) * (r - A[1]) / (B[1] - A[1]) + A[0])
        in = !in;
    }
    return in;
  };
  const auto& inner = m.surfaces.at("inner");
  for (size_t k = 0; k < inner.faces.size(); ++k) {
    const V3 c = centroid(m, inner.faces[k].data(), 4), n = face_normal(m, inner.faces[k]);
    const double l = norm(n);
    const V3 x = {c[0] + 1e-3 * n[0] / l, c[1] + 1e-3 * n[1] / l, c[2] + 1e-3 * n[2] / l};
    // the point is in the face's mid-sector plane, where the faceted mesh is the section
    // scaled radially by cos(pi / N): scale back to compare with the section
    const double r = std::hypot(x[0] - c0[0], x[2] - c0[2]) / std::cos(kPi / p.cells_around);
    ASSERT_TRUE(in_cavity(x[1] - c0[1], r)) << k;
  }
}

TEST(TireMesh, SetsSurfacesAndOrientationSmooth) {
  check_sets_and_orientation(coarse(16));
}
TEST(TireMesh, SetsSurfacesAndOrientationBlocks) {
  TireParams p = coarse(16);
  p.cells_across = 8;
  p.pattern.type = TirePattern::Type::Blocks;
  p.pattern.grooves = 2;
  p.pattern.groove_width = 2;  // 2 cells: the groove's middle nodes are dropped
  p.pattern.pitches = 4;
  p.pattern.lateral_groove_width = 2;
  check_sets_and_orientation(p);
}
TEST(TireMesh, SetsSurfacesAndOrientationLugs) {
  TireParams p = coarse(24);
  p.pattern.type = TirePattern::Type::Lugs;
  p.pattern.pitches = 6;
  p.pattern.lateral_groove_width = 2;
  p.pattern.lug_angle = 40;
  check_sets_and_orientation(p);
}

// The void ratio of the outer surface: 1 - (area of the tread's outer faces present) / (that
// area without a pattern), measured on the mesh.
double outer_area(const Mesh& m, const TireParams& p) {
  double a = 0;
  const auto& s = m.surfaces.at("tread_surface");
  for (const auto& f : s.faces) {
    bool outer = true;
    for (int n : f) {
      const V3 x = node(m, n);
      outer &= std::abs(std::hypot(x[0] - p.center[0], x[2] - p.center[2]) - p.outer_radius) < 1e-9;
    }
    if (outer) a += norm(face_normal(m, f));
  }
  return a;
}

TEST(TireMesh, PatternVoidRatios) {
  TireParams smooth;  // the defaults: 160 x 12 columns of 2 pattern cells
  const Mesh ms = grip::make_tire(smooth);
  const double A0 = outer_area(ms, smooth), V0 = set_volume(ms, "tread_pattern");
  const int cols = smooth.cells_around * smooth.cells_across;
  struct Case {
    TirePattern::Type type;
    double nominal;  // the design's groove fraction, from the groove widths over the tread
  };
  const double n = 12, L = 160.0 / 40;
  const Case cases[] = {
      {TirePattern::Type::Ribs, 4 * 1 / n},                        // 4 grooves of 15 mm
      {TirePattern::Type::Blocks, 1 - (1 - 4 / n) * (1 - 1 / L)},  // and 40 lateral grooves
      {TirePattern::Type::Lugs, (n - 2) / n * (2 / 5.0)},          // centre rib of 2 cells uncut
  };
  for (const auto& c : cases) {
    TireParams p;
    p.pattern.type = c.type;
    if (c.type == TirePattern::Type::Lugs)  // steps of 1 cell at 30 deg: grooves of 2 cells
      p.pattern.pitches = 32, p.pattern.lateral_groove_width = 2;
    const Mesh m = grip::make_tire(p);
    const auto removed = grip::tire_pattern_removed(p);
    const double count = std::count(removed.begin(), removed.end(), 1);
    // removed columns, counted from the elements: each takes cells_depth pattern cells
    const double from_elements = double(ms.element_sets.at("tread_pattern").size() -
                                        m.element_sets.at("tread_pattern").size()) /
                                 p.cells_depth;
    EXPECT_EQ(from_elements, count);
    EXPECT_EQ(m.element_sets.at("tread_base").size(), ms.element_sets.at("tread_base").size());
    const double void_area = 1 - outer_area(m, p) / A0;
    // every column has the same outer area and volume: exact up to the sums' round-off
    EXPECT_NEAR(void_area, count / cols, 1e-12) << int(c.type);
    EXPECT_NEAR(void_area, c.nominal, 1e-12) << int(c.type);
    EXPECT_NEAR(set_volume(m, "tread_pattern") / V0, 1 - c.nominal, 1e-12);
    EXPECT_GT(void_area, 0.2);  // not vacuous: the defaults cut 21 % .. 50 %
  }
}

TEST(TireMesh, LugsAreAStaircaseAtTheAngle) {
  TireParams p;
  p.pattern.type = TirePattern::Type::Lugs;
  p.pattern.lug_angle = 30;
  p.pattern.pitches = 32;
  p.pattern.lateral_groove_width = 2;
  const auto removed = grip::tire_pattern_removed(p);
  const int n = p.cells_across, N = p.cells_around;
  const double dy = p.tread_width / n, ds = 2 * kPi * p.outer_radius / N;
  for (int i = 0; i < n; ++i) {
    // first removed cell of column i in the first pitch
    int first = -1;
    for (int j = 0; j < N / p.pattern.pitches && first < 0; ++j)
      if (removed[size_t(j) * n + i]) first = j;
    const int d = std::min(i, n - 1 - i);  // cells from the nearer shoulder
    if (i == 5 || i == 6) {
      EXPECT_EQ(first, -1) << "centre rib, column " << i;
      continue;
    }
    EXPECT_EQ(first, int(std::lround(d * dy * std::tan(kPi / 6) / ds))) << i;
    int per_column = 0;
    for (int j = 0; j < N; ++j) per_column += removed[size_t(j) * n + i];
    EXPECT_EQ(per_column, p.pattern.pitches * p.pattern.lateral_groove_width);
  }
}

void expect_input_error(const TireParams& p, const std::string& prefix) {
  try {
    grip::make_tire(p);
    ADD_FAILURE() << "no error, expected " << prefix;
  } catch (const grip::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

// Requirement: with cells_apex = n the element sets bead_apex and carcass_body partition
// carcass; bead_apex is the n cells (by the carcass's cell rows through its thickness, every
// sector) next to each bead, so it has 2 n cells_carcass cells per sector and holds every
// element with a node on the bead; with one cell it lies below the widest point (the lower
// sidewall has at least one cell); without cells_apex neither set exists.
TEST(TireMesh, BeadApexSetsPartitionTheCarcass) {
  TireParams p = coarse(16);
  EXPECT_EQ(grip::make_tire(p).element_sets.count("bead_apex"), 0u);
  EXPECT_EQ(grip::make_tire(p).element_sets.count("carcass_body"), 0u);
  for (int n : {1, 2}) {
    p.cells_apex = n;
    const Mesh m = grip::make_tire(p);
    const auto &apex = m.element_sets.at("bead_apex"), &body = m.element_sets.at("carcass_body");
    const auto& carcass = m.element_sets.at("carcass");
    EXPECT_EQ(apex.size(), size_t(2 * n * p.cells_carcass * p.cells_around));
    EXPECT_EQ(apex.size() + body.size(), carcass.size());
    std::vector<int> both(apex.begin(), apex.end());
    both.insert(both.end(), body.begin(), body.end());
    std::sort(both.begin(), both.end());
    std::vector<int> all(carcass.begin(), carcass.end());
    std::sort(all.begin(), all.end());
    EXPECT_EQ(both, all);  // each carcass element in exactly one of the two
    std::vector<char> on_bead(m.num_nodes(), 0), in_apex(m.num_elements(), 0);
    for (int v : m.node_sets.at("bead")) on_bead[v] = 1;
    for (int e : apex) in_apex[e] = 1;
    const double r_bead = 0.5 * p.rim_diameter;
    double r_max = 0;
    for (int e : carcass) {
      bool touches = false;
      for (int v : m.hex[e]) touches = touches || on_bead[v];
      if (touches) EXPECT_TRUE(in_apex[e]) << "element " << e << " on the bead";
      if (in_apex[e])
        for (int v : m.hex[e]) {
          const V3 x = node(m, v);
          r_max = std::max(r_max, std::hypot(x[0] - p.center[0], x[2] - p.center[2]));
        }
    }
    // one cell lies in the lower sidewall (widest point to bead: at least one cell)
    const double r_widest =
        r_bead + p.widest_height * (grip::tire_section(p).crown_radius - r_bead);
    EXPECT_GT(r_max, r_bead + 0.005);
    if (n == 1) EXPECT_LT(r_max, r_widest + 0.5 * p.carcass_thickness);
  }
  p.cells_apex = p.cells_sidewall;  // the whole sidewall: not a bead region
  expect_input_error(p, "scene.mesh.tire.cells_apex: must lie in [0, cells_sidewall - 1] = [0, 2]");
}

TEST(TireMesh, InputErrorsNameTheKey) {
  TireParams p;
  p.pattern.type = TirePattern::Type::Blocks;
  p.pattern.pitches = 7;  // does not divide 160
  expect_input_error(p, "scene.mesh.pattern.pitches: must divide cells_around 160 (got 7)");
  p.pattern.pitches = 40;
  p.pattern.lateral_groove_width = 4;  // = the pitch
  expect_input_error(p, "scene.mesh.pattern.lateral_groove_width: must be less than the pitch");
  p.pattern.lateral_groove_width = 1;
  p.pattern.grooves = 5, p.pattern.groove_width = 2;  // 10 groove cells + 6 ribs > 12
  expect_input_error(p, "scene.mesh.pattern.grooves: 5 grooves of groove_width 2 cells");
  p = TireParams();
  p.pattern.type = TirePattern::Type::Lugs;
  p.pattern.lug_angle = 70;  // steps of 3 cells per cell across
  expect_input_error(p, "scene.mesh.pattern.lug_angle: 70 deg steps the groove");
  p.pattern.lug_angle = 30;  // steps of 1 cell: a groove of 1 cell would touch at corners only
  expect_input_error(p, "scene.mesh.pattern.lug_angle: 30 deg steps the groove by 1 cells");
  p.pattern.lateral_groove_width = 2;
  EXPECT_NO_THROW(grip::make_tire(p));
  p = TireParams();
  p.tread_width = 0.21;  // no room for the shoulder
  expect_input_error(p, "scene.mesh.tire.tread_width: leaves no room for the shoulder");
  p = TireParams();
  p.rim_diameter = 0.6;  // above the crown
  expect_input_error(p, "scene.mesh.tire.rim_diameter: the rim radius");
  p = TireParams();
  p.rim_width = 0.25;  // wider than the section
  expect_input_error(p, "scene.mesh.tire.rim_width: must not exceed section_width");
  p.rim_width = 0.015;  // the two bead faces would overlap
  expect_input_error(p, "scene.mesh.tire.rim_width: must exceed 2 carcass_thickness");
  p = TireParams();
  p.rim_width = 0.1, p.widest_height = 0.3;  // 62 mm inwards over 26 mm of height
  expect_input_error(p, "scene.mesh.tire.rim_width: the lower sidewall from the widest point");
  p = TireParams();
  p.cells_carcass = 1;  // the generator's own check (the schema's range comes first in a scene)
  expect_input_error(p, "scene.mesh.tire.cells_carcass: must be >= 2 (got 1)");
  p = TireParams();
  p.pattern.type = TirePattern::Type::Ribs;
  p.pattern.grooves = 0;
  expect_input_error(p, "scene.mesh.pattern.grooves: ribs need at least 1 groove");
  p = TireParams();
  p.cells_across = 2;
  p.pattern.type = TirePattern::Type::Lugs;
  expect_input_error(p, "scene.mesh.tire.cells_across: lugs need at least 3 (got 2)");
}

TEST(TireMesh, SceneKeys) {
  // the tire's keys are resolved with the tire generator only; other scenes resolve as before
  const grip::Json box =
      grip::resolve_scene(grip::Json::parse(R"({"mesh": {"generator": "box"}})"));
  EXPECT_FALSE(box.at("mesh").contains("tire"));
  EXPECT_FALSE(box.at("mesh").contains("pattern"));
  const grip::Json tire =
      grip::resolve_scene(grip::Json::parse(R"({"mesh": {"generator": "tire"}})"));
  EXPECT_EQ(tire.at("mesh").at("tire").at("cells_around"), 160);
  EXPECT_EQ(tire.at("mesh").at("pattern").at("type"), "smooth");
  EXPECT_FALSE(tire.at("mesh").at("tire").contains("center"));  // [0, 0, outer_radius]
  // keys the choices ignore are warned about, naming the choice
  const auto w = grip::ignored_keys(grip::Json::parse(
      R"({"mesh": {"generator": "box", "tire": {}, "pattern": {"type": "ribs", "pitches": 8}}})"));
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].rfind("scene.mesh.tire: ignored with scene.mesh.generator = box", 0), 0u);
  EXPECT_EQ(w[1].rfind("scene.mesh.pattern: ignored with scene.mesh.generator = box", 0), 0u);
  EXPECT_EQ(
      w[2].rfind("scene.mesh.pattern.pitches: ignored with scene.mesh.pattern.type = ribs", 0), 0u);
}

}  // namespace
