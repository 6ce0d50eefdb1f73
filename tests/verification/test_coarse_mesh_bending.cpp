// Coarse-mesh accuracy in bending: a cantilever of square section h x h, its end face `tip`
// given a z-displacement delta = 1e-3 L (a smooth step, then held; mass-proportional damping
// settles it), for beams of slenderness L/h = 4 and 10 and cubic elements, 1 and 2 elements
// through the thickness (mesh (L/h) n x n x n), with the four hex8 formulations. Measured: the
// end force R; the tip deflection under a given load relative to the Timoshenko beam is
// delta_FE / delta_T = F_T / R, with
//   F_T = delta / (L^3 / (3 E I) + L / (k G A)),  k = 10 (1 + nu) / (12 + 11 nu)  (Cowper)
// (linear response: delta = 1e-3 L). Two materials:
//   - linear_elastic E = 2.6 MPa, nu = 0.3;
//   - neo_hookean C10 = 0.5 MPa, K = 1000 G (G = 1 MPa): near-incompressible rubber, where an
//     element that locks volumetrically is far too stiff.
// Two root conditions:
//   - the beam's clamp (the one the Timoshenko solution has): the root section stays plane and
//     does not move axially (u_x = 0 on `root`), it is held in z on its neutral axis
//     (`root_axis`, z = h/2) and in y on its mid-plane (`root_mid`, y = h/2), so it contracts
//     laterally as freely as any other section; with 1 element through the thickness there is
//     no node on the axis, and the root is held in z everywhere and in y on its edge y = 0
//     (`root_edge`). The mesh is written as a Gmsh file with these node sets.
//   - the 3-D clamp (every component of the root held, L/h = 4): the root cannot contract
//     laterally, a singular corner for a near-incompressible material, which the beam model
//     does not have. Its converged 3-D solution (fbar with 2, 4, 8 elements through the
//     thickness, Richardson at the observed order; assumed_strain 2-4-8 agrees to 0.2 %):
//       linear_elastic nu = 0.3:  fbar 0.9594 0.9736 0.9806 (order 1.0) -> 0.9874 of Timoshenko
//       neo_hookean K/G = 1000:   fbar 0.9011 0.9311 0.9444 (order 1.2) -> 0.955 of Timoshenko
// Requirement (assumed_strain and one_point_fbar, 2 elements through the thickness): tip
// deflection within 5 % of the Timoshenko beam, and for K/G = 1000 no volumetric locking (within
// 5 %): asserted with the beam's clamp (measured: assumed_strain within 0.5 %, one_point_fbar,
// which has fbar's parasitic shear, within 2.9 %; docs/verification.md). With the 3-D clamp at
// K/G = 1000 the coarse mesh misses the singular corner (assumed_strain -6.7 % of the converged
// 3-D solution; fbar -5.6 %): not locking (full: 0.20 of Timoshenko); asserted for
// assumed_strain as a regression bound (8 %). The other formulations are recorded for the table
// of docs/verification.md, not asserted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "tests/support/record.hpp"

