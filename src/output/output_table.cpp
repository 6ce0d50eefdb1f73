// The output table (output_table.hpp): what every history column, field and summary.json key
// is, with its unit.
#include "output/output_table.hpp"

#include <regex>

#include "fmt/format.h"

namespace grip {

namespace {

const char* kH = "history.csv";
const char* kN = "fields.h5 (nodes)";
const char* kE = "fields.h5 (elements)";
const char* kS = "summary.json";
const char* kP = "probes.csv";

std::vector<OutputEntry> build() {
  std::vector<OutputEntry> t;
  auto base = [&](const char* n, const char* u, const char* d) {
    t.push_back({kH, n, u, d, true});
  };
  auto add = [&](const char* f, const char* n, const char* u, const char* d) {
    t.push_back({f, n, u, d, false});
  };
  // ---- history.csv: every run, in this order
  base("time", "s",
       "t(n), the time of the row: the first step at or past each multiple of "
       "output.history_interval, and the last step.");
  base("kinetic_energy", "J",
       "1/2 sum m v(n)^2 over the nodes, v(n) the mean of the half-step velocities, plus the "
       "kinetic energy of the added masses and inertias of rigid plates and bodies.");
  base("internal_energy", "J",
       "strain_energy + hourglass_energy of all elements (viscoelastic materials: with the "
       "energy stored in their Prony branches), plus the energy stored in the cords of the "
       "membranes.");
  base("external_work", "J",
       "Work done on the body since t = 0 by the loads, the reactions of the constraints "
       "(prescribed motions, rigid plates, rigid bodies) and the prescribed motion of the "
       "rigid surfaces through contact; trapezoidal in time over the half-step powers.");
  base("frictional_dissipation", "J",
       "Energy dissipated by slip at the contact nodes since t = 0, all pairs.");
  base("viscous_dissipation", "J",
       "Energy dissipated since t = 0 by bulk viscosity, mass-proportional damping, normal "
       "contact damping and the viscoelastic materials (viscoelastic_dissipation).");
  base("contact_energy", "J",
       "Energy stored in the contact penalty springs and the elastic-stick springs, all pairs; "
       "the stick springs' account keeps what slip did not dissipate, which can be negative and "
       "stays after lift-off (docs/theory.md, frictional energy of a node).");
  base("energy_error", "1",
       "|E(t) - E(0)| / S, S the largest of kinetic_energy, internal_energy, |external_work| "
       "and |contact_energy| over the rows so far, E = kinetic_energy + internal_energy + "
       "contact_energy + viscous_dissipation + frictional_dissipation - external_work (the "
       "balance of Belytschko, Liu and Moran, section 6.2.3).");
  base("normal_force", "N",
       "Sum of the nodal normal contact forces, all pairs (0 without contact).");
  base("friction_force_x", "N",
       "x component of the sum of the tangential contact forces, all pairs.");
  base("friction_force_y", "N", "y component of the sum of the tangential contact forces.");
  base("friction_force_z", "N", "z component of the sum of the tangential contact forces.");
  base("mu_eff", "1",
       "|friction force| / normal_force, the effective friction coefficient (0 when the normal "
       "force is 0).");
  base("contact_area", "m^2",
       "Sum of the contact areas of the slave nodes in contact, each with its pair's area "
       "method (contact.area: pcam or nodal).");
  base("max_contact_pressure", "Pa",
       "Largest nodal contact pressure of the row's step, normal force / contact area of the "
       "node with its pair's area method.");
  base("mean_contact_temperature", "K",
       "Contact-area weighted mean surface temperature over the slave nodes in contact. "
       "Without the thermal model (or with no node in contact) it is "
       "thermal.initial_temperature.");
  base("max_surface_temperature", "K",
       "Largest surface temperature over the slave surfaces; thermal.initial_temperature "
       "without the thermal model.");
  base("heat_into_body", "J",
       "Heat stored in the rubber by the thermal model since t = 0 (0 without it), as of the "
       "last thermal sync (every thermal.coupling_interval): between syncs it lags "
       "frictional_dissipation, and dissipation = heat_into_body + heat_to_road + heat_losses "
       "holds at the sync times and in summary.json.");
  base("heat_to_road", "J",
       "Frictional heat given to the road since t = 0 (0 without the thermal model), as of the "
       "last thermal sync.");
  base("hourglass_energy", "J", "Energy of the hourglass control (reduced elements).");
  base("strain_energy", "J",
       "Elastic strain energy of all elements at t(n); viscoelastic materials: the long-term "
       "(equilibrium) energy plus the energy stored in the Prony branches; and the energy of "
       "the membranes' cords.");
  base("dt", "s", "The step dt(n+1/2) that follows the row.");
  base("step", "1", "The step number n of the row.");
  // ---- history.csv: columns of the scene's objects
  add(kH, "internal_energy_<part>", "J",
      "internal_energy of the named part (scenes with scene.parts).");
  add(kH, "membrane_energy_<membrane>", "J",
      "Energy stored in the cords of the named membrane (scenes with scene.membranes; part of "
      "internal_energy).");
  add(kH, "viscoelastic_dissipation", "J",
      "Energy dissipated by the Prony branches of the viscoelastic materials since t = 0 (part "
      "of viscous_dissipation; scenes with a `viscoelastic` material).");
  for (const auto& [c, u] :
       std::vector<std::pair<const char*, const char*>>{{"normal_force", "N"},
                                                        {"friction_force_x", "N"},
                                                        {"friction_force_y", "N"},
                                                        {"friction_force_z", "N"},
                                                        {"mu_eff", "1"},
                                                        {"contact_area", "m^2"},
                                                        {"max_contact_pressure", "Pa"}})
    add(kH, (std::string(c) + "_<pair>").c_str(), u,
        fmt::format("{} of the named contact pair alone (named pairs in scene.contact).", c)
            .c_str());
  add(kH, "frictional_dissipation_<pair>", "J",
      "Energy dissipated by slip at the nodes of the named pair since t = 0.");
  add(kH, "reaction_<constraint>_<c>", "N",
      "Force the constraint, rigid plate or rigid body exerts on its nodes (what holds and "
      "drives them, applied forces included), component x, y or z, summed over its nodes.");
  add(kH, "displacement_<constraint>_<c>", "m",
      "Displacement of a rigid plate, or of a rigid body's centre, component x, y or z.");
  add(kH, "moment_<body>_<c>", "N m", "Moment of the rigid body's reaction about its centre.");
  add(kH, "spin_rate_<body>", "rad/s", "Spin rate of the rigid body about its axis at t(n).");
  add(kH, "spin_angle_<body>", "rad", "Spin angle of the rigid body about its axis since t = 0.");
  add(kH, "heat_losses", "J",
      "Heat lost by convection to air and conduction to the bulk since t = 0 (thermal scenes), "
      "as of the last thermal sync.");
  // ---- fields.h5 / fields.xdmf, per node
  add(kN, "displacement", "m", "u(n), 3 components.");
  add(kN, "velocity", "m/s",
      "v(n+1/2), the velocity of the half step that follows the frame, 3 components.");
  add(kN, "contact_status", "1",
      "0 open, 1 stick, 2 slip; off the slave surfaces 0. A node in several pairs shows the pair "
      "with the largest normal force (as do all contact fields).");
  add(kN, "contact_pressure", "Pa", "Normal force / PCAM contact area of the node.");
  add(kN, "contact_area", "m^2", "PCAM contact area of the node (projected, weighted faces).");
  add(kN, "contact_pressure_nodal", "Pa", "Normal force / nodal contact area of the node.");
  add(kN, "contact_area_nodal", "m^2",
      "Nodal contact area: a quarter of the area of each slave face around the node.");
  add(kN, "friction_coefficient", "1",
      "mu(p, v, T) of the friction law at the node (p with the pair's area method).");
  add(kN, "slip_rate", "m/s", "Tangential slip rate of the node relative to the master.");
  add(kN, "surface_temperature", "K",
      "Surface temperature of the thermal model; thermal.initial_temperature elsewhere and "
      "without it.");
  add(kN, "frictional_energy", "J",
      "Frictional energy dissipated at the node since t = 0 (the nodes sum to "
      "frictional_dissipation).");
  add(kN, "frictional_energy_density", "J/m^2",
      "frictional_energy per unit of the node's road-facing area (road_facing_area), so that "
      "an edge node is not diluted by side faces.");
  add(kN, "road_facing_area", "m^2",
      "The node's share of the slave faces' areas projected onto the master's plane (faces "
      "facing the road), weighted by its frictional energy over the run; a node in several "
      "contact pairs: the energy-weighted mean of its pairs' (frictional_energy_density x "
      "road_facing_area is frictional_energy).");
  add(kN, "mean_contact_pressure", "Pa",
      "Time mean over output.average_window (the part run so far) of the contact pressure of "
      "the area that feeds mu, zero out of contact included; 0 without a window.");
  add(kN, "mean_slip_rate", "m/s",
      "Time mean over output.average_window of the slip rate; 0 without a window.");
  add(kN, "frictional_energy_per_metre", "J/m^2/m",
      "Frictional energy dissipated at the node in output.average_window per unit of its "
      "road-facing area (the dissipation-weighted mean over the window, so the map is fixed "
      "once the window closes), per metre of the road's travel under it (the wear input; times "
      "the window's road-facing area and the travel, the nodes sum to the window's frictional "
      "dissipation, the step that crosses the window's end included; road_facing_area is the "
      "whole run's, which differs where the faces turn: 2.3 % in the sum on a block on a road "
      "tilted 15 deg); 0 without a window.");
  // ---- per element
  add(kE, "stress", "Pa",
      "Cauchy stress, 9 components (row-major xx xy xz yx ...), the volume-weighted mean over "
      "the element's integration points; the elastic (and viscoelastic) stress without the bulk "
      "viscosity pressure.");
  for (const char* c :
       {"stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_yz", "stress_xz"})
    add(kE, c, "Pa", "One component of stress, for ParaView's labels.");
  add(kE, "strain_energy_density", "J/m^3",
      "Strain energy per unit reference volume, the mean over the element's points.");
  add(kE, "part", "1", "Index of the element's part in scene.parts (scenes with named parts).");
  // ---- probes.csv (output.probes): one row per probe node and history row
  add(kP, "time", "s", "t of the history row (k * history_interval with output.exact_times).");
  add(kP, "probe", "", "The probe's name in output.probes.");
  add(kP, "node", "1", "Global id of the node (0-based).");
  for (const char* c : {"ux", "uy", "uz"}) add(kP, c, "m", "Displacement of the node.");
  for (const char* c : {"vx", "vy", "vz"})
    add(kP, c, "m/s", "Velocity v(n) of the node (the mean of the half steps).");
  add(kP, "contact_pressure", "Pa",
      "Contact pressure of the node with its pair's area method (0 off the slave surfaces and "
      "without contact).");
  add(kP, "slip_rate", "m/s", "Slip rate of the node (0 without contact).");
  add(kP, "surface_temperature", "K",
      "Surface temperature of the node; thermal.initial_temperature without the thermal model.");
  // ---- summary.json
  add(kS, "status", "",
      "ok | input_error | numerical_failure | interrupted | error | running (a run that never "
      "finished).");
  add(kS, "message", "", "The error or stop line, when the run did not end ok.");
  add(kS, "signal", "", "SIGTERM or SIGINT, when a signal stopped the run.");
  add(kS, "steps", "1", "Steps taken.");
  add(kS, "wall_time_s", "s", "Wall time of the run.");
  add(kS, "dt", "s", "The first step.");
  add(kS, "dt_min", "s", "Smallest step of the run.");
  add(kS, "dt_max", "s", "Largest step of the run.");
  add(kS, "dt_element", "1", "Global id of the element whose stable step set the first step.");
  add(kS, "ranks", "1", "MPI ranks.");
  add(kS, "max_energy_error", "1",
      "Largest energy_error over the history rows from step 100 on, where the energies are "
      "above the run's floor (the ratio starts at 0/0: a run of under 100 steps reports 0; "
      "history.csv has every row's).");
  add(kS, "added_mass_kg", "kg", "Mass added by time.mass_scaling_dt.");
  add(kS, "restarted_from.time", "s", "Time of the checkpoint a --restart continued from.");
  add(kS, "restarted_from.step", "1", "Step of that checkpoint.");
  add(kS, "restarted_from.directory", "", "Directory of that checkpoint.");
  add(kS, "timers.<name>", "s",
      "Wall time of a part of the step: elements_s, contact_s (contact_areas_s inside it), "
      "exchange_s, update_s, output_s, thermal_s; steps_s is the whole time loop (every step "
      "with its output and checkpoints, without the set-up).");
  add(kS, "rank_timers.<name>", "s",
      "The same timers of every rank, in rank order (on more than one rank): a rank that waits "
      "for the others has the larger exchange_s.");
  add(kS, "indicators.energy_error", "1", "max_energy_error again, beside the others.");
  add(kS, "indicators.max_penetration_per_face_length", "1",
      "Largest contact penetration over the characteristic length of the node's faces.");
  add(kS, "indicators.max_hourglass_share", "1",
      "Largest hourglass_energy / internal_energy (from step 100 on).");
  add(kS, "indicators.cvode_est_local_error", "1",
      "CVODE's estimated local error of its last step, in the weighted RMS norm of its tolerances "
      "(thermal.cvode rtol, atol): below 1, the step met them (thermal).");
  add(kS, "indicators.coupling_lag", "1",
      "Mean relative change |P_k - P_(k-1)| / max(P_k, P_(k-1)) of the total frictional power "
      "P_k of coupling interval k, over the intervals that follow one with power (thermal; "
      "null when no two such intervals exist, e.g. a coupling_interval as long as the run).");
  add(kS, "indicators.coupling_lag_max", "1", "Its largest value (thermal).");
  add(kS, "indicators.thermal_closure_error", "1",
      "(dissipation - stored heat - heat to road - losses) / dissipation (thermal).");
  add(kS, "indicators.wall_time_s", "s", "wall_time_s again.");
  add(kS, "thermal.<name>", "",
      "The thermal model's statistics: linear_solver, beta, syncs, CVODE's counters "
      "(cvode_steps, rhs_evals, jac_evals, lin_setups, lin_iters, prec_evals, err_test_fails, "
      "nonlin_iters, nonlin_conv_fails, last_order, last_step_s, est_local_error), wall_time_s, "
      "the energy totals dissipation_J, heat_into_body_J, heat_to_road_J, losses_J and "
      "closure_error, coupling_lag, coupling_lag_max.");
  add(kS, "probes.<name>", "",
      "What each probe took: a node-set probe its set and node count (nodes, node_count); a "
      "probe at a point the point, the nearest node and its distance (at, node, distance, m).");
  add(kS, "warnings", "", "The warning lines of the run (also on stderr and in grip.log).");
  add(kS, "clamped_lookups.wlf", "1",
      "Contact-node friction evaluations with T - T_ref below -0.99 C2 (within 1 % of C2 of "
      "the WLF pole or past it), clamped to -0.99 C2.");
  add(kS, "clamped_lookups.table", "1",
      "Contact-node friction lookups outside the friction table (clamped to its edges).");
  add(kS, "final.<column>", "", "The last history row, column by column (units as history.csv).");
  add(kS, "scene", "", "The resolved scene (every key with its default; docs/input.md).");
  add(kS, "runs", "1",
      "A study's summary.json (in the study's output directory; docs/studies.md): the runs of "
      "the sweep. There status, message, ranks are as above, steps and wall_time_s those of the "
      "whole study, max_energy_error the largest of its runs.");
  add(kS, "failed_runs", "", "A study's: the indices of the runs that failed (run_<i>).");
  add(kS, "study", "", "A study's: the study file as read, every default filled in.");
  return t;
}

// a name with placeholders as a regular expression
std::regex pattern(const std::string& name) {
  std::string r;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '<') {
      i = name.find('>', i);
      r += ".+";
    } else if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) {
      r += '\\';
      r += c;
    } else {
      r += c;
    }
  }
  return std::regex(r);
}

}  // namespace

