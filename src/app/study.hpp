#pragma once
// grip study: one scene over a sweep of keys, the error of one output quantity against an
// analytic value, the finest run or its Richardson extrapolation, against the run time.
// The study file:
//
//   study:
//     scene: ../examples/wave_1d.yaml        # relative to the study file
//     sweep:                                  # one or more keys, lists of equal length
//       scene.mesh.cells: ["[25,1,1]", "[50,1,1]", "[100,1,1]"]
//     quantity: {column: reaction_base_x, at: final}   # final | mean | max | min [from, to];
//                                                      # offset: subtracted first (e.g. T0)
//     reference: {type: analytic, value: 0.1}          # | finest | richardson {order, ratio}
//     output: out/studies/wave_1d
//
// Each run writes its outputs to <output>/run_<i>/; <output>/study.csv gets one row per run
// (label, the swept keys, wall_time_s, steps, quantity, value, error, status) and
// scripts/plot_study turns it into <output>/study.png (error against run time, log-log).
#include <string>

#include "input/json_tree.hpp"

namespace grip {

/// The validated study (every default filled in); InputError naming the key path otherwise.
Json read_study(const std::string& file);

/// Runs the study; returns the process exit code (0 when every run finished).
int run_study(const std::string& file, const std::string& output_override, bool root);

}  // namespace grip
