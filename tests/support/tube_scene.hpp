#pragma once
// A thin rubber tube with hoop cords, inflated: the verification scene of the membranes. The
// tube (axis z, inner radius R, wall t, height h) is one hex8 cell through its wall, written as
// a Gmsh 4.1 file with the physical surface `inner` and volume `tube`; a membrane with cords at
// 90 deg to z (direction [0, 0, 1]: the hoop direction) lies on `inner`, which the pressure
// loads. Every node is held in z (plane strain: the ends are open, the tube does not lengthen).
// The rubber is very soft (its hoop stiffness G t ~ 1e-5 of the cords'), so the cords carry the
// pressure: hoop force per length N = p r at rest, and since the cords' Green strain gives
// N = S lambda with lambda = r / R, S = p R exactly (also for the polygon of the mesh).
#include <cmath>
#include <fstream>
#include <string>

#include "input/json_tree.hpp"

namespace grip::test {

struct Tube {
  double R = 0.1, t = 0.002, h = 0.01;
  int around = 64;
  double k = 1.0e6;     ///< cord stiffness EA/s, N/m
  double p = 1.0e4;     ///< inflation pressure, Pa
  double mpa = 1.0;     ///< membrane mass per area, kg/m^2
  double rho = 1000.0;  ///< rubber density
};

/// Writes the tube's mesh to `path`.
inline void write_tube_mesh(const Tube& tb, const std::string& path) {
  const int n = tb.around;
  // nodes (i around, j = 0 inner / 1 outer, k = 0 bottom / 1 top): tag 1 + i + n (j + 2 k)
  auto tag = [n](int i, int j, int k) { return 1 + (i % n) + n * (j + 2 * k); };
  const int nn = 4 * n;
  std::ofstream f(path);
  f << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  f << "$PhysicalNames\n2\n2 1 \"inner\"\n3 2 \"tube\"\n$EndPhysicalNames\n";
  f << "$Entities\n0 0 1 1\n1 -1 -1 0 1 1 1 1 1 0\n1 -1 -1 0 1 1 1 1 2 0\n$EndEntities\n";
  f << "$Nodes\n1 " << nn << " 1 " << nn << "\n3 1 0 " << nn << "\n";
  for (int m = 1; m <= nn; ++m) f << m << "\n";
  f.precision(17);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n, r = tb.R + j * tb.t;
        f << r * std::cos(a) << " " << r * std::sin(a) << " " << k * tb.h << "\n";
      }
  f << "$EndNodes\n";
  f << "$Elements\n2 " << 2 * n << " 1 " << 2 * n << "\n2 1 3 " << n << "\n";
  for (int i = 0; i < n; ++i)
    f << 1 + i << " " << tag(i, 0, 0) << " " << tag(i + 1, 0, 0) << " " << tag(i + 1, 0, 1) << " "
      << tag(i, 0, 1) << "\n";
  f << "3 1 5 " << n << "\n";
  // bottom face counter-clockwise seen from +z: inner i, outer i, outer i+1, inner i+1
  for (int i = 0; i < n; ++i) {
    f << 1 + n + i;
    for (int k = 0; k < 2; ++k)
      f << " " << tag(i, 0, k) << " " << tag(i, 1, k) << " " << tag(i + 1, 1, k) << " "
        << tag(i + 1, 0, k);
    f << "\n";
  }
  f << "$EndElements\n";
}

/// The inflation scene: smooth step of the pressure over 5 ms, held 5 ms, mass-proportional
/// damping near critical for the breathing mode (omega = sqrt(k / (m R^2))).
inline Json tube_scene(const Tube& tb, const std::string& mesh_path) {
  const double m_area = tb.mpa + tb.rho * tb.t;
  const double omega = std::sqrt(tb.k / (m_area * tb.R * tb.R));
  Json s;
  s["title"] = "inflated tube with hoop cords";
  s["mesh"] = {{"generator", "gmsh"}, {"file", mesh_path}};
  s["material"] = {
      {"model", "neo_hookean"}, {"density", tb.rho}, {"C10", 1.0e3}, {"bulk_modulus", 1.0e5}};
  s["membranes"]["hoop"] = {
      {"surface", "inner"},
      {"mass_per_area", tb.mpa},
      {"direction", {0.0, 0.0, 1.0}},
      {"layers", {{"cords", {{"stiffness", tb.k}, {"angle", 90.0}, {"compression_factor", 0.5}}}}}};
  s["damping"] = {{"mass_proportional", 1.6 * omega}};
  s["constraints"]["plane"] = {
      {"nodes", "all"}, {"type", "displacement"}, {"component", "z"}, {"value", 0.0}};
  s["loads"]["inflation"] = {
      {"surface", "inner"},
      {"type", "pressure"},
      {"value", tb.p},
      {"amplitude", {{"type", "smooth_step"}, {"start", 0.0}, {"end", 0.005}}}};
  s["time"] = {{"end", 0.010}};
  s["output"] = {{"history_interval", 1e-4}};
  return s;
}

}  // namespace grip::test
