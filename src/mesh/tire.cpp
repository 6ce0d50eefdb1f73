// The tire generator (docs/tire.md). Runs once per scene: plain loops, no attempt at speed.
#include "mesh/tire.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Station {
  double y, r;    // point of the carcass mid-line
  double ny, nr;  // unit normal, pointing away from the air cavity
};

// A curve of the half profile: point and (unnormalised) outward normal at tau in [0, 1].
using Curve = std::function<void(double tau, double& y, double& r, double& ny, double& nr)>;

// n + 1 stations at equal arc length along a curve, tau = 0 first.
std::vector<Station> stations_along(const Curve& c, int n) {
  constexpr int K = 4000;  // polyline samples for the arc length (relative error ~1e-8)
  std::vector<double> tau(K + 1), len(K + 1, 0.0);
  double y0, r0, ny, nr;
  c(0.0, y0, r0, ny, nr);
  for (int k = 0; k <= K; ++k) {
    tau[k] = double(k) / K;
    double y, r;
    c(tau[k], y, r, ny, nr);
    if (k > 0) len[k] = len[k - 1] + std::hypot(y - y0, r - r0);
    y0 = y, r0 = r;
  }
  std::vector<Station> out;
  for (int q = 0; q <= n; ++q) {
    double t;
    if (q == 0 || q == n) {
      t = q == 0 ? 0.0 : 1.0;  // the ends exactly (tangent points of the pieces)
    } else {
      const double s = len[K] * q / n;
      const int k = int(std::upper_bound(len.begin(), len.end(), s) - len.begin()) - 1;
      t = tau[k] + (tau[k + 1] - tau[k]) * (s - len[k]) / (len[k + 1] - len[k]);
    }
    Station st;
    c(t, st.y, st.r, st.ny, st.nr);
    const double l = std::hypot(st.ny, st.nr);
    st.ny /= l, st.nr /= l;
    out.push_back(st);
  }
  return out;
}

double arc_length(const Curve& c) {
  constexpr int K = 4000;
  double len = 0, y0, r0, ny, nr;
  c(0.0, y0, r0, ny, nr);
  for (int k = 1; k <= K; ++k) {
    double y, r;
    c(double(k) / K, y, r, ny, nr);
    len += std::hypot(y - y0, r - r0);
    y0 = y, r0 = r;
  }
  return len;
}

std::string key(const char* name) {
  return fmt::format("scene.mesh.tire.{}", name);
}

// The right half of the carcass mid-line: shoulder (quarter ellipse from the tread edge,
// tangent horizontal, to the widest point, tangent radial), lower sidewall (half cosine from
// the widest point to the bead, tangent radial at both ends).
struct HalfProfile {
  Curve shoulder, lower;
  double r_c, r_e, r_rim, a, y_max, y_b;
};

