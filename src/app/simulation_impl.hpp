#pragma once
// The Simulation of one scene: its assembly, the explicit loop and the checkpoint (the class
// behind run_scene and check_scene; simulation.cpp has the step order, checkpoint.cpp the
// checkpoint). Internal to src/app.
#include <mpi.h>
#include <unistd.h>

#include <Teuchos_Time.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "app/constraints.hpp"
#include "app/contact_setup.hpp"
#include "app/energy_ledger.hpp"
#include "app/exact_times.hpp"
#include "app/frame_output.hpp"
#include "app/loads.hpp"
#include "app/membranes.hpp"
#include "app/parts.hpp"
#include "app/probes.hpp"
#include "app/rigid_body.hpp"
#include "app/simulation.hpp"
#include "app/step_objects.hpp"
#include "app/stop_signal.hpp"
#include "app/thermal_coupling.hpp"
#include "app/watchdogs.hpp"
#include "common/error.hpp"
#include "contact/contact_pair.hpp"
#include "fmt/format.h"
#include "input/schema.hpp"
#include "mesh/mesh.hpp"
#include "output/checkpoint_file.hpp"
#include "output/fields_writer.hpp"
#include "output/history.hpp"
#include "output/run_log.hpp"
#include "output/summary.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"
#include "physics/element_block.hpp"

namespace grip {

/// From this step on the energy error counts (max_energy_error, the watchdog): over the first
/// steps of a ramp the trapezoidal work has few points and the ratio is large while the
/// absolute error is tiny (block_compress: 0.28 at step 3 for 1e-13 J, 2e-3 at step 30).
constexpr int kEnergyCheckStart = 100;
/// the energy watchdog stops a run whose error is over its limit at this many judged history
/// rows in a row (or at the last row)
constexpr int kEnergyRowsOver = 3;
// and only once the largest of KE, IE and |external work| is above energy_floor_ = 1e-13 sum_e
// V_e (K + 4/3 G)_e, the strain energy of a strain of about 5e-7: below it the strain energy
// (a difference of O(1) invariants) and the balance are round-off (a slow ramp of a stiff body
// can take thousands of steps to get there).

// The state of the loop that carries from one step to the next besides the nodal fields and
// the objects' own state: what a checkpoint holds, by name.
struct LoopState {
  double t = 0;
  int step = 0;
  double dt_prev = 0;
  double next_hist = 0, next_field = 0, next_sync = 0;
  double dt_min = 1e300, dt_max = 0;
  bool warned_dt = false;
  int energy_rows_over =
      0;  ///< consecutive judged history rows with the energy error over its limit
};

class Simulation {
 public:
  Simulation(const Json& scene, const RunOptions& opt)
      : scene_(scene), opt_(opt), watch_(scene.at("watchdog")) {
    out_dir_ = opt.output_dir.empty() ? scene.at("output").at("directory").get<std::string>()
                                      : opt.output_dir;
  }

  RunResult run();
  /// assembly and the checks of a run before its first step
  RunResult check();
  const RunResult& result() const { return res_; }
  bool is_root() const { return !ex_ || ex_->rank() == 0; }
  const std::string& output_dir() const { return out_dir_; }
  /// The closing line of grip.log: status, steps, time reached, wall time, message.
  void close_log(const std::string& status, const std::string& message);

