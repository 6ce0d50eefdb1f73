#pragma once
// Rigid bodies with a spin (scene.rigid_bodies): a node set (a tire's bead on its rim) moves as
// one body that translates and turns about one axis of fixed direction through its centre;
// and the initial velocity of a rigid motion of every node (scene.initial_velocity), so that a
// rolling run needs no spin-up. Theory: docs/theory.md, "Rigid bodies with a spin".
#include <array>
#include <memory>
#include <vector>

#include "app/step_objects.hpp"
#include "common/amplitude.hpp"
#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"

namespace grip {

/// A node set moving as one rigid body: centre c(t) = c0 + u_c(t), spin angle theta(t) about the
/// unit axis a through c. Node i sits at x_i = c + R(theta) (X_i - c0), R the rotation about a
/// (Rodrigues). Each step the body's velocity V(n+1/2) and spin rate w(n+1/2) are updated, from
/// its equations of motion (free components) or from their prescription, and every node gets
/// the velocity that takes it exactly to its place at t(n+1): v_i = (x_i(n+1) - x_i(n)) / dt,
/// so that the body does not drift outward as a linearised rotation would.
///
///   translation (free components): M (V(n+1/2) - V(n-1/2)) / dt_avg = sum_i f_i + F amp(t)
///                                  - c (V(n+1/2) + V(n-1/2)) / 2   (c: `damping`)
///   spin (free):        I (w(n+1/2) - w(n-1/2)) / dt_avg = a . sum_i (x_i - c) x f_i + T amp_s(t)
///   spin (prescribed):  w(n+1/2) = w0 amp_s(t + dt/2)
///
/// M = the nodes' mass + `mass`; I = sum_i m_i |a x (X_i - c0)|^2 + `inertia`. The centre is
/// the nodes' centre of mass unless given; a body with free translations must turn about its
/// centre of mass (then the spin adds no net force to the translation's equation).
/// The reaction is what holds the body and drives it: R = sum_i (m_i (v_i(n+1/2) - v_i(n-1/2)) /
/// dt_avg - f_i) + M_added dV/dt, and its moment about c: sum_i (x_i - c) x (...) + I_added dw/dt
/// a; their power is external work.
class RigidBody : public Constraint {
 public:
  struct Spec {
    std::string name;
    std::vector<int> nodes;  ///< owned local nodes
    double axis[3] = {0, 1, 0};
    bool has_center = false;
    double center[3] = {0, 0, 0};
    double force[3] = {0, 0, 0};
    bool fixed[3] = {false, false, false};
    double added_mass = 0;
    double damping = 0;   ///< N s/m, a damper on the free translations
    Amplitude amplitude;  ///< of the force
    bool free_spin = false;
    double angular_velocity = 0;  ///< prescribed spin rate (times spin_amplitude)
    double inertia = 0;           ///< added rotational inertia about the axis
    double torque = 0;            ///< applied torque about the axis (free spin)
    Amplitude spin_amplitude;
  };
  RigidBody(Spec spec, const double* x0);
  /// mass, centre, inertia from the assembled nodal mass (collective); the body's V and w at
  /// the start from its nodes' initial velocities (their mass-weighted projection)
  void setup(const NodalFields& nf, NodeExchange& ex) override;
  void impose(const StepTimes& st, NodalFields& nf, NodeExchange& ex, bool root,
              PowerPair& power) override;
  void advance(double dt) override;
  void columns(std::vector<std::string>& names) const override;
  void values(NodeExchange& ex, std::vector<double>& row) const override;
  void add_kinetic_energy(double w_prev, double& KE) const override;
  void save(std::vector<double>& buf) const override;
  void load(const std::vector<double>& buf, size_t& pos) override;

  double mass() const { return mass_; }
  double inertia() const { return inertia_; }

 private:
  /// x_i at the body state (u_c, theta): c0 + u_c + R(theta) r0_i, given cos and sin of theta
  void place(int k, const double uc[3], double cos_theta, double sin_theta, double x[3]) const;

  Spec s_;
  const double* x0_;        ///< reference coordinates of the local nodes, [n][3]
  std::vector<double> r0_;  ///< X_i - c0 of its nodes, [k][3]
  double c0_[3] = {0, 0, 0};
  double mass_ = 0, inertia_ = 0;
  double V_[3] = {0, 0, 0}, V_prev_[3] = {0, 0, 0}, uc_[3] = {0, 0, 0};
  double w_ = 0, w_prev_ = 0, theta_ = 0;
  double reaction_[3] = {0, 0, 0}, moment_[3] = {0, 0, 0};   ///< this rank's share
  double added_reaction_[3] = {0, 0, 0}, added_moment_ = 0;  ///< of the added mass, inertia
};

/// Builds scene.rigid_bodies. A body's nodes may be in no other body and in no constraint
/// (check_node_overlaps, before it).
std::vector<std::unique_ptr<Constraint>> build_rigid_bodies(const Json& bodies, const Mesh& mesh,
                                                            const LocalMesh& lm);

/// One line per body of scene.rigid_bodies whose prescribed spin at t = 0 differs by more than
/// 1 % from the spin scene.initial_velocity gives its nodes (an amplitude that starts at 0
/// under a rolling start, say): the spin would jump in the first step.
std::vector<std::string> spin_start_warnings(const Json& bodies, const Json& iv);

/// scene.initial_velocity: v = velocity + angular_velocity axis x (x0 - point) on every local
/// node (type rotation); nothing for type none.
/// `default_point`: the axis point where scene.initial_velocity.point is not given (the
/// tire's centre with generator tire, else the origin).
void apply_initial_velocity(const Json& iv, const LocalMesh& lm, double* v,
                            const std::array<double, 3>& default_point);

}  // namespace grip
