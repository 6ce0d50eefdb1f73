#pragma once
// MembraneBlock: quad membrane elements carrying rebar layers (the cord layers of a tire: steel
// belts, a body ply), on a surface of the hex mesh and sharing its nodes. Each layer is a sheet
// of parallel cords with a stiffness per unit width EA/s (N/m) at an angle to a reference
// direction, a compression factor (cords buckle: they carry little in compression); the
// membrane adds a mass per area. The rubber around the cords is the hex mesh's: a membrane has
// no in-plane stiffness of its own but its cords'.
//
// Kinematics: total Lagrangian. At each of the 2 x 2 Gauss points of the reference quad, a
// layer's cord direction A (unit, in the tangent plane) is carried to t = F A = sum_a x_a D_a,
// D_a = dN_a/dS the derivative of the shape function along A. Green strain of the cords
// E = (t.t - 1)/2, second Piola-Kirchhoff force per reference width S = k E (k c_f when E < 0),
// stored energy k E^2 / 2 per reference area. Internal force f_a = sum_gp w dA S D_a t, the exact
// gradient of the stored energy (objective: E depends on the stretch only).
//
// Stable step: 2 / omega_max of the assembled cords, omega_max^2 <= max over the nodal degrees of
// freedom of (sum_j |K_ij|) / m_i (Gershgorin on M^-1 K, K at the reference state, m the
// assembled nodal mass: rubber and membrane): exact for the shortest wave of a uniform cord
// chain, conservative otherwise. The rows are summed over the quads (and ranks) first.
#include <array>
#include <vector>

namespace grip {

struct RebarLayer {
  double stiffness = 0;           ///< EA/s, N/m
  double angle_deg = 0;           ///< to the reference direction, in the tangent plane
  double compression_factor = 1;  ///< k in compression = compression_factor * k
};

struct MembraneDirection {
  /// angle 0 is along `direction` projected onto the surface; with `circumferential`, along
  /// axis x (X - point) (the circumferential direction of a surface of revolution)
  bool circumferential = false;
  double direction[3] = {1, 0, 0};
  double axis[3] = {0, 1, 0};
  double point[3] = {0, 0, 0};
};

struct MembraneStepResult {
  double strain_energy = 0;  ///< J, only when energies were asked for
};

class MembraneBlock {
 public:
  /// quads: local node ids of each quad (counter-clockwise about the surface normal); x0:
  /// reference coordinates of the local nodes [n][3]. Throws std::invalid_argument with a
  /// message when a quad is degenerate or the direction is normal to the surface.
  MembraneBlock(std::vector<std::array<int, 4>> quads, const double* x0,
                const std::vector<RebarLayer>& layers, const MembraneDirection& dir,
                double mass_per_area);

  int num_quads() const { return static_cast<int>(quads_.size()); }
  /// total reference area of the quads (m^2)
  double area() const { return area_; }
  /// Adds the row-sum lumped mass (mass per area times integral of N_a dA) to mass[node].
  void add_lumped_mass(double* mass) const;
  /// Adds, per local node and component, the absolute row sums sum_j |K_ij| of the quads'
  /// reference stiffness into rows[3 node + i] (for the stable step, see above).
  void add_stiffness_row_sums(double* rows) const;
  /// f -= f_int(u) (f is the residual force, f_ext - f_int); energies: the stored energy.
  MembraneStepResult add_forces(const double* x0, const double* u, double* f, bool energies) const;

 private:
  std::vector<std::array<int, 4>> quads_;
  int num_layers_ = 0;
  std::vector<double> k_, cf_;  ///< [layer] stiffness, compression factor
  /// [quad][gp][layer][5]: w dA, then D_a (a = 0..3)
  std::vector<double> gp_;
  std::vector<double> dir_;           ///< [quad][gp][layer][3] reference cord direction A
  std::vector<double> mass_weights_;  ///< [quad][4] integral of N_a dA
  double mass_per_area_ = 0, area_ = 0;
};

}  // namespace grip
