// Requirement, on 2 ranks: probes.csv of a 2-rank run has the rows of the 1-rank run (time,
// probe, node the same text; with exact_times the times are k * interval on both) and its
// values to the agreement of the mechanics over ranks (1e-10 of each quantity's scale, as the
// history), for a probe on a node that rank 1 owns and a node set across both ranks; rank 0
// alone writes it. Both runs happen inside this 2-rank job: the reference on rank 0 with a
// serial communicator, then the distributed one.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/probes.hpp"
#include "app/simulation.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kBase = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "probes_ranks";

// A block pressed onto a road that then slides; a probe at a bottom node of rank 1 and one on
// every bottom node.
grip::Json scene(const std::array<double, 3>& at, bool exact) {
  grip::Json s = grip::Json::parse(R"({
    "mesh": {"generator": "box", "size": [0.02, 0.02, 0.005], "cells": [6, 6, 2]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "damping": {"mass_proportional": 3000.0},
    "constraints": {
      "plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -120.0], "fixed": ["x", "y"],
                "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [0.5, 0, 0],
                                "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
    "contact": {"slave": ["bottom", "sides"], "master": "road", "friction": {"mu0": 0.8, "k": 0.1}},
    "time": {"end": 0.002},
    "output": {"history_interval": 1e-4, "probes": {"base": {"nodes": "bottom"}}}
  })");
  s["output"]["probes"]["on_rank_1"] = {{"at", {at[0], at[1], at[2]}}};
  s["output"]["exact_times"] = exact;
  return grip::resolve_scene(s);
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> v;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) v.push_back(f);
    rows.push_back(v);
  }
  return rows;
}

}  // namespace

TEST(ProbesRanks, TwoRanksWriteTheRowsOfOne) {
  const auto comm = Tpetra::getDefaultComm();
  ASSERT_EQ(comm->getSize(), 2);
  // a bottom node owned by rank 1 (nodes are owned by the lowest rank that uses them)
  const grip::Mesh mesh = grip::make_box({0.02, 0.02, 0.005}, {6, 6, 2});
  const grip::LocalMesh r1 = grip::distribute(mesh, 1, 2);
  long long node = -1;
  for (int i = 0; i < r1.num_owned && node < 0; ++i) {
    const long long g = r1.node_gid[i];
    if (mesh.x0[3 * g + 2] == 0.0 && std::abs(mesh.x0[3 * g]) < 0.009) node = g;
  }
  ASSERT_GE(node, 0) << "rank 1 owns no inner bottom node";
  const std::array<double, 3> at = {mesh.x0[3 * node], mesh.x0[3 * node + 1], 0.0};
  for (const bool exact : {false, true}) {
    const fs::path one = kBase / (exact ? "exact_1" : "default_1");
    const fs::path two = kBase / (exact ? "exact_2" : "default_2");
    if (comm->getRank() == 0) {
      fs::remove_all(one);
      fs::remove_all(two);
      grip::RunOptions o;
      o.serial = true;
      o.output_dir = one.string();
      grip::run_scene(scene(at, exact), o);
    }
    comm->barrier();
    grip::RunOptions o;
    o.output_dir = two.string();
    const grip::RunResult r = grip::run_scene(scene(at, exact), o);
    comm->barrier();
    EXPECT_EQ(r.ranks, 2);
    EXPECT_EQ(r.probes["on_rank_1"]["node"].get<long long>(), node);
    EXPECT_EQ(r.probes["on_rank_1"]["distance"].get<double>(), 0.0);
    // the probes' means kept for studies: a row per history row, the same on both ranks
    ASSERT_EQ(r.probe_history.size(), r.history.size());
    ASSERT_EQ(r.probe_names, (std::vector<std::string>{"base", "on_rank_1"}));
    double sum = 0;
    for (const auto& row : r.probe_history)
      for (double x : row) sum += std::abs(x);
    double lo = 0, hi = 0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, 1, &sum, &lo);
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, 1, &sum, &hi);
    EXPECT_EQ(lo, hi) << "the probes' means differ between the ranks";
    if (comm->getRank() != 0) continue;
    const auto a = read_csv(one / "probes.csv"), b = read_csv(two / "probes.csv");
    ASSERT_EQ(a.size(), b.size());
    ASSERT_GT(a.size(), 21u * 50);  // 21 history rows of 49 + 1 probe nodes, and the header
    EXPECT_EQ(a[0], b[0]);
    // scales by column: displacement (1) and velocity (2) as vectors, each other quantity on
    // its own (3 pressure, 4 slip rate, 5 temperature)
    const int groups[12] = {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 4, 5};
    double scale[6] = {0, 0, 0, 0, 0, 0}, worst[6] = {0, 0, 0, 0, 0, 0};
    for (size_t q = 1; q < a.size(); ++q)
      for (int c = 3; c < 12; ++c)
        scale[groups[c]] = std::max(scale[groups[c]], std::abs(std::stod(a[q][c])));
    bool pressed = false;
    for (size_t q = 1; q < a.size(); ++q) {
      ASSERT_EQ(a[q].size(), 12u);
      ASSERT_EQ(b[q].size(), 12u);
      if (exact)
        EXPECT_EQ(a[q][0], b[q][0]) << "row " << q;
      else
        EXPECT_NEAR(std::stod(a[q][0]), std::stod(b[q][0]), 1e-12 * 0.002) << "row " << q;
      EXPECT_EQ(a[q][1], b[q][1]) << "row " << q;
      EXPECT_EQ(a[q][2], b[q][2]) << "row " << q;
      for (int c = 3; c < 12; ++c) {
        const int g = groups[c];
        worst[g] = std::max(worst[g], std::abs(std::stod(a[q][c]) - std::stod(b[q][c])) / scale[g]);
      }
      if (a[q][1] == "on_rank_1") {
        EXPECT_EQ(a[q][2], std::to_string(node));
        pressed |= std::stod(b[q][9]) > 1e5;  // the rank-1 node's pressure reached rank 0
      }
    }
    EXPECT_TRUE(pressed);
    // the means against probes.csv of the 2-rank run (12 printed digits): the base probe's uz
    // (its 49 nodes) and the rank-1 node's contact pressure, in the last history row
    double uz = 0, p1 = 0;
    int nb = 0;
    const std::string last_time = b.back()[0];
    for (size_t q = 1; q < b.size(); ++q) {
      if (b[q][0] != last_time) continue;
      if (b[q][1] == "base") uz += std::stod(b[q][5]), ++nb;
      if (b[q][1] == "on_rank_1") p1 = std::stod(b[q][9]);
    }
    ASSERT_EQ(nb, 49);
    const auto& m = r.probe_history.back();
    EXPECT_NEAR(m[2], uz / nb, 1e-11 * std::abs(uz / nb) + 1e-15);
    EXPECT_NEAR(m[grip::Probes::kValues + 6], p1, 1e-11 * p1);
    EXPECT_GT(p1, 1e5);
    for (int g = 0; g < 6; ++g) EXPECT_LE(worst[g], 1e-10) << "quantity group " << g;
    std::printf(
        "probes.csv, 2 ranks against 1 (%s): worst relative difference u %.2g, v %.2g, "
        "p %.2g, slip rate %.2g, T %.2g\n",
        exact ? "exact_times" : "default", worst[1], worst[2], worst[3], worst[4], worst[5]);
  }
}
