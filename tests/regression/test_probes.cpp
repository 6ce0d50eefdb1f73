// Requirements of the output choices (scene.output):
//  - probes: probes.csv holds, at every history row, one row per probe node (every node of a
//    node set; the node nearest to `at`, named with its distance in summary.json); its
//    displacement, contact pressure and slip rate are those of the frame at the same time;
//    temperature thermal.initial_temperature and contact columns 0 without contact; no probes,
//    no probes.csv; bad probes are input errors naming the key path.
//  - exact_times: the time column is exactly k * history_interval, a displacement linear in
//    time is interpolated to round-off, energy_error is that of the interpolated energies.
//  - fields: frames carry only the chosen fields, and the choice changes no history value.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "output/frame_fields.hpp"
#include "tests/support/fields_reader.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kBase = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "probes";

// A block on a fixed base, its top pushed down at a constant 0.1 m/s (uz = -0.1 t exactly).
grip::Json push_scene() {
  return grip::Json::parse(R"({
    "mesh": {"generator": "box", "size": [0.02, 0.02, 0.01], "cells": [4, 4, 2]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "constraints": {
      "base": {"nodes": "bottom", "type": "displacement", "component": "all", "value": 0.0},
      "push": {"nodes": "top", "type": "velocity", "component": "z", "value": -0.1}},
    "thermal": {"initial_temperature": 310.0},
    "time": {"end": 0.0005},
    "output": {"history_interval": 1e-4,
               "probes": {"corner": {"at": [0.0102, 0.0097, 0.0099]}, "tops": {"nodes": "top"}}}
  })");
}

// A block pressed onto a road that then slides (PCAM areas, pressure-dependent friction).
grip::Json sliding_scene(const std::string& area) {
  return grip::Json::parse(R"({
    "mesh": {"generator": "box", "size": [0.02, 0.02, 0.005], "cells": [6, 6, 2]},
    "material": {"model": "neo_hookean", "C10": 0.5e6, "bulk_modulus": 50e6},
    "damping": {"mass_proportional": 3000.0},
    "constraints": {
      "plate": {"nodes": "top", "type": "rigid_plate", "force": [0, 0, -120.0], "fixed": ["x", "y"],
                "amplitude": {"type": "smooth_step", "start": 0.0, "end": 0.001}}},
    "rigid_surfaces": {"road": {"type": "plane", "velocity": [0.5, 0, 0],
                                "amplitude": {"type": "smooth_step", "start": 0.001, "end": 0.0015}}},
    "contact": {"slave": ["bottom", "sides"], "master": "road", "area": ")" +
                           area + R"(", "friction": {"mu0": 0.8, "k": 0.1}},
    "time": {"end": 0.002},
    "output": {"history_interval": 1e-4, "probes": {"base": {"nodes": "bottom"}}}
  })");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& n) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == n) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << n;
    return 0;
  }
  double num(size_t r, const std::string& c) const {
    return std::strtod(rows[r][col(c)].c_str(), nullptr);
  }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> v;
    std::stringstream s(l);
    std::string f;
    while (std::getline(s, f, ',')) v.push_back(f);
    return v;
  };
  if (std::getline(in, line)) c.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) c.rows.push_back(split(line));
  return c;
}

grip::RunResult run(const grip::Json& scene, const fs::path& dir) {
  fs::remove_all(dir);
  grip::RunOptions o;
  o.output_dir = dir.string();
  return grip::run_scene(grip::resolve_scene(scene), o);
}

std::string input_error(const grip::Json& scene) {
  try {
    grip::check_scene(grip::resolve_scene(scene), grip::RunOptions{});
  } catch (const grip::InputError& e) {
    return e.what();
  }
  return "(no input error)";
}

}  // namespace