HalfProfile half_profile(const TireParams& p) {
  const double t = p.carcass_thickness;
  HalfProfile h;
  h.r_c = p.outer_radius - p.tread_depth - p.tread_base - 0.5 * t;
  h.r_rim = 0.5 * p.rim_diameter;
  h.a = 0.5 * p.tread_width;
  h.y_max = 0.5 * (p.section_width - t);
  h.y_b = 0.5 * (p.rim_width - t);
  if (!(h.r_rim + 4 * t < h.r_c))
    throw InputError(fmt::format(
        "{}: the rim radius {:g} m must lie below the carcass mid-line under the tread "
        "(outer_radius - tread_depth - tread_base - carcass_thickness/2 = {:g} m) by more than "
        "4 carcass_thickness",
        key("rim_diameter"), h.r_rim, h.r_c));
  h.r_e = h.r_rim + p.widest_height * (h.r_c - h.r_rim);
  if (!(h.y_b > 0.5 * t))
    throw InputError(fmt::format("{}: must exceed 2 carcass_thickness (got {:g} m)",
                                 key("rim_width"), p.rim_width));
  if (!(h.y_b <= h.y_max))
    throw InputError(fmt::format("{}: must not exceed section_width {:g} m (got {:g} m)",
                                 key("rim_width"), p.section_width, p.rim_width));
  const double A = h.y_max - h.a, B = h.r_c - h.r_e;
  // the inner face of the carcass is the mid-line offset by t/2 towards the cavity: the
  // shoulder's smallest radius of curvature, min(A^2/B, B^2/A), must exceed t/2
  if (!(A > 0) || !(std::min(A * A / B, B * B / A) > 0.5 * t))
    throw InputError(fmt::format(
        "{}: leaves no room for the shoulder: (section_width - carcass_thickness - tread_width)/2 "
        "= {:g} m must be > 0 and the shoulder's radius of curvature > carcass_thickness/2 (got "
        "tread_width {:g} m)",
        key("tread_width"), A, p.tread_width));
  const double a = h.a, r_e = h.r_e, y_b = h.y_b, r_rim = h.r_rim, D = h.y_max - h.y_b;
  const double hl = r_e - r_rim;
  h.shoulder = [=](double tau, double& y, double& r, double& ny, double& nr) {
    const double phi = 0.5 * kPi * (1.0 - tau);
    y = a + A * std::cos(phi), r = r_e + B * std::sin(phi);
    ny = B * std::cos(phi), nr = A * std::sin(phi);
  };
  h.lower = [=](double tau, double& y, double& r, double& ny, double& nr) {
    const double u = 1.0 - tau;
    y = y_b + 0.5 * D * (1.0 - std::cos(kPi * u)), r = r_rim + u * hl;
    ny = hl, nr = -0.5 * D * kPi * std::sin(kPi * u);
  };
  // the lower sidewall's largest curvature, y'' = D pi^2 / (2 hl^2) at the bead and the widest
  // point (where y' = 0): its radius must exceed t/2 too
  if (D > 0 && !(2 * hl * hl / (D * kPi * kPi) > 0.5 * t))
    throw InputError(fmt::format(
        "{}: the lower sidewall from the widest point to the bead is too sharply curved for the "
        "carcass thickness (got rim_width {:g} m)",
        key("rim_width"), p.rim_width));
  return h;
}

void check_cells(const TireParams& p) {
  auto at_least = [](const char* name, int v, int lo) {
    if (v < lo) throw InputError(fmt::format("{}: must be >= {} (got {})", key(name), lo, v));
  };
  at_least("cells_around", p.cells_around, 8);
  at_least("cells_across", p.cells_across, 1);
  at_least("cells_depth", p.cells_depth, 1);
  at_least("cells_base", p.cells_base, 1);
  at_least("cells_carcass", p.cells_carcass, 2);
  at_least("cells_sidewall", p.cells_sidewall, 2);
  if (p.cells_apex < 0 || p.cells_apex >= p.cells_sidewall)
    throw InputError(fmt::format("{}: must lie in [0, cells_sidewall - 1] = [0, {}] (got {})",
                                 key("cells_apex"), p.cells_sidewall - 1, p.cells_apex));
}

// Widths of the N + 1 ribs between N circumferential grooves of g cells in n cells: equal,
// the remainder symmetric where it can be (centre rib first when the remainder is odd, then
// pairs from the shoulders inwards).
std::vector<int> rib_widths(int n, int N, int g) {
  const int ribs = N + 1, total = n - N * g;
  if (total < ribs)
    throw InputError(fmt::format(
        "scene.mesh.pattern.grooves: {} grooves of groove_width {} cells leave {} cells for "
        "the {} ribs of cells_across {} (each rib needs at least one cell)",
        N, g, total, ribs, n));
  std::vector<int> w(ribs, total / ribs);
  int extra = total % ribs;
  if (extra % 2 == 1 && ribs % 2 == 1) ++w[ribs / 2], --extra;
  for (int k = 0; extra > 0; ++k) {
    ++w[k], --extra;
    if (extra > 0) ++w[ribs - 1 - k], --extra;
  }
  return w;
}

}  // namespace

