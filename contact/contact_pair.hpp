#pragma once
// ContactPair: slave surfaces of the mesh against one rigid master surface.
//
// Contract of apply() at time t(n): in are the local positions x(n) = x0 + u(n), velocities
// v(n-1/2), the previous step dt(n-1/2) and the node temperatures; out are the contact forces
// (normal penalty + elastic-stick friction) added into f on the rank's owned nodes, the
// per-node state (N, A, p, mu, slip rate, frictional power, accumulated dissipation) and the
// totals of the step. The area that feeds mu (pcam or nodal) is computed every step; the other
// one only when fields are written (compute_other_area()).
//
// Faces live on the rank of their element; a node's area is the sum of its faces' shares,
// assembled over ranks by the caller-supplied `assemble` (Export ADD to the owners).
#include <array>
#include <functional>
#include <vector>

#include "contact/friction_law.hpp"
#include "contact/rigid_surface.hpp"

namespace grip {

struct ContactParams {
  double penalty_scale = 10.0;
  double damping = 0.0;  ///< fraction of critical
  bool pcam = true;      ///< area for the pressure: pcam or nodal
  double pcam_alpha = 20.0;
  /// PCAM contact share of a node: 1 at gap <= 0, falling smoothly to 0 at a gap of
  /// pcam_gap times the node's characteristic face length (docs/theory.md, "PCAM share")
  double pcam_gap = 0.25;
  double elastic_slip = 0.005;  ///< fraction of the characteristic face length
  /// stick damping: fraction of critical of the stick spring k_t = mu N / gamma, on the rate
  /// of the elastic slip (so it does not resist sliding at the cap)
  double stick_damping = 0.03;
  /// A_min as a fraction of the node's nodal area: below w(1/4) = 3e-7 of alpha = 20 it only
  /// acts where the projected area vanishes (a node whose faces are all normal to the road)
  double area_floor = 1e-6;
  /// PCAM: also floor the area at the node's penetrated projected area (the part of each of
  /// its quarter faces below the road, by linear interpolation of the gaps along the face's
  /// edges; docs/theory.md, "PCAM floor"), so that a node in contact whose faces are all
  /// partly lifted (an edge a rib rolls onto) keeps the area it really presses on
  bool pcam_penetrated_floor = false;
  FrictionLaw law;
};

/// Totals of one step over this rank's owned slave nodes (the caller sums over ranks).
struct ContactTotals {
  double normal_force = 0, friction_force[3] = {0, 0, 0};
  double contact_area = 0, max_pressure = 0;
  double frictional_power = 0;  ///< W, dissipated by slip in this step (per unit time)
  double damping_power = 0;     ///< W, normal contact damping
  double road_power = 0;        ///< W, work rate of the master's prescribed motion
  double contact_energy = 0;    ///< J, penalty + elastic-stick energy
  double nodes_in_contact = 0;
  double wlf_clamped = 0;         ///< evaluations with T at or below the WLF pole (clamped)
  double table_clamped = 0;       ///< evaluations outside the friction table's grid (clamped)
  double max_penetration = 0;     ///< largest penetration / characteristic face length
  int max_penetration_node = -1;  ///< local node of it
};

class ContactPair {
 public:
  using Assemble = std::function<void(double* local_node_values, int ncomp)>;

  /// faces: slave quads (local node ids, outward), face_element_modulus: M = K + 4/3 G of the
  /// face's element times A_f^2 / V_e (the element stiffness estimate of the face, N/m);
  /// mass: assembled lumped nodal mass over local nodes; num_owned: owned local nodes.
  ContactPair(std::vector<std::array<int, 4>> faces, std::vector<double> face_stiffness,
              const double* x0, const double* mass, int num_local, int num_owned,
              RigidSurface master, ContactParams params, const Assemble& assemble);

  ContactTotals apply(const double* x0, const double* u, const double* v, double dt_prev, double t,
                      const double* T_node, double* f, const Assemble& assemble);

  /// Stable step of the slave nodes' penalty springs combined with the element step:
  /// 1/dt^2 = 1/dt_e^2 + 1/dt_c^2, dt_c = 2 sqrt(m/k) (sqrt(1 + xi^2) - xi).
  double stable_step(double dt_elements) const;

  /// Computes the area method not used in the step (for the side-by-side fields).
  void compute_other_area(const double* x0, const double* u, const Assemble& assemble);

