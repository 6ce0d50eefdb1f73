// Requirement: `grip study` sweeps a key of a scene, takes the error of a
// history quantity (optionally scaled and named) against an analytic value, the finest run or its
// Richardson extrapolation, and writes study.csv (label, swept keys, wall_time_s, steps, quantity,
// value, error, observed_order, converged, status); a series that does not converge gets no errors
// against a reference taken from its runs; swept values may be lists (applied as the key's list
// value); bad study files are input errors naming the key. The scene: the 1-D wave of
// inputs/studies/scenes/wave_1d.yaml, whose drive does the work rho c A v0^2 t exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/study.hpp"
#include "common/error.hpp"
#include "nlohmann/json.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "study";

std::string write_study(const std::string& name, const std::string& body) {
  fs::create_directories(kDir);
  const fs::path p = kDir / name;
  std::ofstream(p) << "study:\n  scene: " << GRIP_SOURCE_DIR
                   << "/inputs/studies/scenes/wave_1d.yaml\n"
                   << body;
  return p.string();
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        f.push_back(cur), cur.clear();
      else
        cur += c;
    }
    f.push_back(cur);
    rows.push_back(f);
  }
  return rows;
}

std::string input_error(const std::string& file) {
  try {
    grip::read_study(file);
  } catch (const grip::InputError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(Study, AnalyticReferenceTableAndConvergence) {
  const std::string f = write_study("wave.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,25]", "[1,1,50]", "[1,1,100]"]
  quantity: {column: external_work, at: final}
  reference: {type: analytic, value: 1.8e-6}
)");
  const fs::path out = kDir / "wave_out";
  ASSERT_EQ(grip::run_study(f, out.string(), true), 0);
  const auto rows = read_csv(out / "study.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::string> header = {
      "label", "scene.mesh.cells", "wall_time_s", "steps", "quantity", "value",
      "error", "observed_order",   "converged",   "status"};
  EXPECT_EQ(rows[0], header);
  std::vector<double> err;
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], "run_" + std::to_string(i - 1));
    EXPECT_EQ(rows[i][4], "external_work");
    EXPECT_EQ(rows[i][9], "ok");
    EXPECT_EQ(rows[i][8], "yes");  // the errors against the exact work shrink
    const double v = std::stod(rows[i][5]), e = std::stod(rows[i][6]);
    EXPECT_NEAR(e, std::abs(v - 1.8e-6) / 1.8e-6,
                1e-6 * e + 1e-15);  // the error column's definition
    EXPECT_GT(std::stol(rows[i][3]), 0);
    err.push_back(e);
    EXPECT_TRUE(fs::exists(out / ("run_" + std::to_string(i - 1)) / "summary.json"));
  }
  EXPECT_EQ(rows[1][1], "[1,1,25]");
  // the work error falls under refinement (measured 4.8e-4, 3.4e-4, 1.7e-4)
  EXPECT_LT(err[2], err[1]);
  EXPECT_LT(err[1], err[0]);
  // the study's own summary.json: the status, the runs' steps summed, the study as read
  std::ifstream in(out / "summary.json");
  ASSERT_TRUE(in.good());
  const auto sum = nlohmann::json::parse(in);
  EXPECT_EQ(sum.at("status"), "ok");
  EXPECT_EQ(sum.at("runs"), 3);
  EXPECT_TRUE(sum.at("failed_runs").empty());
  long steps = 0;
  for (size_t i = 1; i < rows.size(); ++i) steps += std::stol(rows[i][3]);
  EXPECT_EQ(sum.at("steps").get<long>(), steps);
  EXPECT_GT(sum.at("wall_time_s").get<double>(), 0.0);
  EXPECT_EQ(sum.at("ranks"), 1);
  EXPECT_EQ(sum.at("study").at("reference").at("value"), 1.8e-6);
}