namespace {

constexpr double kH = 0.01, kRho = 1100.0;

struct Material {
  const char* label;
  grip::Json json;
  double E, nu, G;
  double converged_3d_l4;  ///< converged 3-D deflection / Timoshenko at L/h = 4 (file comment)
};

Material linear_elastic() {
  return {"linear_elastic nu = 0.3",
          {{"model", "linear_elastic"}, {"density", kRho}, {"E", 2.6e6}, {"nu", 0.3}},
          2.6e6,
          0.3,
          1.0e6,
          0.9874};
}

Material rubber() {
  const double G = 1e6, K = 1000 * G;
  const double nu = (3 * K - 2 * G) / (2 * (3 * K + G)), E = 9 * K * G / (3 * K + G);
  return {"neo_hookean K/G = 1000",
          {{"model", "neo_hookean"}, {"density", kRho}, {"C10", G / 2}, {"bulk_modulus", K}},
          E,
          nu,
          G,
          0.955};
}

struct Outcome {
  double ratio;    // delta_FE / delta_T
  double hg;       // hourglass / internal energy
  double settled;  // kinetic / internal energy at the end
  double wall;
};

/// The cantilever's box mesh (nx x n x n cells of L x h x h) as a Gmsh 4.1 file with the node
/// sets of the file comment (one point entity per set, its nodes as point elements).
void write_beam_mesh(const std::string& path, double L, int nx, int n) {
  const int ny = n, nz = n;
  auto tag = [&](int i, int j, int k) { return 1 + i + (nx + 1) * (j + (ny + 1) * k); };
  const int nn = (nx + 1) * (ny + 1) * (nz + 1);
  std::vector<std::pair<std::string, std::vector<int>>> sets(5);
  sets[0].first = "root", sets[1].first = "root_axis", sets[2].first = "root_mid";
  sets[3].first = "root_edge", sets[4].first = "tip";
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j) {
      sets[0].second.push_back(tag(0, j, k));
      if (2 * k == nz) sets[1].second.push_back(tag(0, j, k));
      if (2 * j == ny) sets[2].second.push_back(tag(0, j, k));
      if (j == 0) sets[3].second.push_back(tag(0, j, k));
      sets[4].second.push_back(tag(nx, j, k));
    }
  std::ofstream f(path);
  f.precision(17);
  f << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n" << sets.size() + 1 << "\n";
  for (size_t s = 0; s < sets.size(); ++s) f << "0 " << s + 1 << " \"" << sets[s].first << "\"\n";
  f << "3 " << sets.size() + 1 << " \"beam\"\n$EndPhysicalNames\n";
  f << "$Entities\n" << sets.size() << " 0 0 1\n";
  for (size_t s = 0; s < sets.size(); ++s) f << s + 1 << " 0 0 0 1 " << s + 1 << "\n";
  f << "1 0 0 0 " << L << " " << kH << " " << kH << " 1 " << sets.size() + 1 << " 0\n";
  f << "$EndEntities\n$Nodes\n1 " << nn << " 1 " << nn << "\n3 1 0 " << nn << "\n";
  for (int m = 1; m <= nn; ++m) f << m << "\n";
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        f << L * i / nx << " " << kH * j / ny << " " << kH * k / nz << "\n";
  const int ne = nx * ny * nz;
  int npts = 0;
  for (const auto& st : sets) npts += static_cast<int>(st.second.size());
  f << "$EndNodes\n$Elements\n"
    << sets.size() + 1 << " " << ne + npts << " 1 " << ne + npts << "\n";
  int e = 1;
  for (size_t s = 0; s < sets.size(); ++s) {
    f << "0 " << s + 1 << " 15 " << sets[s].second.size() << "\n";
    for (int t : sets[s].second) f << e++ << " " << t << "\n";
  }
  f << "3 1 5 " << ne << "\n";
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        f << e++ << " " << tag(i, j, k) << " " << tag(i + 1, j, k) << " " << tag(i + 1, j + 1, k)
          << " " << tag(i, j + 1, k) << " " << tag(i, j, k + 1) << " " << tag(i + 1, j, k + 1)
          << " " << tag(i + 1, j + 1, k + 1) << " " << tag(i, j + 1, k + 1) << "\n";
  f << "$EndElements\n";
}

enum class Clamp { beam, full };

grip::Json displacement(const char* nodes, const char* component, double value) {
  return {{"nodes", nodes}, {"type", "displacement"}, {"component", component}, {"value", value}};
}

Outcome cantilever(const Material& m, const std::string& form, double slenderness, int n,
                   Clamp clamp) {
  const double L = slenderness * kH, delta = 1e-3 * L;
  const int nx = int(std::lround(slenderness * n));
  // first mode of the clamped-pinned beam (15.42 sqrt(EI / (rho A L^4))): period T1; the ramp
  // takes 2 T1, mass-proportional damping alpha = 1.5 omega1 (0.75 of critical for that mode),
  // then 4 T1 of hold (residual motion e^(-alpha 4 T1 / 2) ~ 1e-8)
  const double c0 = std::sqrt(m.E / kRho);
  const double omega1 = 15.42 * c0 * kH / (std::sqrt(12.0) * L * L), T1 = 2 * M_PI / omega1;
  grip::Json s;
  s["title"] = "cantilever, prescribed end deflection";
  std::string mesh_file;
  if (clamp == Clamp::beam) {
    mesh_file = (std::filesystem::temp_directory_path() /
                 ("grip_cantilever_" + std::to_string(::getpid()) + "_" + std::to_string(nx) + "x" +
                  std::to_string(n) + ".msh"))
                    .string();
    write_beam_mesh(mesh_file, L, nx, n);
    s["mesh"] = {{"generator", "gmsh"}, {"file", mesh_file}};
    s["constraints"]["root_x"] = displacement("root", "x", 0.0);
    if (n % 2 == 0) {
      s["constraints"]["root_z"] = displacement("root_axis", "z", 0.0);
      s["constraints"]["root_y"] = displacement("root_mid", "y", 0.0);
    } else {
      s["constraints"]["root_z"] = displacement("root", "z", 0.0);
      s["constraints"]["root_y"] = displacement("root_edge", "y", 0.0);
    }
  } else {
    s["mesh"] = {{"generator", "box"}, {"size", {L, kH, kH}}, {"cells", {nx, n, n}}};
    s["constraints"]["root"] = displacement("xmin", "all", 0.0);
  }
  s["material"] = m.json;
  s["element"] = {{"formulation", form}};
  s["damping"] = {{"mass_proportional", 1.5 * omega1}};
  s["constraints"]["tip"] = displacement(clamp == Clamp::beam ? "tip" : "xmax", "z", -delta);
  s["constraints"]["tip"]["amplitude"] = {{"type", "smooth_step"}, {"start", 0.0}, {"end", 2 * T1}};
  // dt_safety 0.5: at K/G = 1000 the free corners' critical step is below 0.9 of the estimate
  s["time"] = {{"end", 6 * T1}, {"dt_safety", 0.5}};
  grip::RunOptions o;
  o.write_files = false;
  grip::RunResult res;
  try {
    res = grip::run_scene(grip::resolve_scene(s), o);
  } catch (const std::exception& e) {
    // 1 element through the thickness with reduced: an hourglass mode (recorded, not asserted)
    std::printf("  %s, %s: %s\n", m.label, form.c_str(), e.what());
    if (!mesh_file.empty()) std::filesystem::remove(mesh_file);
    return {NAN, NAN, NAN, NAN};
  }
  if (!mesh_file.empty()) std::filesystem::remove(mesh_file);
  const double R = std::abs(res.final_value("reaction_tip_z"));
  const double I = std::pow(kH, 4) / 12, A = kH * kH;
  const double k = 10 * (1 + m.nu) / (12 + 11 * m.nu);
  const double FT = delta / (std::pow(L, 3) / (3 * m.E * I) + L / (k * m.G * A));
  const double ie = res.final_value("internal_energy");
  return {FT / R, res.final_value("hourglass_energy") / ie, res.final_value("kinetic_energy") / ie,
          res.wall_time_s};
}