  // per slave node (index s), for output
  int num_slave() const { return static_cast<int>(node_.size()); }
  const std::vector<int>& slave_nodes() const { return node_; }
  const std::vector<double>& normal_force() const { return N_; }
  const std::vector<double>& pressure_pcam() const { return p_pcam_; }
  const std::vector<double>& pressure_nodal() const { return p_nodal_; }
  const std::vector<double>& area_pcam() const { return A_pcam_; }
  const std::vector<double>& area_nodal() const { return A_nodal_; }
  /// the area that gives the pressure in mu (pcam or nodal, as the scene chose)
  const std::vector<double>& area() const { return prm_.pcam ? A_pcam_ : A_nodal_; }
  const FrictionLaw& law() const { return prm_.law; }
  const std::vector<double>& mu() const { return mu_; }
  const std::vector<double>& slip_rate() const { return slip_rate_; }
  const std::vector<int>& status() const { return status_; }  ///< 0 open, 1 stick, 2 slip
  /// road-facing area of the node (m^2): the dissipation-weighted mean, over the steps in which
  /// it dissipated, of the projection on the master of its faces that look at the master
  /// (outward normal within 45-60 degrees of -n_m); the current value where it has not
  /// dissipated. On a flat block: its share of the bottom faces.
  /// sum_s energy_density(s) road_facing_area(s) = total dissipation.
  double road_facing_area(int s) const {
    return energy_[s] > 0 && rf_energy_[s] > 0 ? rf_energy_[s] / energy_[s] : A_rf_[s];
  }
  /// frictional energy density (J/m^2) per unit of road-facing area: E_s / road_facing_area(s)
  double energy_density(int s) const {
    const double A = road_facing_area(s);
    return A > 0 ? energy_[s] / A : 0.0;
  }
  const std::vector<double>& reference_area() const { return A0_; }
  /// accumulated frictional energy of the node, J (the nodes sum to the dissipation)
  const std::vector<double>& dissipated() const { return energy_; }
  /// sum over steps of the node's dissipation divided by its contact area of that step
  /// (the scene's area, pcam or nodal), J/m^2: the heat input per unit contact area before
  /// the partition beta; the thermal coupling takes its increments
  const std::vector<double>& dissipated_per_area() const { return energy_per_area_; }
  /// contact share c_s in [0, 1] of the last step (PCAM): 1 in contact, 0 beyond pcam_gap
  const std::vector<double>& contact_share() const { return share_; }
  bool owned(int s) const { return node_[s] < num_owned_; }
  /// The averaging window [start, end] (output.average_window): from the first step at or
  /// after start, accumulate() adds each step's contact pressure (the area that feeds mu) and
  /// slip rate times its share of the window, the road's travel under the node, and the
  /// node's frictional energy since the window began. Without a window nothing is kept.
  void set_window(double start, double end);
  bool has_window() const { return !win_.empty(); }
  /// the window's sums back to "not started" (a restart whose window starts after its
  /// checkpoint)
  void reset_window() { set_window(win_start_, win_end_); }
  /// one step at t(n) of length dt (called after apply() at t(n), at the last t(n) of the run
  /// with dt = 0); dt_prev, the step that ended at t(n): its dissipation counts when it began
  /// inside the window (the step that crosses the window's end, and the run's last step)
  void accumulate(double t, double dt_prev, double dt);
  /// window means at slave node s (0 before the window or without one): time mean of the
  /// contact pressure (Pa) and slip rate (m/s) over the part of the window run so far, and the
  /// frictional energy per unit road-facing area per metre of the road's travel (J/m^2/m), the
  /// road-facing area the dissipation-weighted mean over the window (fixed once it closes)
  double window_pressure(int s) const { return window_mean(s, 0); }
  double window_slip_rate(int s) const { return window_mean(s, 1); }
  double window_energy_per_metre(int s) const;
  /// the frictional energy of the node in the window so far, J (sums to the dissipation)
  double window_energy(int s) const { return win_.empty() ? 0.0 : win_[kWin * size_t(s) + 5]; }
  /// Checkpoint by node: the state that carries from one step to the next, kStateComponents
  /// values per local node (zero off the slave nodes): elastic slip (3), last tangential force
  /// (3), elastic-stick energy, dissipated energy, its road-facing and per-area sums, and the
  /// averaging window's sums (pressure, slip rate, time, travel, energy at its start and
  /// since, the road-facing sum at its start and since).
  static constexpr int kStateComponents = 18;
  void export_state(double* node_values) const;
  void import_state(const double* node_values);
  /// wall time spent in the nodal areas (nodal and, when used, PCAM) of the steps, s
  double area_seconds() const { return area_seconds_; }

 private:
  /// One pass over the slave faces: nodal area, road-facing (projected) area and, with
  /// pcam, the PCAM area, assembled over ranks in one exchange.
  void areas(const double* x0, const double* u, bool pcam, const Assemble& assemble);

  std::vector<std::array<int, 4>> faces_;  ///< slave indices s
  std::vector<int> node_;                  ///< s -> local node
  int num_local_, num_owned_;
  RigidSurface master_;
  ContactParams prm_;
  // per slave node
  std::vector<double> k_, m_, gamma_, len_, A0_, se_, energy_;  ///< len_: mean sqrt(A) of faces
  std::vector<double> ft_;     ///< [s][3] tangential force of the last step
  std::vector<double> stick_;  ///< elastic-stick energy (tangential work not dissipated)
  std::vector<double> gap_, nm_, vm_, N_, A_pcam_, A_nodal_, A_rf_, p_pcam_, p_nodal_, mu_,
      slip_rate_;
  std::vector<double> share_;            ///< PCAM contact share of each node
  std::vector<double> rf_energy_;        ///< sum of dissipation x road-facing area, J m^2
  std::vector<double> energy_per_area_;  ///< sum of dissipation / contact area, J/m^2
  /// averaging window: [s][8] = sum p dt, sum slip_rate dt, sum dt, sum |v_m| dt, the
  /// dissipated energy at the window's first step (-1 before it), the energy since then, the
  /// road-facing sum (dissipation x road-facing area) at the first step and since then
  static constexpr int kWin = 8;
  double win_start_ = 0, win_end_ = 0;
  std::vector<double> win_;
  double window_mean(int s, int k) const {
    if (win_.empty()) return 0.0;
    const double T = win_[kWin * size_t(s) + 2];
    return T > 0 ? win_[kWin * size_t(s) + k] / T : 0.0;
  }
  std::vector<int> status_;
  std::vector<char> in_contact_;
  std::vector<double> scratch_;  ///< [num_local] for the assembly of areas
  double area_seconds_ = 0;
};

}  // namespace grip
