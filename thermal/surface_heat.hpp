#pragma once
// SurfaceHeat: the surface heat equation on the slave nodes (docs/thermal.md).
//
// Contract. Unknowns per owned surface node n, per unit area (node-major, the column
// contiguous): the cell temperatures T_{n,j} (`columns`: `cells` graded cells, `layer`: one
// lumped layer) and the accumulated losses (convection; bulk for `layer`), all integrated by
// CVODE. In (piecewise constant between syncs, set with set_forcing): q_n, the heat flux into
// the body in W/m^2 (already multiplied by the partition beta), and the contact flag (nodes out
// of contact lose h_c (T_s - T_air) to air, nodes in contact h_road (T_s - T_road) to the road
// by contact conduction, on top of the partitioned flash heat). advance_to(t) integrates the
// interval
// [time(), t] with that forcing and stops exactly at t. Out: the surface temperature T_s of
// every owned node, and the energy per unit area (stored, input, losses) which, weighted by
// node_surface_area(), closes to CVODE's tolerance: input = stored - stored(0) + losses.
//
//   columns, cell j (depth z, dz_{j+1} = g dz_j, cell-centred finite volumes):
//     rho c dz_j dT_j/dt = F_{j-1/2} - F_{j+1/2} - k dz_j (L T_{.,j})_n
//     F_{-1/2} = q + h_c (T_air - T_s) (top), F_{j+1/2} = k (T_j - T_{j+1}) / ((dz_j +
//     dz_{j+1})/2), F_{N-1/2} = 0 (insulated bottom);
//   layer: rho c h dT/dt = q + h_c (T_air - T) - H (T - T0) - k h (L T)_n;
// L = the surface FE Laplacian divided by the lumped nodal area (surface_laplacian.hpp),
// applied to every cell layer with conductance k dz_j. The simplest model lets only the top
// cells exchange heat; coupling every layer is a deliberate extension: the lateral conductance
// of a column then does not depend on the grading, and dT_j/dt has the lateral term
// -kappa L T_j on every layer (kappa = k / (rho c)), the 3-D heat equation's in-plane part.
//
// The surface temperature T_s is the value at z = 0 of the quadratic that has the cell means
// of the top two cells and the slope -F_{-1/2}/k there (second-order accurate; with one cell:
// T_s = T_0 + F_{-1/2} dz_0 / (2k)). With convection T_s and F_{-1/2} are solved together
// (both are linear in T).
//
// MPI. On one rank the vector is N_Vector_Serial and the linear solver the one asked for. On
// more ranks (or with ghost nodes) the vector is N_Vector_Parallel over the owned unknowns and
// the solver is spgmr with the column block-Jacobi preconditioner when klu or band was asked
// for (they need serial vectors); `columns` (the Newton correction from the column blocks
// alone, solved directly: cvode_integrator.hpp) runs on any number of ranks. stats().solver
// tells which one ran. The lateral term
// needs ghost temperatures: `ghost_update(values, ncomp)` is called once per right-hand side
// (and Jacobian-vector product) with the node-major array of all local nodes, owned part
// filled; it must fill the ghost part from the owners. On more than one rank it is called on
// every rank that was given one, also where there are no ghosts, so it may be collective.
#include <mpi.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "thermal/cvode_integrator.hpp"
#include "thermal/surface_laplacian.hpp"

