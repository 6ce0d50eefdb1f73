// Requirement: parts with their own materials. A bar of two linear-elastic parts in series
// (nu = 0, E1 = 1 MPa over the lower 10 mm, E2 = 10 MPa over the upper 10 mm, 2 x 2 mm section,
// a Gmsh mesh with the physical volumes `soft` and `stiff`), clamped at the bottom and pressed
// by a follower pressure p = 1 kPa on its top, damped to rest: each part's strain, from its
// history column internal_energy_<part> = E_i eps_i^2 A L_i / 2, equals p / E_i within 1e-6
// (a uniform strain is exact for the hex8; the residual motion after 30 ms of critical-scale
// damping is below 1e-12 of the static strain). Also: the two parts sum to internal_energy, and
// the errors of the parts' keys name their key paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "tests/support/record.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kE1 = 1.0e6, kE2 = 1.0e7, kP = 1.0e3, kA = 4e-6, kL = 0.01;

std::string mesh_file() {
  const fs::path dir = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "two_part_bar";
  fs::create_directories(dir);
  const std::string geo = (dir / "bar.geo").string(), msh = (dir / "bar.msh").string();
  std::ofstream(geo) << R"(
Point(1) = {0, 0, 0}; Point(2) = {0.002, 0, 0}; Point(3) = {0.002, 0.002, 0};
Point(4) = {0, 0.002, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Transfinite Curve{1, 2, 3, 4} = 3;
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Surface{1}; Recombine Surface{1};
a[] = Extrude {0, 0, 0.01} { Surface{1}; Layers{4}; Recombine; };
b[] = Extrude {0, 0, 0.01} { Surface{a[0]}; Layers{4}; Recombine; };
Physical Surface("bottom") = {1};
Physical Surface("top") = {b[0]};
Physical Volume("soft") = {a[1]};
Physical Volume("stiff") = {b[1]};
)";
  fs::remove(msh);
  const std::string cmd = "gmsh -3 -format msh41 -o '" + msh + "' '" + geo + "' > '" +
                          (dir / "gmsh.log").string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "gmsh failed";
  return msh;
}

grip::Json bar(const std::string& msh) {
  return grip::Json::parse(R"({
    "mesh": {"generator": "gmsh", "file": ")" +
                           msh + R"("},
    "materials": {
      "m1": {"model": "linear_elastic", "E": 1.0e6, "nu": 0.0, "density": 1000.0},
      "m2": {"model": "linear_elastic", "E": 1.0e7, "nu": 0.0, "density": 1000.0}},
    "parts": {
      "soft": {"elements": "soft", "material": "m1", "formulation": "full"},
      "stiff": {"elements": "stiff", "material": "m2", "formulation": "full"}},
    "damping": {"mass_proportional": 5000.0},
    "constraints": {"base": {"nodes": "bottom", "type": "displacement", "component": "all",
                             "value": 0.0}},
    "loads": {"push": {"surface": "top", "value": 1.0e3,
                       "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.005}}},
    "time": {"end": 0.03},
    "output": {"history_interval": 1e-3}
  })");
}

grip::RunResult run(const grip::Json& s) {
  grip::RunOptions o;
  o.write_files = false;
  return grip::run_scene(grip::resolve_scene(s), o);
}

std::string input_error(const grip::Json& s) {
  try {
    run(s);
  } catch (const grip::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TwoPartBar, EachPartStrainsAsItsOwnMaterial) {
  const std::string msh = mesh_file();
  const grip::RunResult r = run(bar(msh));
  const double U1 = r.final_value("internal_energy_soft"),
               U2 = r.final_value("internal_energy_stiff");
  const double eps1 = std::sqrt(2 * U1 / (kE1 * kA * kL)),
               eps2 = std::sqrt(2 * U2 / (kE2 * kA * kL));
  const double e1 = eps1 / (kP / kE1) - 1, e2 = eps2 / (kP / kE2) - 1;
  std::printf("strain soft %.9e (p/E1 %.9e, %.2e), stiff %.9e (p/E2 %.9e, %.2e)\n", eps1, kP / kE1,
              e1, eps2, kP / kE2, e2);
  EXPECT_LT(std::abs(e1), 1e-6);
  EXPECT_LT(std::abs(e2), 1e-6);
  EXPECT_NEAR(U1 + U2, r.final_value("internal_energy"), 1e-12 * (U1 + U2));
  grip::test::record("two-part bar in series, E1 = 1 MPa, E2 = 10 MPa",
                     "soft part strain / (p/E1) - 1", e1, 1e-6);
  grip::test::record("two-part bar in series, E1 = 1 MPa, E2 = 10 MPa",
                     "stiff part strain / (p/E2) - 1", e2, 1e-6);
}

TEST(TwoPartBar, PartErrorsNameTheirKeys) {
  const std::string msh = mesh_file();
  grip::Json s = bar(msh);
  s["parts"]["soft"]["material"] = "m3";
  EXPECT_EQ(input_error(s),
            "scene.parts.soft.material: unknown material 'm3' (scene.materials has: m1, m2)");
  s = bar(msh);
  s["parts"]["soft"]["elements"] = "sof";
  EXPECT_EQ(input_error(s),
            "scene.parts.soft.elements: unknown element set 'sof' (the mesh has: "
            "all, soft, stiff)");
  s = bar(msh);
  s["parts"].erase("stiff");
  EXPECT_NE(input_error(s).find("scene.parts: element "), std::string::npos);
  s = bar(msh);
  s["parts"]["stiff"]["elements"] = "all";
  EXPECT_NE(input_error(s).find("is also in part 'soft'"), std::string::npos);
  s = bar(msh);
  s["material"] = grip::Json::parse(R"({"model": "neo_hookean"})");
  EXPECT_EQ(input_error(s),
            "scene.parts: cannot be combined with scene.material (scene.material + scene.element "
            "make one part of all elements; with scene.parts give the materials under "
            "scene.materials and the element keys in each part)");
}