TEST(Study, FinestAndRichardsonReferences) {
  const std::string f = write_study("rich.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,50]", "[1,1,100]", "[1,1,200]"]
  quantity: {column: external_work, at: final}
  reference: {type: richardson, order: 1, ratio: 2}
)");
  const fs::path out = kDir / "rich_out";
  ASSERT_EQ(grip::run_study(f, out.string(), true), 0);
  const auto rows = read_csv(out / "study.csv");
  ASSERT_EQ(rows.size(), 4u);
  // first order (the error halves): the extrapolation b + (b - a) lands near the exact value,
  // so the finest run's error against it is about its own error against 1.8e-6 (8.4e-5)
  const double a = std::stod(rows[2][5]), b = std::stod(rows[3][5]);
  const double ext = b + (b - a);
  EXPECT_LT(std::abs(ext - 1.8e-6) / 1.8e-6, 1e-5);
  EXPECT_NEAR(std::stod(rows[3][6]), std::abs(b - ext) / ext, 1e-9);
  // the differences 3.1e-10, 1.5e-10 shrink: converged; the observed order (one triple, at
  // the middle run) is within [0.5, 2] of the assumed 1 (measured 1.02)
  EXPECT_EQ(rows[1][8], "yes");
  EXPECT_EQ(rows[3][8], "yes");
  EXPECT_EQ(rows[1][7], "");
  EXPECT_NEAR(std::stod(rows[2][7]), 1.0, 0.1);
  EXPECT_EQ(rows[3][7], "");
}

// quantity.scale and quantity.name: the value is scale * (column - offset), named in the table
// and study.json; an analytic reference in the scaled units gives the errors of the unscaled
// study (the work in microjoules, less 0.1 uJ, against 1.7 uJ).
TEST(Study, ScaledQuantityHasTheErrorsOfTheColumn) {
  const std::string sweep = R"(  sweep:
    scene.mesh.cells: ["[1,1,25]", "[1,1,50]"]
)";
  const std::string plain = write_study("plain.yaml", sweep + R"(  quantity: {column: external_work}
  reference: {type: analytic, value: 1.8e-6}
)");
  const std::string scaled = write_study("scaled.yaml", sweep + R"q(  quantity:
    {column: external_work, scale: 1.0e6, offset: 1.0e-7, name: "work (uJ)"}
  reference: {type: analytic, value: 1.7}
)q");
  ASSERT_EQ(grip::run_study(plain, (kDir / "plain_out").string(), true), 0);
  ASSERT_EQ(grip::run_study(scaled, (kDir / "scaled_out").string(), true), 0);
  const auto a = read_csv(kDir / "plain_out" / "study.csv");
  const auto b = read_csv(kDir / "scaled_out" / "study.csv");
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(b[i][4], "work (uJ)");
    // 1e6 (W - 1e-7 J): the value column to its 12 printed digits
    EXPECT_NEAR(std::stod(b[i][5]), 1e6 * (std::stod(a[i][5]) - 1e-7), 1e-9);
    // |1e6 (W - 1e-7) - 1.7| / 1.7 = |W - 1.8e-6| / 1.7e-6: the plain error times 18/17
    EXPECT_NEAR(std::stod(b[i][6]), std::stod(a[i][6]) * 18.0 / 17.0, 1e-5 * std::stod(a[i][6]));
    EXPECT_GT(std::stod(a[i][6]), 1e-5);  // not vacuous: the errors are not zero
  }
  std::ifstream meta(kDir / "scaled_out" / "study.json");
  std::stringstream text;
  text << meta.rdbuf();
  const grip::Json m = grip::Json::parse(text.str());
  EXPECT_EQ(m.at("quantity"), "work (uJ)");
  EXPECT_EQ(m.at("column"), "external_work");
  EXPECT_EQ(m.at("scale"), 1.0e6);
}