const std::vector<OutputEntry>& output_table() {
  static const std::vector<OutputEntry> t = build();
  return t;
}

const OutputEntry* find_output(const std::string& file, const std::string& name) {
  for (const auto& e : output_table()) {
    if (e.file != file) continue;
    if (e.name == name) return &e;
  }
  for (const auto& e : output_table())
    if (e.file == file && e.name.find('<') != std::string::npos &&
        std::regex_match(name, pattern(e.name)))
      return &e;
  return nullptr;
}

std::string output_markdown() {
  std::string s =
      "# Output reference\n\n"
      "Generated by `grip outputs` from the table the writers use "
      "(src/output/output_table.cpp); do not edit by hand. Every run writes its files into "
      "`output.directory` (or `--output`): `history.csv` (a header, then one row per history "
      "step), `fields.h5` with `fields.xdmf` for ParaView (a frame every "
      "`output.field_interval`), `summary.json`, `grip.log`, `probes.csv` with output.probes, "
      "and `checkpoint/checkpoint.h5` with checkpoints on. Names in angle brackets stand for the "
      "scene's names (`<part>`, "
      "`<pair>`, `<constraint>`, `<body>`), `<c>` for x, y or z. SI units throughout.\n";
  std::string file;
  for (const auto& e : output_table()) {
    if (e.file != file) {
      file = e.file;
      s += fmt::format("\n## {}\n\n| name | unit | definition |\n|---|---|---|\n", file);
    }
    s += fmt::format("| `{}` | {} | {} |\n", e.name, e.unit, e.definition);
  }
  return s;
}

}  // namespace grip
