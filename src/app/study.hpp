#pragma once
// grip study: one scene over a sweep of keys, the error of one output quantity against an
// analytic value, the finest run or its Richardson extrapolation, against the run time.
// The study file:
//
//   study:
//     scene: ../examples/wave_1d.yaml        # relative to the study file
//     sweep:                                  # one or more keys, lists of equal length
//       scene.mesh.cells: [[1,1,25], [1,1,50], [1,1,100]]   # or as --set texts: "[1,1,25]"
//     series: scene.contact.area              # optional: runs sharing its value form a series
//     quantity: {column: reaction_base_x, at: final}   # final | mean | max | min [from, to];
//                                                      # offset: subtracted first (e.g. T0)
//     reference: {type: analytic, value: 0.1}          # | finest | richardson {order, ratio};
//                                                      # order, ratio optional otherwise
//     output: out/studies/wave_1d
//
// Each run writes its outputs to <output>/run_<i>/; <output>/study.csv gets one row per run
// (label, the swept keys, wall_time_s, steps, quantity, value, error, observed_order,
// converged, status), <output>/study.json the title, the keys that vary, the reference and the
// convergence verdict of each series (src/app/convergence.hpp), and scripts/plot_study turns
// them into <output>/study.png; <output>/summary.json has the study's status, steps, wall
// time and failed runs. Where the reference comes from the runs (finest, richardson)
// and its series does not converge, the error column is left empty.
#include <string>

#include "input/json_tree.hpp"

namespace grip {

/// The study tree (the map under `study:`) checked, every default filled in; InputError naming
/// the key path otherwise.
Json validate_study(Json study);

/// read_yaml_tree(file, "study") and validate_study.
Json read_study(const std::string& file);

/// The scene of run i: every swept key set to its value i. A text value is read as a `--set`
/// value ("[8,8,3]", "wlf_savkoor", "1e-3"); any other value (number, boolean, list, nested
/// list, map) becomes the key's value as it is (lists of integers and reals become reals).
Json sweep_variant(const Json& scene, const Json& sweep, size_t i);

/// Runs the study file; returns the process exit code (0 when every run finished).
int run_study(const std::string& file, const std::string& output_override, bool root);

/// The same for a study tree; a relative `scene` is taken relative to study_dir.
int run_study(const Json& study, const std::string& study_dir, const std::string& output_override,
              bool root);

}  // namespace grip