TireSection tire_section(const TireParams& p) {
  check_cells(p);
  const HalfProfile h = half_profile(p);
  const int n = p.cells_across, nt = p.cells_carcass, nb = p.cells_base, nd = p.cells_depth;
  const double L_sh = arc_length(h.shoulder), L_lo = arc_length(h.lower);
  const int n_sh = std::clamp(int(std::lround(p.cells_sidewall * L_sh / (L_sh + L_lo))), 1,
                              p.cells_sidewall - 1);
  const int n_lo = p.cells_sidewall - n_sh;
  // right half from the tread edge to the bead
  std::vector<Station> right = stations_along(h.shoulder, n_sh);
  const auto lower = stations_along(h.lower, n_lo);
  right.insert(right.end(), lower.begin() + 1, lower.end());
  // the whole profile: left bead, up the left sidewall, across the crown, down to the right bead
  std::vector<Station> st;
  for (auto it = right.rbegin(); it != right.rend(); ++it)
    st.push_back({-it->y, it->r, -it->ny, it->nr});
  for (int i = 1; i < n; ++i) st.push_back({-h.a + 2 * h.a * i / n, h.r_c, 0.0, 1.0});
  st.insert(st.end(), right.begin(), right.end());
  const int ns = p.cells_sidewall, M = int(st.size()) - 1;  // M = 2 ns + n cells along

  TireSection s;
  s.crown_radius = h.r_c;
  const double t = p.carcass_thickness;
  for (int q = 0; q <= M; ++q)
    for (int k = 0; k <= nt; ++k) {
      const double o = t * (double(k) / nt - 0.5);
      s.nodes.push_back({st[q].y + o * st[q].ny, st[q].r + o * st[q].nr});
    }
  auto cn = [&](int q, int k) { return q * (nt + 1) + k; };
  const int tread0 = int(s.nodes.size());
  const double r_top = h.r_c + 0.5 * t;  // the carcass's outer face under the tread
  for (int i = 0; i <= n; ++i) {
    const double y = s.nodes[cn(ns + i, nt)][0];
    for (int l = 1; l <= nb + nd; ++l) {
      const double r = l <= nb ? r_top + p.tread_base * l / nb
                               : p.outer_radius - p.tread_depth * double(nb + nd - l) / nd;
      s.nodes.push_back({y, l == nb + nd ? p.outer_radius : r});
    }
  }
  auto tn = [&](int i, int l) { return l == 0 ? cn(ns + i, nt) : tread0 + i * (nb + nd) + l - 1; };
  for (int q = 0; q < M; ++q)
    for (int k = 0; k < nt; ++k)
      s.carcass.push_back({cn(q, k), cn(q + 1, k), cn(q + 1, k + 1), cn(q, k + 1)});
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < nb + nd; ++l)
      s.tread.push_back({tn(i, l), tn(i + 1, l), tn(i + 1, l + 1), tn(i, l + 1)});
  for (int q = 0; q < M; ++q) {
    s.inner.push_back({cn(q, 0), cn(q + 1, 0)});
    s.ply.push_back({cn(q, nt / 2), cn(q + 1, nt / 2)});
    if (q >= ns && q < ns + n) s.belt.push_back({cn(q, nt), cn(q + 1, nt)});
  }
  return s;
}

