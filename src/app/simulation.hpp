// src/app — scene assembly, the explicit time loop and the command line. Everything the
// other libraries provide comes together here, and only what the scene declares is built.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "input/json_tree.hpp"

namespace grip {

struct RunOptions {
  std::string output_dir;        ///< empty: scene.output.directory
  std::string scene_dir = ".";   ///< directory of the scene file (relative paths in the scene)
  bool progress = false;         ///< live progress line on stderr (a terminal)
  bool progress_lines = false;   ///< progress lines on stdout (every 10 % of time.end or 30 s)
  double progress_seconds = 30;  ///< a progress line at the latest this long after the last one
  bool write_files = true;       ///< false: keep the history in memory only (tests)
  bool serial = false;           ///< run on this process alone, even inside an MPI job (tests)
  bool quiet = false;            ///< warnings only in the result, not on stderr (a study's check)
  std::string restart_dir;       ///< continue from the last checkpoint in this directory
  /// warnings found before the run (ignored_keys of the scene as written); the run adds its own
  std::vector<std::string> warnings;
};

/// Outcome of a run. History rows are kept in memory too, for tests and studies.
struct RunResult {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> history;
  int steps = 0;
  double wall_time_s = 0.0;
  double dt_initial = 0.0, dt_min = 0.0, dt_max = 0.0;
  long long dt_element = -1;  ///< global element whose stable step set the first step
  double max_energy_error = 0.0;
  double added_mass = 0.0;
  int ranks = 1;
  Json timers = Json::object();
  Json rank_timers = Json::object();  ///< every rank's timers (more than one rank)
  Json thermal = Json::object();      ///< CVODE statistics and energy closure (thermal scenes)
  // error indicators of the run (summary.json "indicators")
  double max_penetration = 0;      ///< largest contact penetration / face length
  double max_hourglass_share = 0;  ///< largest hourglass / internal energy (from step 100)
  /// SIGTERM or SIGINT that stopped the run (0: it ran to time.end), and what it did then
  int stop_signal = 0;
  std::string stop_message;
  Json restarted_from;  ///< null, or {time, step, directory} of the checkpoint continued from
  std::vector<std::string> warnings;  ///< printed as they arise; summary.json "warnings"
  /// contact-node friction evaluations clamped to the law's domain over the run: T at the WLF
  /// pole, (v, T) outside the friction table (summary.json "clamped_lookups")
  double wlf_clamps = 0, table_clamps = 0;
  /// output.probes: per probe its node set, or its point and the node chosen (summary.json)
  Json probes = Json::object();
  /// output.probes in memory: the probes' names, and per history row (the rows of `history`)
  /// the mean over each probe's nodes of its values, [probe][ux uy uz vx vy vz contact_pressure
  /// slip_rate surface_temperature] (what a study takes with quantity.probe)
  std::vector<std::string> probe_names;
  std::vector<std::vector<double>> probe_history;

  /// Value of a column in the last row (throws if the column does not exist).
  double final_value(const std::string& column) const;
  int column(const std::string& name) const;
};

/// Validates a scene tree (the list under `scene`, --set already applied): throws InputError.
Json resolve_scene(const Json& scene);

/// The resolved scene with its file paths (scene.mesh.file and each contact pair's
/// friction.rate_temperature.file) made absolute: relative ones are relative to `scene_dir`, the
/// directory of the scene file (itself relative to the working directory). What `grip check`
/// prints and summary.json stores, so that the resolved scene runs from any directory.
Json anchor_paths(const Json& resolved, const std::string& scene_dir);

/// Builds a resolved scene as run_scene does, short of stepping: every input error a run
/// raises before its first step (InputError), and the warnings (printed on rank 0's stderr).
/// Writes nothing.
RunResult check_scene(const Json& resolved, const RunOptions& options);

/// Runs a resolved scene (its relative file paths taken relative to options.scene_dir). Throws
/// InputError (bad references found while assembling) or NumericalFailure; writes summary.json
/// with the status either way when writing files, and grip.log. After SIGTERM or SIGINT
/// (install_stop_handlers) it returns with stop_signal set: the last history row and frame
/// written, a checkpoint too when checkpoints are on, status "interrupted".
RunResult run_scene(const Json& resolved, const RunOptions& options);

}  // namespace grip