// The coarsest mesh of the wave lies before the asymptotic range: the work changes by 2.4e-10
// from 25 to 50 cells and by 3.1e-10 from 50 to 100. Against the finest run that is not a
// converged series, and the study says so instead of reporting errors against it.
TEST(Study, NotConvergedSeriesHasNoErrors) {
  const std::string f = write_study("notconv.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,25]", "[1,1,50]", "[1,1,100]"]
  quantity: {column: external_work, at: final}
  reference: {type: finest}
)");
  const fs::path out = kDir / "notconv_out";
  testing::internal::CaptureStderr();
  ASSERT_EQ(grip::run_study(f, out.string(), true), 0);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("converged (all runs): no: the successive differences do not shrink at "
                         "run 1"),
            std::string::npos)
      << printed;
  EXPECT_NE(printed.find("NOT CONVERGED"), std::string::npos) << printed;
  const auto rows = read_csv(out / "study.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][6], "") << i;    // no error
    EXPECT_EQ(rows[i][8], "no") << i;  // converged
    EXPECT_EQ(rows[i][9], "ok") << i;  // every run finished
  }
  std::ifstream meta(out / "study.json");
  std::stringstream text;
  text << meta.rdbuf();
  const grip::Json m = grip::Json::parse(text.str());
  EXPECT_FALSE(m.at("errors_reported").get<bool>());
  EXPECT_EQ(m.at("reference").at("run"), 2);
  EXPECT_EQ(m.at("varying_keys"), grip::Json::parse(R"(["scene.mesh.cells"])"));
  // the plot shows the values instead of errors (scripts/plot_study)
  EXPECT_TRUE(fs::exists(out / "study.png"));
}

// Sweep values that are lists (as a YAML reader delivers `[[1,1,10], [1,1,20]]`) are the key's
// list value; a constant key is not among the keys that label the runs.
TEST(Study, ListValuesAndSeriesFromAStudyTree) {
  const grip::Json study = grip::Json::parse(std::string(R"({
    "scene": ")") + GRIP_SOURCE_DIR + R"(/inputs/studies/scenes/wave_1d.yaml",
    "sweep": {"scene.mesh.cells": [[1,1,10], [1,1,20], [1,1,40], [1,1,10], [1,1,20], [1,1,40]],
              "scene.element.formulation": ["reduced", "reduced", "reduced", "full", "full", "full"],
              "scene.time.end": [1.8e-3, 1.8e-3, 1.8e-3, 1.8e-3, 1.8e-3, 1.8e-3]},
    "series": "scene.element.formulation",
    "quantity": {"column": "external_work", "at": "final"},
    "reference": {"type": "analytic", "value": 1.8e-6, "order": 1, "ratio": 2}})");
  const fs::path out = kDir / "list_out";
  ASSERT_EQ(grip::run_study(study, "", out.string(), true), 0);
  const auto rows = read_csv(out / "study.csv");
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0][1], "scene.mesh.cells");
  EXPECT_EQ(rows[1][1], "[1,1,10]");
  EXPECT_EQ(rows[6][1], "[1,1,40]");
  EXPECT_EQ(rows[4][2], "full");
  // the run's resolved scene carries the list value
  for (int i : {0, 5}) {
    std::ifstream in(out / ("run_" + std::to_string(i)) / "summary.json");
    std::stringstream text;
    text << in.rdbuf();
    const grip::Json s = grip::Json::parse(text.str());
    EXPECT_EQ(s.at("scene").at("mesh").at("cells"),
              grip::Json::parse(i == 0 ? "[1,1,10]" : "[1,1,40]"))
        << i;
  }
  std::ifstream meta(out / "study.json");
  std::stringstream text;
  text << meta.rdbuf();
  const grip::Json m = grip::Json::parse(text.str());
  EXPECT_EQ(m.at("varying_keys"),
            grip::Json::parse(R"(["scene.mesh.cells", "scene.element.formulation"])"));
  ASSERT_EQ(m.at("convergence").size(), 2u);  // one verdict per formulation
  EXPECT_EQ(m.at("convergence")[0].at("series"), "scene.element.formulation=reduced");
  EXPECT_EQ(m.at("convergence")[1].at("runs"), grip::Json::parse("[3, 4, 5]"));
}