std::vector<char> tire_pattern_removed(const TireParams& p) {
  const TirePattern& pt = p.pattern;
  const int n = p.cells_across, N = p.cells_around;
  std::vector<char> removed(size_t(N) * n, 0);
  if (pt.type == TirePattern::Type::Smooth) return removed;
  const auto at = [&](int j, int i) -> char& { return removed[size_t(((j % N) + N) % N) * n + i]; };
  std::vector<char> groove(n, 0);  // circumferential grooves across
  if (pt.type == TirePattern::Type::Ribs || pt.type == TirePattern::Type::Blocks) {
    if (pt.type == TirePattern::Type::Ribs && pt.grooves < 1)
      throw InputError("scene.mesh.pattern.grooves: ribs need at least 1 groove (got 0)");
    if (pt.grooves > 0) {
      const auto w = rib_widths(n, pt.grooves, pt.groove_width);
      int i = 0;
      for (int g = 0; g < pt.grooves; ++g) {
        i += w[g];
        for (int c = 0; c < pt.groove_width; ++c) groove[i++] = 1;
      }
    }
    for (int j = 0; j < N; ++j)
      for (int i = 0; i < n; ++i) at(j, i) = groove[i];
    if (pt.type == TirePattern::Type::Ribs) return removed;
  }
  // lateral grooves: pitches around, lateral_groove_width cells each
  if (pt.pitches < 1 || N % pt.pitches != 0)
    throw InputError(fmt::format("scene.mesh.pattern.pitches: must divide cells_around {} (got {})",
                                 N, pt.pitches));
  const int L = N / pt.pitches;
  if (pt.lateral_groove_width >= L)
    throw InputError(fmt::format(
        "scene.mesh.pattern.lateral_groove_width: must be less than the pitch, cells_around / "
        "pitches = {} cells (got {})",
        L, pt.lateral_groove_width));
  std::vector<int> shift(n, 0);
  std::vector<char> cut(n, 1);
  if (pt.type == TirePattern::Type::Lugs) {
    // V-shaped lugs: from each shoulder towards the centre at lug_angle to the axis, a
    // staircase of whole cells whose neighbouring columns share at least one cell face (a step
    // less than the groove's width); the centre rib (the middle 2 cells, 1 when cells_across
    // is odd) is not cut
    const double a = 0.5 * p.tread_width, dy = p.tread_width / n;
    const double ds = 2 * kPi * p.outer_radius / N;
    const double tn = std::tan(pt.lug_angle * kPi / 180.0);
    for (int i = 0; i < n; ++i) {
      const double y = -a + dy * (i + 0.5);
      shift[i] = int(std::lround((a - 0.5 * dy - std::abs(y)) * tn / ds));
    }
    if (n < 3)
      throw InputError(
          fmt::format("scene.mesh.tire.cells_across: lugs need at least 3 (got {})", n));
    for (int i = (n - 1) / 2; i <= n / 2; ++i) cut[i] = 0;
    for (int i = 0; i + 1 < n; ++i)
      if (cut[i] && cut[i + 1] && std::abs(shift[i + 1] - shift[i]) >= pt.lateral_groove_width)
        throw InputError(fmt::format(
            "scene.mesh.pattern.lug_angle: {:g} deg steps the groove by {} cells between "
            "neighbouring cells across, not less than its lateral_groove_width {} (the groove "
            "would break into pieces touching at corners); lower the angle or widen the groove",
            pt.lug_angle, std::abs(shift[i + 1] - shift[i]), pt.lateral_groove_width));
  }
  for (int q = 0; q < pt.pitches; ++q)
    for (int c = 0; c < pt.lateral_groove_width; ++c)
      for (int i = 0; i < n; ++i)
        if (cut[i]) at(q * L + shift[i] + c, i) = 1;
  return removed;
}