namespace grip::thermal {

struct ThermalSettings {
  std::string model = "columns";  ///< columns | layer
  double k = 0.25;                ///< conductivity, W/m/K
  double rho = 1100.0;            ///< density, kg/m^3
  double c = 1900.0;              ///< specific heat, J/kg/K
  double T0 = 293.15;             ///< initial (and layer bulk) temperature, K
  double T_air = 293.15;          ///< K
  double h_conv = 0.0;            ///< convection to air at nodes out of contact, W/m^2/K
  double T_road = 293.15;         ///< K
  double h_road = 0.0;            ///< contact conductance to the road at nodes in contact, W/m^2/K
  int cells = 20;                 ///< columns: cells per column
  double depth = 0.002;           ///< columns: depth D, m
  double grading = 1.2;           ///< columns: dz_{j+1} / dz_j >= 1 (finest at the surface)
  double layer_thickness = 1e-4;  ///< layer: h, m
  double bulk_conductance = 2500.0;  ///< layer: H, W/m^2/K
  double rtol = 1e-6;
  double atol = 1e-8;                 ///< K (and J/m^2 for the loss accumulators)
  std::string linear_solver = "klu";  ///< klu | band | spgmr
  /// CVodeReInit at every set_forcing that changes the forcing (docs/thermal.md: continuing
  /// with the old history through a jump of the right-hand side costs error-test failures,
  /// and fails at tight tolerances).
  bool reinit_on_forcing_change = true;
  /// klu/band: put the lateral couplings between nodes into the Newton matrix (exact Newton).
  /// Off (default), the matrix is the column-block part of the Jacobian, the same blocks the
  /// spgmr preconditioner uses: a modified Newton iteration whose contraction factor is the
  /// neglected gamma kappa |L_nm| (about gamma kappa / dx^2 < 1e-3 for CVODE steps below
  /// 1e-4 s on 0.1 mm faces), at O(n) factorisation cost instead of the fill-in of a 3-D grid
  /// (docs/thermal.md measures both).
  bool lateral_jacobian = false;
};

/// The slave surface as the thermal model sees it: local nodes (owned first, then ghosts),
/// their reference coordinates, and the quads (4 local nodes each) touching owned nodes.
struct SurfaceTopology {
  int n_local = 0, n_owned = 0;
  std::vector<double> x;   ///< 3 per local node, m
  std::vector<int> quads;  ///< 4 per quad
};

using GhostUpdate = std::function<void(double* node_values_with_ghosts, int components_per_node)>;

/// Energy per rank, weighted by the lumped nodal areas (J); sum over ranks for the totals.
struct ThermalEnergy {
  double stored = 0;          ///< sum A_n E_n, E_n = sum_j rho c dz_j (T_j - T0)
  double stored_initial = 0;  ///< the same at the last set_temperature (0 from T0)
  // input and losses accumulate from construction or the last set_temperature
  double input = 0;       ///< sum A_n int q_n dt
  double convection = 0;  ///< sum A_n int h (T_s - T_amb) dt: to air, and to the road (h_road)
  double bulk = 0;        ///< layer: sum A_n int H (T - T0) dt
  /// input - (stored - stored_initial) - convection - bulk
  double residual() const { return input - (stored - stored_initial) - convection - bulk; }
};

/// The cell sizes of a column of `cells` cells over `depth`, each `grading` times the one above
/// it (finest at the surface): dz_0 = D (g - 1) / (g^N - 1), D / N for g = 1.
std::vector<double> column_cell_sizes(double depth, int cells, double grading);

class SurfaceHeat : public OdeSystem {
 public:
  SurfaceHeat(const ThermalSettings& settings, const SurfaceTopology& surface,
              MPI_Comm comm = MPI_COMM_WORLD, GhostUpdate ghost_update = {});
  ~SurfaceHeat() override;
  SurfaceHeat(const SurfaceHeat&) = delete;
  SurfaceHeat& operator=(const SurfaceHeat&) = delete;

  /// q_into_body: n_owned fluxes, W/m^2; in_contact: n_owned flags (nullptr: none in
  /// contact). Holds until the next call. Collective (as are advance_to, set_temperature,
  /// stats): call it on every rank of the communicator.
  void set_forcing(const double* q_into_body, const unsigned char* in_contact);
  /// Sets the area each owned node's column stands for (m^2, n_owned values, > 0): the weight
  /// of its heat in energy() and the capacity of its row in the lateral conduction (L = K / A).
  /// The default is the lumped area of the surface (node_surface_area() at construction). The
  /// totals stay continuous: what a column holds, took in and lost so far keeps the old weight
  /// (banked), and only what follows is weighted by the new area. Takes effect with the next
  /// set_forcing (which restarts CVODE when an area changed on any rank).
  void set_node_area(const double* area);
  /// Integrates to exactly t >= time() (stop time t).
  void advance_to(double t);
  /// Sets every cell of node n to T_node[n] (n_owned values) and restarts CVODE at time();
  /// the energy bookkeeping starts again: stored_initial = the new stored heat, accumulated
  /// input and losses zero.
  void set_temperature(const double* T_node);

  /// Checkpoint, node by node so that it does not depend on the partition: per owned node n,
  /// node_state_size() values (the node's cells, q, h, T_a, accumulated input, initial heat and
  /// column area); besides them the time and the five energy banks (this rank's share).
  /// load_node_state sets one node; finish_load then restores time and banks and restarts
  /// CVODE from that state, as it does at every change of forcing.
  int node_state_size() const { return nc_ + 6; }
  void save_node_state(int n, double* out) const;
  void load_node_state(int n, const double* in);
  std::array<double, 5> banks() const;
  void finish_load(double t, const std::array<double, 5>& banks);

