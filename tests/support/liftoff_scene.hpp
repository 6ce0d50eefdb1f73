#pragma once
// Test support: a block whose leading-edge nodes slide and then lift off the road, with the
// thermal model on. A 20 x 20 x 10 mm neo-Hookean block (6 x 6 x 3 cells, F-bar) is pressed
// with 120 N by a plate, then the road slides under it at 1 m/s (mu0 0.6, k 0.1, PCAM area,
// slave bottom and sides); the friction tilts the block so that nodes of its bottom edges that
// slid open again (7 nodes between the frames of 2.7-3.0 ms). Frames every 0.1 ms.
// Checked with it: every node's frictional energy never decreases and the nodes sum to
// frictional_dissipation; the heat entering the body is beta times that energy.
#include <algorithm>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "tests/support/fields_reader.hpp"

namespace grip_test {

inline grip::Json liftoff_scene() {
  return grip::Json::parse(R"({
    "mesh": {"size": [0.020, 0.020, 0.010], "cells": [6, 6, 3]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "element": {"formulation": "fbar"},
    "damping": {"mass_proportional": 6000.0},
    "constraints": {"top_plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -120.0],
        "fixed": ["x", "y"], "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [1.0, 0, 0],
        "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
    "contact": {"slave": ["bottom", "sides"], "master": "road", "area": "pcam",
                "friction": {"mu0": 0.6, "p_ref": 0.3e6, "k": 0.1}},
    "thermal": {"enabled": true, "columns": {"cells": 10, "depth": 0.002, "grading": 1.2},
                "partition": {"type": "effusivity", "road_effusivity": 1500.0},
                "coupling_interval": 1e-4},
    "time": {"end": 0.004},
    "output": {"history_interval": 5e-5, "field_interval": 1e-4,
               "fields": ["contact_status", "frictional_energy"]}
  })");
}

/// What the frames of a lift-off run show about the nodes' frictional energies.
struct LiftoffFrames {
  int frames = 0;
  int lifted_after_slip = 0;    ///< nodes sliding (status 2) in one frame and open in the next
  double largest_decrease = 0;  ///< largest drop of a node's energy from one frame to the next
  double last_sum = 0;          ///< sum of the nodes' energies in the last frame
  double last_time = 0;
};

inline LiftoffFrames read_liftoff_frames(const std::string& fields_h5) {
  const Frames f = read_frames(fields_h5, {"contact_status", "frictional_energy"});
  LiftoffFrames out;
  out.frames = static_cast<int>(f.time.size());
  for (size_t k = 1; k < f.time.size(); ++k)
    for (size_t i = 0; i < f.fields[1][k].size(); ++i) {
      if (f.fields[0][k - 1][i] == 2.0 && f.fields[0][k][i] == 0.0) ++out.lifted_after_slip;
      out.largest_decrease =
          std::max(out.largest_decrease, f.fields[1][k - 1][i] - f.fields[1][k][i]);
    }
  if (!f.time.empty()) {
    for (double e : f.fields[1].back()) out.last_sum += e;
    out.last_time = f.time.back();
  }
  return out;
}

}  // namespace grip_test