TEST(Probes, OneRowPerProbeNodeAndHistoryRowWithTheFramesValues) {
  const fs::path dir = kBase / "push";
  const grip::RunResult r = run(push_scene(), dir);
  const Csv p = read_csv(dir / "probes.csv");
  ASSERT_EQ(p.header,
            (std::vector<std::string>{"time", "probe", "node", "ux", "uy", "uz", "vx", "vy", "vz",
                                      "contact_pressure", "slip_rate", "surface_temperature"}));
  // the nearest node to `at`, found here from the mesh of fields.h5
  const auto last = grip_test::read_last_frame((dir / "fields.h5").string(), "displacement");
  const double at[3] = {0.0102, 0.0097, 0.0099};
  int nearest = -1;
  double d2 = 1e300;
  for (size_t i = 0; i < last.x.size() / 3; ++i) {
    double s = 0;
    for (int d = 0; d < 3; ++d) s += std::pow(last.x[3 * i + d] - at[d], 2);
    if (s < d2) d2 = s, nearest = static_cast<int>(i);
  }
  const grip::Json summary = grip::Json::parse(slurp(dir / "summary.json"));
  EXPECT_EQ(summary["probes"]["corner"]["node"].get<int>(), nearest);
  EXPECT_NEAR(summary["probes"]["corner"]["distance"].get<double>(), std::sqrt(d2), 1e-15);
  EXPECT_EQ(summary["probes"]["tops"]["node_count"].get<int>(), 25);
  // per history row: the corner, then the 25 top nodes in ascending id
  const size_t per_row = 26;
  ASSERT_EQ(p.rows.size(), r.history.size() * per_row);
  for (size_t h = 0; h < r.history.size(); ++h) {
    EXPECT_EQ(p.num(h * per_row, "time"), r.history[h][0]);
    EXPECT_EQ(p.rows[h * per_row][1], "corner");
    EXPECT_EQ(p.rows[h * per_row][2], std::to_string(nearest));
    for (size_t k = 1; k < per_row; ++k) {
      EXPECT_EQ(p.rows[h * per_row + k][1], "tops");
      if (k > 1)
        EXPECT_GT(std::stoi(p.rows[h * per_row + k][2]), std::stoi(p.rows[h * per_row + k - 1][2]));
    }
  }
  // the top's prescribed motion; no contact: pressure and slip rate 0, T the initial one
  for (size_t q = 0; q < p.rows.size(); ++q) {
    if (p.rows[q][1] == "tops")
      EXPECT_NEAR(p.num(q, "uz"), -0.1 * p.num(q, "time"), 1e-12 * 0.1 * 5e-4) << "row " << q;
    EXPECT_EQ(p.num(q, "contact_pressure"), 0.0);
    EXPECT_EQ(p.num(q, "slip_rate"), 0.0);
    EXPECT_EQ(p.num(q, "surface_temperature"), 310.0);
  }
  // the last rows (t = end) against the last frame (t = end): the same displacement, bit for bit
  const size_t first = p.rows.size() - per_row;
  for (size_t k = 0; k < per_row; ++k) {
    const int node = std::stoi(p.rows[first + k][2]);
    const char* c[3] = {"ux", "uy", "uz"};
    for (int d = 0; d < 3; ++d) EXPECT_EQ(p.num(first + k, c[d]), last.field[3 * node + d]);
  }
}

TEST(Probes, ContactPressureAndSlipRateAreTheFrames) {
  for (const std::string area : {"pcam", "nodal"}) {
    const fs::path dir = kBase / ("sliding_" + area);
    run(sliding_scene(area), dir);
    const Csv p = read_csv(dir / "probes.csv");
    const std::string pf = area == "pcam" ? "contact_pressure" : "contact_pressure_nodal";
    const auto pressure = grip_test::read_last_frame((dir / "fields.h5").string(), pf);
    const auto slip = grip_test::read_last_frame((dir / "fields.h5").string(), "slip_rate");
    const size_t n = 49;  // bottom nodes of 6 x 6 cells
    ASSERT_GE(p.rows.size(), n);
    double pmax = 0, smax = 0;
    for (size_t q = p.rows.size() - n; q < p.rows.size(); ++q) {
      const int node = std::stoi(p.rows[q][2]);
      EXPECT_EQ(p.num(q, "contact_pressure"), pressure.field[node]) << area << " node " << node;
      EXPECT_EQ(p.num(q, "slip_rate"), slip.field[node]) << area << " node " << node;
      pmax = std::max(pmax, p.num(q, "contact_pressure"));
      smax = std::max(smax, p.num(q, "slip_rate"));
    }
    // pressed by 120 N on 4 cm^2 (0.3 MPa mean) and sliding at up to 0.5 m/s
    EXPECT_GT(pmax, 1e5) << area;
    EXPECT_GT(smax, 1e-3) << area;
  }
}

