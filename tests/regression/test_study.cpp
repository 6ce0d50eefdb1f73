// Requirement: `grip study` sweeps a key of a scene, takes the error of a
// history quantity against an analytic value, the finest run or its Richardson extrapolation,
// and writes study.csv (label, swept keys, wall_time_s, steps, quantity, value, error, status);
// bad study files are input errors naming the key. The scene: the 1-D wave of
// inputs/studies/scenes/wave_1d.yaml, whose drive does the work rho c A v0^2 t exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/study.hpp"
#include "common/error.hpp"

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
      "label", "scene.mesh.cells", "wall_time_s", "steps", "quantity", "value", "error", "status"};
  EXPECT_EQ(rows[0], header);
  std::vector<double> err;
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][0], "run_" + std::to_string(i - 1));
    EXPECT_EQ(rows[i][4], "external_work");
    EXPECT_EQ(rows[i][7], "ok");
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
            "study.colour: unknown key (expected one of: title, scene, sweep, quantity, "
            "reference, output)");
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