// The beam's clamp at L/h = 4 and 10, against Timoshenko (the requirement).
void beam_clamp_series(const Material& m) {
  for (double slenderness : {4.0, 10.0})
    for (int n : {1, 2})
      for (const char* form : {"reduced", "assumed_strain", "one_point_fbar", "full", "fbar"}) {
        const Outcome r = cantilever(m, form, slenderness, n, Clamp::beam);
        std::printf(
            "  beam clamp, %s, L/h = %g, %d through the thickness, %s: delta/delta_T = %.4f, "
            "hourglass share %.3g, KE/IE %.2g (%.2f s)\n",
            m.label, slenderness, n, form, r.ratio, r.hg, r.settled, r.wall);
        const std::string cs = std::string("cantilever L/h = ") + (slenderness == 4 ? "4" : "10") +
                               ", beam clamp, " + m.label + ", " + form;
        const std::string q = "tip deflection / Timoshenko - 1";
        const std::string fs = form;
        if ((fs == "assumed_strain" || fs == "one_point_fbar") && n == 2) {
          EXPECT_LT(r.settled, 1e-6);  // static: the comparison is made at rest
          EXPECT_NEAR(r.ratio, 1.0, 0.05) << cs;
          grip::test::record(cs, q, r.ratio - 1, 0.05)
              .level("elements through the thickness", n)
              .note("the required 5 %");
        } else {
          grip::test::record(cs, q, r.ratio - 1, NAN)
              .info()
              .level("elements through the thickness", n)
              .note(r.settled < 1e-6 ? "" : "not at rest at the end (KE/IE above 1e-6) or failed");
        }
      }
}

// The 3-D clamp at L/h = 4, against its converged 3-D solution.
void full_clamp_series(const Material& m) {
  for (int n : {1, 2})
    for (const char* form : {"reduced", "assumed_strain", "one_point_fbar", "full", "fbar"}) {
      const Outcome r = cantilever(m, form, 4.0, n, Clamp::full);
      std::printf(
          "  3-D clamp, %s, L/h = 4, %d through the thickness, %s: delta/delta_T = %.4f, "
          "converged 3-D %.4f, hourglass share %.3g, KE/IE %.2g (%.2f s)\n",
          m.label, n, form, r.ratio, r.ratio / m.converged_3d_l4, r.hg, r.settled, r.wall);
      const std::string cs = std::string("cantilever L/h = 4, 3-D clamp, ") + m.label + ", " + form;
      const std::string q = "tip deflection / converged 3-D - 1";
      if (std::string(form) == "assumed_strain" && n == 2) {
        EXPECT_LT(r.settled, 1e-6);
        // regression bound of the measured level (file comment)
        EXPECT_NEAR(r.ratio / m.converged_3d_l4, 1.0, 0.08) << cs;
        grip::test::record(cs, q, r.ratio / m.converged_3d_l4 - 1, NAN)
            .info()
            .level("elements through the thickness", n)
            .note("the clamp's singular corner: a regression bound of 8 % is asserted");
      } else {
        grip::test::record(cs, q, r.ratio / m.converged_3d_l4 - 1, NAN)
            .info()
            .level("elements through the thickness", n)
            .note(r.settled < 1e-6 ? "" : "not at rest at the end (KE/IE above 1e-6) or failed");
      }
    }
}

TEST(CoarseMeshBending, LinearElasticCantilever) {
  beam_clamp_series(linear_elastic());
  full_clamp_series(linear_elastic());
}

TEST(CoarseMeshBending, NearIncompressibleRubberCantilever) {
  beam_clamp_series(rubber());
  full_clamp_series(rubber());
}

}  // namespace
