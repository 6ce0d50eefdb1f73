#pragma once
// A uniform box of rubber (cells hx = hy = hz) with a membrane of cords along x on its top
// surface: the scene of the membranes' mass scaling (time.mass_scaling_dt). On this mesh the
// cords' Gershgorin step has a closed form, the same at every top node:
//
//   per quad of the top (hx by hy, cords along x) the derivative along the cords at a Gauss
//   point is D_a = xi_a (1 + eta_a eta) / (2 hx), sum_a |D_a| = 2 / hx, and each corner's row
//   sum (component x; y and z are 0) is k (hx hy / 4) (2 / hx) sum_gp |D_a| = k hy / hx;
//   a top node's mass is rho hz / 2 + mass_per_area per unit area of its quads, and its row
//   sum k / hx^2 per unit area of them (edge and corner nodes have fewer quads, in the same
//   proportion), so r / m = 4 k / (hx^2 (rho hz / 2 + mu)) at every top node, and
//   dt_cords = 2 sqrt(m / r) = hx sqrt((rho hz / 2 + mu) / k).
//
// Mass scaling to a step T = target / dt_safety above dt_cords raises every top node to
// m = r T^2 / 4: the added mass is  N_q hx hy (k T^2 / hx^2 - rho hz / 2 - mu)  (N_q quads),
// and the hex elements (their step far above T) get none. The box flies at a uniform velocity
// (kinetic energy 1/2 (M + added) v^2 at t = 0) and a pressure on xmax (smooth step) deforms
// it, cords included, so the energy balance is tested with the added mass in the inertia.
#include <cmath>

#include "input/json_tree.hpp"

namespace grip::test {

struct MembraneBox {
  int nx = 8, ny = 4, nz = 1;
  double h = 0.005;     ///< cell size, m (all three directions)
  double rho = 1000.0;  ///< rubber density, kg/m^3
  double k = 5.0e7;     ///< cord stiffness EA/s, N/m
  double mu = 3.0;      ///< membrane mass per area, kg/m^2
  double v = 1.0;       ///< initial velocity along z, m/s
  double p = 2.0e5;     ///< pressure on xmax, Pa
  double safety = 0.9;  ///< time.dt_safety
  double end_steps_of_T =
      400.0;  ///< time.end in steps of 4 us (the balance is judged from step 100)

  double area() const { return nx * ny * h * h; }
  double mass() const { return rho * area() * nz * h + mu * area(); }
  /// the cords' Gershgorin step (before dt_safety)
  double dt_cords() const { return h * std::sqrt((rho * h / 2 + mu) / k); }
  /// the mass mass scaling adds for the step T (before dt_safety) when T > dt_cords
  double added_mass(double T) const { return area() * (k * T * T / (h * h) - rho * h / 2 - mu); }
};

/// target: time.mass_scaling_dt (0: the key is left out of the scene)
inline Json membrane_box_scene(const MembraneBox& b, double target) {
  Json s;
  s["title"] = "box with cords on its top";
  s["mesh"] = {{"generator", "box"},
               {"size", {b.nx * b.h, b.ny * b.h, b.nz * b.h}},
               {"cells", {b.nx, b.ny, b.nz}}};
  s["material"] = {
      {"model", "neo_hookean"}, {"density", b.rho}, {"C10", 0.5e6}, {"bulk_modulus", 50.0e6}};
  s["membranes"]["cords"] = {
      {"surface", "top"},
      {"mass_per_area", b.mu},
      {"direction", {1.0, 0.0, 0.0}},
      {"layers", {{"x", {{"stiffness", b.k}, {"angle", 0.0}, {"compression_factor", 0.5}}}}}};
  s["initial_velocity"] = {{"type", "rotation"}, {"velocity", {0.0, 0.0, b.v}}};
  s["loads"]["push"] = {{"surface", "xmax"},
                        {"type", "pressure"},
                        {"value", b.p},
                        {"amplitude", {{"type", "smooth_step"}, {"start", 0.0}, {"end", 1.0e-4}}}};
  s["time"] = {{"end", b.end_steps_of_T * 4.0e-6}, {"dt_safety", b.safety}};
  if (target > 0) s["time"]["mass_scaling_dt"] = target;
  s["output"] = {{"history_interval", 1.0e-5}};
  return s;
}

}  // namespace grip::test