Mesh make_tire(const TireParams& p) {
  const TireSection s = tire_section(p);
  const std::vector<char> removed = tire_pattern_removed(p);
  const int N = p.cells_around, n = p.cells_across, nt = p.cells_carcass;
  const int nb = p.cells_base, nd = p.cells_depth, ns = p.cells_sidewall;
  const int M = 2 * ns + n, n2 = int(s.nodes.size());
  Mesh m;
  // every section node at every angle; unused ones are dropped below
  std::vector<double> X(3 * size_t(N) * n2);
  for (int j = 0; j < N; ++j) {
    const double th = 2 * kPi * j / N, sn = std::sin(th), cs = std::cos(th);
    for (int q = 0; q < n2; ++q) {
      double* x = &X[3 * (size_t(j) * n2 + q)];
      const double r = s.nodes[q][1];
      x[0] = p.center[0] + r * sn;
      x[1] = p.center[1] + s.nodes[q][0];
      x[2] = p.center[2] - r * cs;
    }
  }
  auto gid = [&](int j, int q) { return (j % N) * n2 + q; };
  auto hex_of = [&](const std::array<int, 4>& q, int j) {
    return std::array<int, 8>{gid(j, q[0]), gid(j, q[1]), gid(j + 1, q[1]), gid(j + 1, q[0]),
                              gid(j, q[3]), gid(j, q[2]), gid(j + 1, q[2]), gid(j + 1, q[3])};
  };
  auto is_removed = [&](int j, int i) { return removed[size_t((j + N) % N) * n + i] != 0; };
  auto add_face = [&](const char* name, int e, int f) {
    QuadSurface& sf = m.surfaces[name];
    std::array<int, 4> nodes;
    for (int a = 0; a < 4; ++a) nodes[a] = m.hex[e][kHexFaces[f][a]];
    sf.faces.push_back(nodes);
    sf.elements.push_back(e);
  };
  auto& tread = m.element_sets["tread"];
  auto& carcass = m.element_sets["carcass"];
  std::vector<int> apex, body;  // with cells_apex > 0: the bead region and the rest
  auto& base = m.element_sets["tread_base"];
  auto& pattern = m.element_sets["tread_pattern"];
  for (int j = 0; j < N; ++j) {
    for (int q = 0; q < M; ++q)
      for (int k = 0; k < nt; ++k) {
        const int e = m.num_elements();
        m.hex.push_back(hex_of(s.carcass[size_t(q) * nt + k], j));
        carcass.push_back(e);
        if (p.cells_apex > 0)
          (q < p.cells_apex || q >= M - p.cells_apex ? apex : body).push_back(e);
        if (k == 0) add_face("inner", e, 0);
        if (k == nt / 2 - 1) add_face("ply", e, 1);
        if (k == nt - 1) add_face(q >= ns && q < ns + n ? "belt" : "sidewall", e, 1);
        if (q == 0) add_face("bead", e, 5);
        if (q == M - 1) add_face("bead", e, 3);
      }
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < nb + nd; ++l) {
        const bool in_pattern = l >= nb;
        if (in_pattern && is_removed(j, i)) continue;
        const int e = m.num_elements();
        m.hex.push_back(hex_of(s.tread[size_t(i) * (nb + nd) + l], j));
        tread.push_back(e);
        (in_pattern ? pattern : base).push_back(e);
        // faces that can touch the road: the outer face, the groove bottoms, the groove walls
        // and the tread's shoulders
        if (l == nb + nd - 1 || (l == nb - 1 && is_removed(j, i))) add_face("tread_surface", e, 1);
        if (in_pattern) {
          if (i > 0 && is_removed(j, i - 1)) add_face("tread_surface", e, 5);
          if (i + 1 < n && is_removed(j, i + 1)) add_face("tread_surface", e, 3);
          if (is_removed(j - 1, i)) add_face("tread_surface", e, 2);
          if (is_removed(j + 1, i)) add_face("tread_surface", e, 4);
        }
        if (i == 0) add_face("tread_surface", e, 5);
        if (i == n - 1) add_face("tread_surface", e, 3);
      }
  }
  if (p.cells_apex > 0) {
    m.element_sets["bead_apex"] = std::move(apex);
    m.element_sets["carcass_body"] = std::move(body);
  }
  // drop the nodes no element uses (inside wide grooves), keeping the order of the others
  std::vector<int> renum(size_t(N) * n2, -1);
  for (const auto& h : m.hex)
    for (int v : h) renum[v] = 0;
  int next = 0;
  for (size_t v = 0; v < renum.size(); ++v)
    if (renum[v] == 0) {
      renum[v] = next++;
      m.x0.insert(m.x0.end(), &X[3 * v], &X[3 * v] + 3);
    }
  for (auto& h : m.hex)
    for (int& v : h) v = renum[v];
  for (auto& [name, sf] : m.surfaces)
    for (auto& f : sf.faces)
      for (int& v : f) v = renum[v];
  add_surface_node_sets(m);
  // the nodes of the carcass's elements (with the tread's base nodes on `belt`): a rigid body
  // on them makes a rigid carcass, the tread alone deformable (the brush model's tire)
  {
    std::vector<char> in(m.x0.size() / 3, 0);
    for (int e : m.element_sets.at("carcass"))
      for (int v : m.hex[e]) in[v] = 1;
    auto& set = m.node_sets["carcass"];
    for (size_t v = 0; v < in.size(); ++v)
      if (in[v]) set.push_back(static_cast<int>(v));
  }
  check_mesh(m, "scene.mesh (tire)");
  return m;
}

}  // namespace grip