TEST(Probes, NoProbesNoFile) {
  grip::Json s = push_scene();
  s["output"].erase("probes");
  const fs::path dir = kBase / "none";
  run(s, dir);
  EXPECT_TRUE(fs::exists(dir / "history.csv"));
  EXPECT_FALSE(fs::exists(dir / "probes.csv"));
  EXPECT_FALSE(grip::Json::parse(slurp(dir / "summary.json")).contains("probes"));
}

TEST(Probes, BadProbesAndFieldsAreInputErrorsNamingTheKey) {
  grip::Json s = push_scene();
  s["output"]["probes"]["tops"]["at"] = {0.0, 0.0, 0.0};
  EXPECT_NE(input_error(s).find("scene.output.probes.tops: give either nodes"), std::string::npos)
      << input_error(s);
  s = push_scene();
  s["output"]["probes"]["corner"] = grip::Json::object();
  EXPECT_NE(input_error(s).find("scene.output.probes.corner: give either nodes"), std::string::npos)
      << input_error(s);
  EXPECT_NE(input_error(s).find("got neither"), std::string::npos);
  s = push_scene();
  s["output"]["probes"]["tops"]["nodes"] = "roof";
  EXPECT_NE(input_error(s).find("scene.output.probes.tops.nodes: unknown node set 'roof' (the "
                                "mesh has: all, bottom,"),
            std::string::npos)
      << input_error(s);
  s = push_scene();
  s["output"]["probes"]["a,b"] = {{"nodes", "top"}};
  EXPECT_NE(input_error(s).find("scene.output.probes.a,b: a probe name"), std::string::npos)
      << input_error(s);
  s = push_scene();
  s["output"]["fields"] = {"displacement", "strain"};
  const std::string e = input_error(s);
  EXPECT_NE(e.find("scene.output.fields[1]: must be one of displacement | velocity"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("(got 'strain')"), std::string::npos) << e;
}

TEST(ExactTimes, TimesAreMultiplesAndLinearMotionIsInterpolatedExactly) {
  grip::Json s = push_scene();
  s["output"]["exact_times"] = true;
  const fs::path dir = kBase / "exact";
  const grip::RunResult r = run(s, dir);
  const double h = 1e-4;
  ASSERT_EQ(r.history.size(), 6u);  // 0, 1e-4, ..., 5e-4 = time.end
  const int step = r.column("step");
  double den = 0;  // the largest energy of the rows so far
  for (size_t k = 0; k < r.history.size(); ++k) {
    EXPECT_EQ(r.history[k][0], double(k) * h) << "row " << k;
    EXPECT_EQ(r.history[k][step], std::floor(r.history[k][step]));
    // energy_error is that of the rows' own (interpolated) energies
    const auto& v = r.history[k];
    const auto& v0 = r.history[0];
    const double E = v[1] + v[2] + v[5] + v[4] + v[6] - v[3];
    const double E0 = v0[1] + v0[2] + v0[5] + v0[4] + v0[6] - v0[3];
    den = std::max({den, v[1], v[2], std::abs(v[3]), std::abs(v[6])});
    EXPECT_NEAR(v[r.column("energy_error")], den > 0 ? std::abs(E - E0) / den : 0.0, 1e-12)
        << "row " << k;
  }
  // history.csv holds the same times, written to full precision
  const Csv hc = read_csv(dir / "history.csv");
  ASSERT_EQ(hc.rows.size(), r.history.size());
  for (size_t k = 0; k < hc.rows.size(); ++k) EXPECT_EQ(hc.num(k, "time"), double(k) * h);
  // probes: the top moves at -0.1 m/s: uz = -0.1 t at the interpolated times (round-off of
  // ~30 steps' sums: 1e-12 of the 5e-5 m reached)
  const Csv p = read_csv(dir / "probes.csv");
  ASSERT_EQ(p.rows.size(), 6u * 26);
  for (size_t q = 0; q < p.rows.size(); ++q) {
    EXPECT_EQ(p.num(q, "time"), double(q / 26) * h);
    if (p.rows[q][1] == "tops") {
      EXPECT_NEAR(p.num(q, "uz"), -0.1 * p.num(q, "time"), 1e-12 * 5e-5) << "row " << q;
      // v(n) between the half steps, prescribed from the first half step on (v(0) = 0)
      if (q >= 26) EXPECT_NEAR(p.num(q, "vz"), -0.1, 1e-12) << "row " << q;
    }
  }
  // without exact_times the rows are at the first step past each multiple
  s["output"]["exact_times"] = false;
  const grip::RunResult d = run(s, kBase / "default");
  int off = 0;
  for (size_t k = 0; k < d.history.size(); ++k)
    off += std::abs(d.history[k][0] - double(k) * h) > 1e-9 * h;
  EXPECT_GE(off, 4);
}

TEST(Fields, FramesCarryTheChosenFieldsOnlyAndTheHistoryIsUnchanged) {
  grip::Json s = sliding_scene("pcam");
  s["output"].erase("probes");
  s["output"]["fields"] = {"displacement", "contact_pressure", "stress_zz"};
  const fs::path dir = kBase / "fields_some";
  run(s, dir);
  hid_t f = H5Fopen((dir / "fields.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  int frames = 0;
  for (;; ++frames) {
    char g[32];
    std::snprintf(g, sizeof g, "/frame_%06d", frames);
    if (H5Lexists(f, g, H5P_DEFAULT) <= 0) break;
    std::set<std::string> have;
    for (const auto& n : grip::frame_field_names())
      if (H5Lexists(f, (std::string(g) + "/" + n).c_str(), H5P_DEFAULT) > 0) have.insert(n);
    EXPECT_EQ(have, (std::set<std::string>{"displacement", "contact_pressure", "stress_zz"}));
    hsize_t count = 0;
    hid_t grp = H5Gopen2(f, g, H5P_DEFAULT);
    H5Gget_num_objs(grp, &count);
    H5Gclose(grp);
    EXPECT_EQ(count, 3u) << g;
  }
  H5Fclose(f);
  EXPECT_GE(frames, 2);
  const std::string xdmf = slurp(dir / "fields.xdmf");
  EXPECT_EQ(xdmf.find("Name=\"velocity\""), std::string::npos);
  EXPECT_NE(xdmf.find("Name=\"stress_zz\""), std::string::npos);
  // every field (the default) and the same history, byte for byte
  s["output"].erase("fields");
  run(s, kBase / "fields_all");
  EXPECT_EQ(slurp(dir / "history.csv"), slurp(kBase / "fields_all" / "history.csv"));
  const auto all =
      grip_test::read_last_frame((kBase / "fields_all" / "fields.h5").string(), "velocity");
  EXPECT_FALSE(all.field.empty());
}

// A run restarted from its last checkpoint writes the history.csv and probes.csv of the run
// that was never interrupted, byte for byte (the checkpoint holds the previous step's row that
// exact_times interpolates from; the rows before the checkpoint are copied from the earlier
// files). Checkpoints at 0.7 and 1.4 ms: the second is at the step that reaches the multiple
// 1.4 ms, whose row the earlier run wrote after the checkpoint.
TEST(Probes, RestartContinuesProbesAndExactTimesBitForBit) {
  for (const bool exact : {false, true}) {
    grip::Json s = sliding_scene("pcam");
    s["output"]["checkpoint_interval"] = 7e-4;
    s["output"]["exact_times"] = exact;
    const fs::path a = kBase / (exact ? "restart_exact_a" : "restart_a");
    const fs::path b = kBase / (exact ? "restart_exact_b" : "restart_b");
    run(s, a);
    fs::remove_all(b);
    grip::RunOptions o;
    o.output_dir = b.string();
    o.restart_dir = a.string();
    const grip::RunResult r = grip::run_scene(grip::resolve_scene(s), o);
    ASSERT_FALSE(r.restarted_from.is_null());
    EXPECT_GT(r.restarted_from["time"].get<double>(), 1.3e-3);
    EXPECT_EQ(slurp(a / "history.csv"), slurp(b / "history.csv")) << "exact_times " << exact;
    EXPECT_EQ(slurp(a / "probes.csv"), slurp(b / "probes.csv")) << "exact_times " << exact;
    EXPECT_EQ(read_csv(b / "probes.csv").rows.size(), 21u * 49);
  }
}