// sweep_variant: texts are --set values, anything else is set as it is
TEST(Study, SweepVariantSetsJsonValues) {
  const grip::Json scene = grip::Json::parse(R"({"mesh": {"cells": [1, 1, 1]}, "time": {}})");
  const grip::Json sweep = grip::Json::parse(R"({
    "scene.mesh.cells": [[2, 3, 4], "[5,6,7]"],
    "scene.table.points": [[[0, 1.5], [2, 3]], [[0, 1]]],
    "scene.time": [{"end": 1e-3}, {"end": 2e-3}],
    "scene.friction.mu0": [0.5, "0.6"]})");
  const grip::Json a = grip::sweep_variant(scene, sweep, 0);
  EXPECT_EQ(a.at("mesh").at("cells"), grip::Json::parse("[2, 3, 4]"));
  EXPECT_TRUE(a.at("mesh").at("cells")[0].is_number_integer());
  // a nested list keeps its nesting; a list of integers and reals becomes reals
  ASSERT_EQ(a.at("table").at("points").size(), 2u);
  EXPECT_TRUE(a.at("table").at("points")[0][0].is_number_float());
  EXPECT_DOUBLE_EQ(a.at("table").at("points")[0][1].get<double>(), 1.5);
  EXPECT_TRUE(a.at("table").at("points")[1][0].is_number_integer());
  EXPECT_EQ(a.at("time").at("end"), 1e-3);
  EXPECT_EQ(a.at("friction").at("mu0"), 0.5);
  const grip::Json b = grip::sweep_variant(scene, sweep, 1);
  EXPECT_EQ(b.at("mesh").at("cells"), grip::Json::parse("[5, 6, 7]"));
  EXPECT_EQ(b.at("friction").at("mu0"), 0.6);
  EXPECT_EQ(b.at("time").at("end"), 2e-3);
  // a key through a value is an input error naming it
  try {
    grip::sweep_variant(scene, grip::Json::parse(R"({"scene.mesh.cells.x": [[1]]})"), 0);
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "study.sweep.scene.mesh.cells.x: scene.mesh.cells is a value, not a map");
  }
}

