#pragma once
// ElementBlock: one material, one hex8 formulation, and the per-element reference data of its
// elements. Chosen once per block; the element loop is a template over the material, so there
// is no virtual call or branch on the model per element.
//
// Contract of internal_forces (central difference): in are the nodal displacement
// u(n) and velocity v(n-1/2) on the rank's local (owned + ghost) nodes; out is the internal
// force f_int(n) added into f (same node indexing), plus the block's stable step at t(n), the
// bulk-viscosity dissipation rate and, when asked, the strain and hourglass energies.
#include <array>
#include <vector>

#include "physics/materials.hpp"

namespace grip {

/// Reduced: 1 point + Flanagan-Belytschko stiffness hourglass control (user coefficient);
/// AssumedStrain: 1 point + co-rotational assumed-strain stabilisation from the material's
/// current moduli (docs/theory.md section 3); OnePointFbar: the same with the hourglass energy
/// of the mean-dilatation element (F-bar's stiffness on parallelepipeds); Full: 2x2x2 Gauss;
/// Fbar: 2x2x2 with F-bar.
enum class Formulation { Reduced, Full, Fbar, AssumedStrain, OnePointFbar };

struct ElementParams {
  Formulation formulation = Formulation::Reduced;
  double density = 1100.0;
  double hourglass_stiffness = 0.03;  ///< Flanagan-Belytschko stiffness coefficient
  double bv_linear = 0.06;            ///< bulk viscosity b1
  double bv_quadratic = 1.2;          ///< bulk viscosity b2
};

struct ElementStepResult {
  double dt_min = 1e300;          ///< stable step of the block (before the safety factor)
  double viscous_power = 0.0;     ///< bulk-viscosity dissipation rate, W
  double strain_energy = 0.0;     ///< J, only when energies were asked for
  double hourglass_energy = 0.0;  ///< J, only when energies were asked for
  /// J dissipated by the Prony branches over the step that ended at this call (viscoelastic)
  double viscoelastic_dissipation = 0.0;
  int inverted = -1;  ///< first local element with J <= 0, or -1
  double inverted_J = 0.0;
  int dt_element = -1;  ///< element that sets dt_min
};

class ElementBlock {
 public:
  /// conn: local node ids of each element; x0: reference coordinates of the local nodes [n][3].
  /// prony: the viscoelastic relaxation of a hyperelastic material (n = 0: elastic, no state).
  ElementBlock(std::vector<std::array<int, 8>> conn, const double* x0, Material material,
               ElementParams params, Prony prony = {});

  int num_elements() const { return static_cast<int>(conn_.size()); }
  const std::vector<std::array<int, 8>>& connectivity() const { return conn_; }
  const Material& material() const { return material_; }
  const ElementParams& params() const { return params_; }

  /// Adds the row-sum lumped mass rho * integral(N_a dV) of every element to mass[node].
  void add_lumped_mass(double* mass) const;
  /// Frees what only the set-up needs (the mass weights): add_lumped_mass no longer works.
  void release_setup_data();

  /// f += f_int(u); see the contract at the top of this file. Elastic blocks only (a
  /// viscoelastic block throws std::logic_error: its stress needs the step).
  ElementStepResult internal_forces(const double* u, const double* v, double* f,
                                    bool energies) const;
  /// The same, and a viscoelastic block advances its branches over dt = t(n) - t(n-1), the time
  /// since the previous call (0 at the first).
  ElementStepResult internal_forces(const double* u, const double* v, double* f, bool energies,
                                    double dt);

  const Prony& prony() const { return prony_; }
  bool viscoelastic() const { return prony_.n > 0; }
  /// Integration points with a viscoelastic state per element (1 for the 1-point formulations,
  /// 8 for full and fbar), and the state: [element][point][prony().stride()], empty if elastic.
  int state_points() const;
  const std::vector<double>& viscoelastic_state() const { return ve_state_; }
  std::vector<double>& viscoelastic_state() { return ve_state_; }

  /// Per element: Cauchy stress (xx yy zz xy yz xz, mean over integration points) and strain
  /// energy density per reference volume (J/m^3), for the field output.
  void element_fields(const double* u, double* stress6, double* energy_density) const;

  /// Stable step of every element at the reference state (no bulk viscosity), for mass scaling.
  std::vector<double> reference_stable_steps() const;

  /// Multiplies the density of element e by factor[e] (fixed mass scaling, before the mass is
  /// assembled). Returns the added mass.
  double scale_density(const std::vector<double>& factor);

  /// Dilatational wave modulus K + 4/3 G at the reference state (rho c_d^2), for the penalty
  /// stiffness estimate of contact.
  double wave_modulus() const;

  /// Reference volume of every element.
  const std::vector<double>& volumes() const { return V0_; }

  /// Element e's centre x = mean of its nodes' x0 + u, and the volume ratio J of its centre
  /// Jacobian sum_a x_a xi_a^T / 8 against the reference one (for diagnostics, not the loops).
  void centre(int e, const double* x0, const double* u, double x[3], double* J) const;

  /// The per-element scalar loop of `reduced` and `assumed_strain` instead of the batched one
  /// (default: batched). The same results to round-off; the scalar loop is the reference of the
  /// batched loop's tests and the loop of materials with internal state.
  void use_scalar_loop(bool on) { scalar_loop_ = on; }
  /// Elements per batch of the batched loops (the SIMD width in doubles of the build's target).
  static int batch_width();

 private:
  template <int kStab, class Mat>
  ElementStepResult reduced_forces(const Mat& m, const double* u, const double* v, double* f,
                                   bool energies) const;
  template <int kStab, class Mat>
  ElementStepResult reduced_forces_batched(const Mat& m, const double* u, const double* v,
                                           double* f, bool energies) const;
  template <class Mat>
  ElementStepResult full_forces(const Mat& m, const double* u, const double* v, double* f,
                                bool energies, bool fbar) const;

  std::vector<std::array<int, 8>> conn_;
  Material material_;
  ElementParams params_;
  Prony prony_;
  std::vector<double> ve_state_;   ///< [e][point][prony_.stride()], viscoelastic only
  double G0_;                      ///< small-strain shear modulus (hourglass stiffness)
  double lam_mu_ = 0, nubar_ = 0;  ///< assumed_strain: lambda / mu and nu / (1 - nu), small strain
  bool scalar_loop_ = false;
  // B0_, frame_ and Mc_ are stored in batches of W = batch_width() elements,
  // component-major within a batch: [e][k] is at [e / W][k][e % W], padded to whole batches
  // with copies of the last element, so that a batch's lanes load as one vector.
  std::vector<double> rho_;           ///< [e] density (mass scaling may raise it)
  std::vector<double> V0_;            ///< [e] reference volume
  std::vector<double> B0_;            ///< [e][8][3] volume-averaged shape-function gradients (FB)
  std::vector<double> X0_;            ///< [node][3] reference coordinates (one-point formulations)
  std::vector<double> kappa_;         ///< [e] hourglass stiffness (reduced only)
  std::vector<double> frame_;         ///< [e][12] element axes R0 (9), 1/a_k (3), assumed_strain
  std::vector<double> Mc_;            ///< [e][9] J0(centre)^-T, characteristic length (full, fbar)
  std::vector<double> mass_weights_;  ///< [e][8] integral of N_a over the reference element
  std::vector<double> gp_;  ///< [e][8][10] per Gauss point J0^-1 (9) and w det J0 (full/fbar)
};

}  // namespace grip