 private:
  // setup
  double start_run(bool restart);
  void assemble();
  void assemble_mass();
  void history_columns();
  void contact_warnings();
  void clamp_warnings();
  void scene_warnings();
  void open_outputs(double t_ckpt);
  // the step
  void compute_forces(bool energies);
  double stable_step(double* inverted);
  /// global id of the element with the smallest stable step, and that step (collective)
  long long smallest_step_element(double* best);
  /// that element with its centre and J, for the time-step watchdog (collective)
  Watchdogs::StepSetter step_setter();
  void thermal_sync();
  void update_velocities(const StepTimes& st, PowerPair& external, PowerPair& viscous,
                         double& check);
  /// the contact watchdogs; cmax: max pressure, max penetration; the step's clamped friction
  /// lookups over all ranks
  void check_contact(const double cmax[2], double wlf_clamps, double table_clamps);
  void record_history(const StepTimes& st, const EnergyLedger::AtStep& w, const double* sums,
                      const double* cmax, bool last);
  /// output.probes, output.fields, output.exact_times (before the first step)
  void setup_output_choices();
  /// the row of record_history and the probes' values into history.csv, probes.csv and the
  /// result: as they are, or at the multiples of the interval (exact_times); last: the row of
  /// the last step (time.end or a stop), written at its own time too
  void emit_history(std::vector<double>& row, double w_prev, bool last);
  /// the probes' means of one history row (values: [probe node][Probes::kValues]) into res_
  void keep_probe_means(const double* values);
  void progress(bool last, double t_end, double dt_next);
  void warn(const std::string& text);
  void advance_positions(double dt);
  // checkpoints
  std::string checkpoint_path(const std::string& dir) const;
  /// what a checkpoint must match to be restarted by this scene: counts and object names
  std::map<std::string, std::string> fingerprint() const;
  void write_checkpoint();
  double read_checkpoint();
  void fail(const std::string& what);
  void finish_result();
  void rank_timers();
  std::vector<ContactPair*> contact_pointers() const {
    std::vector<ContactPair*> v;
    for (const auto& p : pairs_) v.push_back(p.pair.get());
    return v;
  }

  Json scene_;
  RunOptions opt_;
  std::string out_dir_;
  Watchdogs watch_;
  Mesh mesh_;
  LocalMesh lm_;
  std::unique_ptr<NodeExchange> ex_;
  std::unique_ptr<ElementParts> block_;
  std::unique_ptr<Membranes> membranes_;  ///< cord layers; null without scene.membranes
  double dt_membrane_ = 1e300;            ///< their stable step (all ranks), before the safety
  double membrane_energy_ = 0;            ///< their stored energy, this rank's share
  NodalFields nf_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::vector<std::unique_ptr<Load>> loads_;
  std::vector<double> f_ext_;  ///< the loads' forces (local nodes; assembled on the owners)
  double alpha_damp_ = 0;
  double added_mass_ = 0;
  // contact (built only when the scene has a contact block)
  // contact pairs (built only when the scene has a contact block); contact_ is the first
  struct NamedPair {
    std::string name;  ///< "" for the single-pair form
    std::unique_ptr<ContactPair> pair;
    ContactTotals tot;
    bool touched = false;  ///< a slave node of this rank carried a normal force in this run
    std::string master;    ///< the rigid surface's name
  };
  std::vector<NamedPair> pairs_;
  ContactPair* contact_ = nullptr;
  bool named_pairs_ = false;
  ContactTotals ctot_;  ///< the step's totals over the pairs (this rank)
  std::vector<double> T_node_;
  double T0_ = 0;
  std::vector<std::array<int, 4>> slave_faces_global_;  ///< global node ids, for the thermal model
  // thermal (built only when scene.thermal.enabled)
  std::unique_ptr<ThermalCoupling> thermal_;
  double dt_reference_ = 0;  ///< stable step of the reference configuration (warnings)
  double energy_floor_ = 0;  ///< J: the balance is not judged below it (kEnergyCheckStart)
  double body_size_ = 0;     ///< largest extent of the mesh's bounding box (warnings)
  ElementStepResult elem_;
  LoopState ls_;
  double h_int_ = 0, f_int_ = 0;  ///< history and field intervals, s
  EnergyLedger ledger_;
  std::unique_ptr<FieldsWriter> fields_;
  std::unique_ptr<HistoryWriter> history_;
  std::unique_ptr<Probes> probes_;  ///< null without scene.output.probes
  std::unique_ptr<ProbeWriter> probe_file_;
  std::unique_ptr<ExactTimes> exact_;  ///< null unless scene.output.exact_times
  std::vector<ExactTimes::Row> exact_rows_;
  std::vector<double> exact_buf_;
  bool warned_exact_ = false;
  FieldSelection field_selection_;
  RunResult res_;
  RunLog log_;            ///< grip.log (rank 0, when writing files)
  int last_decile_ = -1;  ///< progress lines: the tenth of time.end of the last line
  std::chrono::steady_clock::time_point wall0_, last_progress_, last_line_;
  Teuchos::Time t_elements_{"elements"}, t_exchange_{"exchange"}, t_update_{"update"},
      t_output_{"output"}, t_contact_{"contact"}, t_thermal_{"thermal"}, t_steps_{"steps"};
};

}  // namespace grip