TEST(Study, InputErrorsNameTheKey) {
  EXPECT_EQ(input_error(write_study("e1.yaml", "  quantity: {column: time}\n")),
            "study.sweep: required (a map of scene keys to lists of values)");
  EXPECT_EQ(input_error(write_study("e2.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
    scene.time.dt_safety: [0.9, 0.5]
  quantity: {column: time}
)")),
            "study.sweep.scene.time.dt_safety: 2 values, but the first swept key has 1 (the keys "
            "are swept together, run i takes value i of each)");
  EXPECT_EQ(input_error(write_study("e3.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time, at: median}
)")),
            "study.quantity.at: must be one of final, mean, max, min (got 'median')");
  EXPECT_EQ(input_error(write_study("e4.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time}
  reference: {type: analytic}
)")),
            "study.reference.value: required");
  EXPECT_EQ(input_error(write_study("e5.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time}
  colour: blue
)")),
            "study.colour: unknown key (expected one of: title, scene, sweep, series, quantity, "
            "reference, output)");
  EXPECT_EQ(input_error(write_study("e7.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  series: scene.time.end
  quantity: {column: time}
)")),
            "study.series: must be one of the swept keys (got 'scene.time.end')");
  EXPECT_EQ(input_error(write_study("e8.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time}
  reference: {type: finest, order: 2}
)")),
            "study.reference.ratio: required with order (the observed order needs both)");
  EXPECT_EQ(input_error(write_study("e8b.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time}
  reference: {type: finest, uncertainty: 0.01}
)")),
            "study.reference.uncertainty: only with type analytic (the uncertainty of a given "
            "value)");
  EXPECT_EQ(input_error(write_study("e8c.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time}
  reference: {type: analytic, value: 1, uncertainty: -0.01}
)")),
            "study.reference.uncertainty: must be >= 0 (relative)");
  EXPECT_EQ(input_error(write_study("e9.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time, scale: 0}
)")),
            "study.quantity.scale: must not be 0");
  EXPECT_EQ(input_error(write_study("e10.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time, scale: big}
)")),
            "study.quantity.scale: must be a number (got 'big')");
  EXPECT_EQ(input_error(write_study("e11.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time, name: 12}
)")),
            "study.quantity.name: must be a non-empty text (got 12)");
  EXPECT_EQ(input_error(write_study("e12.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {column: time, factor: 2}
)")),
            "study.quantity.factor: unknown key (expected one of: column, probe, at, from, to, "
            "offset, scale, name)");
  EXPECT_EQ(input_error(write_study("e13.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {probe: tip, column: internal_energy}
)")),
            "study.quantity.column: 'internal_energy' is not a probe value (with quantity.probe: "
            "ux, uy, uz, vx, vy, vz, contact_pressure, slip_rate, surface_temperature)");
  EXPECT_EQ(input_error(write_study("e14.yaml", R"(  sweep:
    scene.mesh.cells: ["[1,1,10]"]
  quantity: {probe: 3, column: uz}
)")),
            "study.quantity.probe: must be the name of a probe of scene.output.probes (got 3)");
  // a swept value the scene schema refuses stops the study before any run
  const std::string bad = write_study("e6.yaml", R"(  sweep:
    scene.time.dt_safety: [0.5, 2.0]
  quantity: {column: time}
)");
  try {
    grip::run_study(bad, (kDir / "e6_out").string(), true);
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("study run 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.time.dt_safety"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(kDir / "e6_out" / "run_0"));
}

// quantity.probe: the quantity is one of a probe's values, averaged over the probe's nodes. The
// bar's driven end moves at 0.01 m/s exactly, so the mean uz of its 4 nodes at the end is
// 0.01 t_end to rounding, and a `mean` over a window is 0.01 times the mean time of its rows;
// the far end is at rest until the wave arrives (c = 100 m/s over 0.1 m: 1 ms) and has moved
// by 0.01 (t_end - 1 ms) at the end. An unknown probe is an input error naming the key.
TEST(Study, ProbeQuantityIsTheMeanOverTheProbesNodes) {
  const std::string sweep = R"(  sweep:
    scene.mesh.cells: ["[1,1,50]", "[1,1,100]"]
    scene.output.probes: [&p {base: {nodes: bottom}, far_end: {at: [0, 0, 0.1]}}, *p]
)";
  const std::string base =
      write_study("probe_base.yaml", sweep + R"(  quantity: {probe: base, column: uz}
  reference: {type: analytic, value: 1.8e-5}
)");
  ASSERT_EQ(grip::run_study(base, (kDir / "probe_base_out").string(), true), 0);
  const auto a = read_csv(kDir / "probe_base_out" / "study.csv");
  ASSERT_EQ(a.size(), 3u);
  for (size_t i = 1; i < 3; ++i) {
    EXPECT_EQ(a[i][5], "base.uz");  // label, the two swept keys, wall_time_s, steps, quantity
    // the driven end: a prescribed velocity, exact to the rounding of t (1e-12 of the value)
    EXPECT_NEAR(std::stod(a[i][6]), 1.8e-5, 1e-12 * 1.8e-5) << a[i][0];
  }
  // a mean over the window [0.5, 1.5] ms of the far end, against the rows of probes.csv
  const std::string far = write_study(
      "probe_far.yaml",
      sweep +
          R"(  quantity: {probe: far_end, column: uz, at: mean, from: 5.0e-4, to: 1.5e-3, name: far uz}
)");
  ASSERT_EQ(grip::run_study(far, (kDir / "probe_far_out").string(), true), 0);
  const auto b = read_csv(kDir / "probe_far_out" / "study.csv");
  ASSERT_EQ(b.size(), 3u);
  for (size_t i = 1; i < 3; ++i) {
    const auto rows =
        read_csv(kDir / "probe_far_out" / ("run_" + std::to_string(i - 1)) / "probes.csv");
    double sum = 0;
    int m = 0;
    for (size_t q = 1; q < rows.size(); ++q) {
      const double t = std::stod(rows[q][0]);
      if (rows[q][1] != "far_end" || t < 5e-4 || t > 1.5e-3) continue;
      sum += std::stod(rows[q][5]);
      ++m;
    }
    ASSERT_GT(m, 50);          // a row at the first step past each 1e-5 s: 74 of them
    EXPECT_GT(sum / m, 1e-7);  // not vacuous: the wave has reached the far end in the window
    // probes.csv prints 12 digits; the study's value is the mean of the unrounded values
    EXPECT_NEAR(std::stod(b[i][6]), sum / m, 1e-10 * std::abs(sum / m)) << b[i][0];
  }
  const std::string unknown =
      write_study("probe_unknown.yaml", sweep + R"(  quantity: {probe: tip, column: uz}
)");
  try {
    grip::run_study(unknown, (kDir / "probe_unknown_out").string(), true);
    ADD_FAILURE() << "no error";
  } catch (const grip::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "study.quantity.probe: 'tip' is not a probe of the scene (scene.output.probes)");
  }
}