  double time() const { return cvode_->time(); }
  int num_owned() const { return n_owned_; }
  const double* surface_temperature() const { return Ts_.data(); }  ///< n_owned, K
  /// the area each column stands for (set_node_area; initially the lumped area), n_owned, m^2
  const double* node_surface_area() const { return L_.area.data(); }
  /// the lumped nodal area of the surface in its reference configuration, n_owned, m^2
  const double* lumped_area() const { return A_lumped_.data(); }
  /// cell mean temperature of node n, cell j (0 at the surface), K
  double cell_temperature(int n, int j) const;
  int cells() const { return nT_; }
  const std::vector<double>& cell_sizes() const { return dz_; }  ///< dz_j, m
  // energy per unit area of node n, J/m^2
  double stored_heat(int n) const;
  double heat_input(int n) const { return input_[n]; }
  double convection_loss(int n) const;
  double bulk_loss(int n) const;
  ThermalEnergy energy() const;  ///< this rank's area-weighted totals
  CvodeStats stats() const { return cvode_->stats(); }
  LinearSolver linear_solver() const { return solver_; }  ///< effective solver
  /// band: the half bandwidth of the Jacobian (unknowns), after the RCM node order
  int bandwidth() const { return cvode_->bandwidth_upper(); }

  // The OdeSystem that CVODE calls, on this rank's unknowns (node-major, num_unknowns()):
  // public so that the tests can check the Jacobian and the preconditioner directly.
  int64_t num_unknowns() const { return cvode_->size(); }
  const CsrPattern& jacobian_pattern() const { return pattern_; }  ///< klu and band only
  void rhs(double t, const double* y, double* ydot) override;
  void jacobian_values(double t, const double* y, double* values) override;
  void jacobian_times(const double* v, double* Jv) override;
  void preconditioner_setup(double gamma) override;
  void preconditioner_solve(const double* r, double* z) override;

 private:
  template <bool Affine>
  void apply(const double* y, double* ydot);
  template <class Emit>
  void for_each_jacobian_entry(Emit&& emit) const;
  const double* with_ghosts(const double* y);
  void update_surface_temperature();

  ThermalSettings s_;
  bool layer_ = false;
  LinearSolver solver_ = LinearSolver::klu;
  MPI_Comm comm_;
  GhostUpdate ghost_update_;
  int ranks_ = 1;
  int n_owned_ = 0, n_local_ = 0;
  int nT_ = 0;     ///< temperature unknowns per node
  int nloss_ = 0;  ///< loss accumulators per node (1 columns, 2 layer)
  int nc_ = 0;     ///< unknowns per node = nT_ + nloss_
  double kappa_ = 0, H_ = 0;
  SurfaceLaplacian L_;
  std::vector<int> pos_;               ///< node -> position in the unknown vector (RCM for band)
  std::vector<double> dz_, cinv_, G_;  ///< dz_j; 1/(rho c dz_j); face conductances k/d_{j+1/2}
  double s0_ = 1, s1_ = 0, sq_ = 0;    ///< T_s = s0 T_0 + s1 T_1 + sq F_{-1/2}
  std::vector<double> q_, h_, Ta_;     ///< forcing per node: flux, exchange coefficient, ambient T
  std::vector<double> input_, E_initial_, Ts_;
  std::vector<double> A_lumped_;  ///< the surface's lumped nodal areas
  std::vector<double> K_;         ///< K_nm of the lateral rows (L_.value = K_ / L_.area)
  /// banked parts of the totals (J): (A_old - A_new) x the per-area value at each area change
  std::vector<double> load_y_;  ///< the unknowns staged by load_node_state
  double bank_stored_ = 0, bank_initial_ = 0, bank_input_ = 0, bank_conv_ = 0, bank_bulk_ = 0;
  bool area_changed_ = false;         ///< set_node_area changed an area since the last set_forcing
  bool exchange_ = false;             ///< call ghost_update_ at every evaluation
  std::vector<double> scratch_;       ///< node values with ghosts
  std::vector<double> cp_, inv_den_;  ///< Thomas factors of the column blocks
  std::vector<double> loss_l_;        ///< -gamma dloss/dT of the column blocks (3/node)
  double gamma_ = 0;
  CsrPattern pattern_;
  std::vector<int64_t> slot_;  ///< CSR position of each emitted Jacobian entry
  std::unique_ptr<CvodeIntegrator> cvode_;
};

}  // namespace grip::thermal
