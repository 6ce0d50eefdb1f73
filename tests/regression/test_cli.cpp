// Regression tests of the grip command line and its output files, running the real
// executable: exit codes 0 / 2 / 3, one line on stderr for a failed run, summary.json with the
// status, the output files of a short block_compress run with every base history column and
// field, no temporaries left, and no progress line when stderr is not a terminal.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/simulation.hpp"
#include "fmt/format.h"
#include "input/json_tree.hpp"
#include "input/schema.hpp"
#include "nlohmann/json.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kGrip = GRIP_BINARY_DIR "/grip";
const std::string kExample = GRIP_SOURCE_DIR "/inputs/examples/block_compress.yaml";

/// A fresh directory for one test: <build>/test_tmp/cli/<name>.
fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(GRIP_BINARY_DIR) / "test_tmp" / "cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct GripRun {
  int rc = -1;
  std::string out, err;
};

/// Runs `grip ARGS` in `cwd` with stdin from /dev/null and stdout, stderr to files (so neither
/// is a terminal). ARGS is inserted in a shell command line as is.
GripRun grip(const fs::path& cwd, const std::string& args) {
  const fs::path out = cwd / "stdout.txt", err = cwd / "stderr.txt";
  const std::string cmd = "cd '" + cwd.string() + "' && '" + kGrip + "' " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "' < /dev/null";
  const int status = std::system(cmd.c_str());
  GripRun r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);  // throws (and fails the test) on invalid JSON
}

// history.csv as a header and rows of numbers
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};
Csv read_csv(const fs::path& p) {
  Csv c;
  const auto lines = lines_of(slurp(p));
  if (lines.empty()) return c;
  std::stringstream h(lines[0]);
  for (std::string f; std::getline(h, f, ',');) c.header.push_back(f);
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    std::stringstream r(lines[i]);
    for (std::string f; std::getline(r, f, ',');) row.push_back(std::strtod(f.c_str(), nullptr));
    c.rows.push_back(row);
  }
  return c;
}

/// Files under dir whose name ends in ".tmp".
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.size() >= 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) t.push_back(e.path().string());
  }
  return t;
}

/// The example scene resolved, with overrides, as summary.json should store it.
nlohmann::json resolved_example(const std::vector<std::string>& sets) {
  grip::Json s = grip::read_scene_file(kExample);
  for (const auto& a : sets) grip::apply_override(s, a);
  return nlohmann::json::parse(grip::resolve_scene(s).dump());
}

// ---------------------------------------------------------------------------------------------

TEST(Cli, Version) {
  const auto dir = test_dir("version");
  const GripRun r = grip(dir, "--version");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, std::string("grip ") + GRIP_VERSION + "\n");
}

TEST(Cli, SchemaPrintsTheReference) {
  const auto dir = test_dir("schema");
  const GripRun r = grip(dir, "schema");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, grip::schema_markdown(grip::scene_schema(), "scene"));
  EXPECT_EQ(r.out.rfind("# Scene input reference", 0), 0u);
  EXPECT_EQ(r.err, "");
}

TEST(Cli, CheckPrintsTheResolvedSceneAndRunsNothing) {
  const auto dir = test_dir("check_ok");
  const GripRun r = grip(dir, "check '" + kExample + "'");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json printed;
  ASSERT_NO_THROW(printed = nlohmann::json::parse(r.out)) << r.out;
  ASSERT_TRUE(printed.contains("scene"));
  EXPECT_EQ(printed.at("scene"), resolved_example({}));
  EXPECT_EQ(printed.at("scene").at("mesh").at("z_grading"), 1.0);  // a default, filled in
  // nothing but the two captured streams was written
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += (void(e), 1);
  EXPECT_EQ(files, 2);
  // --set is applied by check too
  const GripRun s = grip(dir, "check '" + kExample + "' --set scene.mesh.cells=[12,6,16]");
  ASSERT_EQ(s.rc, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out).at("scene").at("mesh").at("cells"),
            nlohmann::json::array({12, 6, 16}));
}

TEST(Cli, CheckOfABadSceneExits2WithOneLine) {
  const auto dir = test_dir("check_bad");
  std::ofstream(dir / "bad.yaml") << "scene:\n  material:\n    density: -1\n";
  GripRun r = grip(dir, "check bad.yaml");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "input error: scene.material.density: must be > 0 (got -1)\n");
  EXPECT_EQ(r.out, "");

  r = grip(dir, "check '" + kExample + "' --set scene.time.dt_safety=2");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "input error: scene.time.dt_safety: must be in (0, 1] (got 2)\n");

  r = grip(dir, "check missing.yaml");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "input error: missing.yaml: cannot open scene file (no such file?)\n");
}

TEST(Cli, UsageErrorsExit2) {
  const auto dir = test_dir("usage");
  GripRun r = grip(dir, "");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("A subcommand is required"), std::string::npos) << r.err;
  r = grip(dir, "run");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("FILE is required"), std::string::npos) << r.err;
  // a run without a scene leaves its status where such a run writes: the default directory
  EXPECT_EQ(read_json(dir / "out" / "summary.json").at("status"), "input_error");
  fs::remove_all(dir / "out");
  r = grip(dir, "check '" + kExample + "' --bogus");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  // check writes no output, so no summary either
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, CommandLineThatDoesNotParseWritesTheStatus) {
  // run and study always leave summary.json on a non-zero exit, even when the parser refused
  // the command line: in --output, else where the scene (or study) would have written
  const auto dir = test_dir("unparsed");
  GripRun r = grip(dir, "run '" + kExample + "' --bogus --output o1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  auto s = read_json(dir / "o1" / "summary.json");
  EXPECT_EQ(s.at("status"), "input_error");
  EXPECT_NE(s.at("message").get<std::string>().find("--bogus"), std::string::npos);
  EXPECT_EQ(s.at("ranks"), 1);
  r = grip(dir, "run --output=o2 '" + kExample + "' extra");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(read_json(dir / "o2" / "summary.json").at("status"), "input_error");
  // without --output: the scene's directory, after the --set overrides that read
  r = grip(dir, "run '" + kExample + "' --set scene.output.directory=o3 --bogus");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(read_json(dir / "o3" / "summary.json").at("status"), "input_error");
  std::ofstream(dir / "study.yaml") << "study:\n  scene: x.yaml\n  output: o4\n";
  r = grip(dir, "study study.yaml --bogus");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(read_json(dir / "o4" / "summary.json").at("status"), "input_error");
}

TEST(Cli, RunWithABadValueExits2AndWritesTheStatus) {
  const auto dir = test_dir("run_bad_value");
  const GripRun r =
      grip(dir, "run '" + kExample + "' --output out --set scene.material.density=-1");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "input error: scene.material.density: must be > 0 (got -1)\n");
  ASSERT_TRUE(fs::exists(dir / "out" / "summary.json"));
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "input_error");
  EXPECT_EQ(s.at("message"), "scene.material.density: must be > 0 (got -1)");
  EXPECT_TRUE(temporaries(dir).empty());
}

TEST(Cli, RunWithAMissingFileExits2AndWritesTheStatus) {
  const auto dir = test_dir("run_missing_file");
  const GripRun r = grip(dir, "run nothing_here.yaml --output out");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err, "input error: nothing_here.yaml: cannot open scene file (no such file?)\n");
  ASSERT_TRUE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_EQ(read_json(dir / "out" / "summary.json").at("status"), "input_error");
}

TEST(Cli, RunWithAnUnknownNodeSetExits2AndWritesTheStatus) {
  // found while assembling, after the output directory is known: the full summary is written
  const auto dir = test_dir("run_unknown_set");
  const GripRun r =
      grip(dir, "run '" + kExample + "' --output out --set scene.constraints.base.nodes=floor");
  EXPECT_EQ(r.rc, 2);
  const std::string msg =
      "scene.constraints.base.nodes: unknown node set 'floor' (the mesh has: all, bottom, sides, "
      "top, "
      "xmax, xmin, ymax, ymin)";
  EXPECT_EQ(r.err, "input error: " + msg + "\n");
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "input_error");
  EXPECT_EQ(s.at("message"), msg);
  // the stored scene says where its output went (--output overrides output.directory)
  auto expect_scene = resolved_example({"scene.constraints.base.nodes=floor"});
  expect_scene["output"]["directory"] = "out";
  EXPECT_EQ(s.at("scene"), expect_scene);
  EXPECT_FALSE(fs::exists(dir / "out" / "history.csv"));
}

TEST(Cli, ShortRunWritesEveryOutput) {
  const auto dir = test_dir("run_ok");
  const GripRun r = grip(dir, "run '" + kExample + "' --output out --set scene.time.end=0.0005");
  ASSERT_EQ(r.rc, 0) << r.err;
  const fs::path out = dir / "out";

  // stderr: the closing line only, no progress line (stderr is a file, not a terminal)
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("ETA"), std::string::npos) << r.err;
  const auto err_lines = lines_of(r.err);
  ASSERT_EQ(err_lines.size(), 1u) << r.err;
  EXPECT_EQ(err_lines[0].rfind("grip: ", 0), 0u) << r.err;
  EXPECT_NE(err_lines[0].find("output in out"), std::string::npos) << r.err;

  // history.csv: every base column, rows up to time.end
  ASSERT_TRUE(fs::exists(out / "history.csv"));
  const Csv h = read_csv(out / "history.csv");
  for (const char* c :
       {"time", "kinetic_energy", "internal_energy", "external_work", "frictional_dissipation",
        "viscous_dissipation", "contact_energy", "energy_error", "normal_force", "friction_force_x",
        "friction_force_y", "friction_force_z", "mu_eff", "contact_area", "max_contact_pressure",
        "mean_contact_temperature", "max_surface_temperature", "heat_into_body", "heat_to_road"})
    EXPECT_GE(h.col(c), 0) << "history.csv has no column " << c;
  ASSERT_GE(h.rows.size(), 2u);
  for (const auto& row : h.rows) ASSERT_EQ(row.size(), h.header.size());
  EXPECT_EQ(h.rows.front()[h.col("time")], 0.0);
  EXPECT_NEAR(h.rows.back()[h.col("time")], 0.0005, 1e-15);

  // fields: HDF5 file and an XDMF index naming every field of the output contract
  ASSERT_TRUE(fs::exists(out / "fields.h5"));
  EXPECT_EQ(slurp(out / "fields.h5").substr(0, 8), std::string("\x89HDF\r\n\x1a\n", 8));
  ASSERT_TRUE(fs::exists(out / "fields.xdmf"));
  const std::string xdmf = slurp(out / "fields.xdmf");
  EXPECT_NE(xdmf.find("<Xdmf"), std::string::npos);
  for (const char* f :
       {"displacement", "velocity", "contact_status", "contact_pressure", "contact_area",
        "contact_pressure_nodal", "contact_area_nodal", "friction_coefficient", "slip_rate",
        "surface_temperature", "frictional_energy", "frictional_energy_density", "road_facing_area",
        "stress", "strain_energy_density"})
    EXPECT_NE(xdmf.find(std::string("Attribute Name=\"") + f + "\""), std::string::npos)
        << "fields.xdmf has no field " << f;

  // summary.json
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const auto s = read_json(out / "summary.json");
  EXPECT_EQ(s.at("status"), "ok");
  ASSERT_TRUE(s.at("steps").is_number_integer());
  EXPECT_GT(s.at("steps").get<int>(), 0);
  EXPECT_GT(s.at("wall_time_s").get<double>(), 0.0);
  EXPECT_GT(s.at("dt").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(s.at("dt").get<double>(), h.rows.front()[h.col("dt")]);
  EXPECT_EQ(s.at("ranks"), 1);
  ASSERT_TRUE(s.at("max_energy_error").is_number());
  EXPECT_GE(s.at("max_energy_error").get<double>(), 0.0);
  EXPECT_LT(s.at("max_energy_error").get<double>(), 0.5);  // under the watchdog
  ASSERT_TRUE(s.at("final").is_object());
  const auto& fin = s.at("final");
  EXPECT_EQ(fin.size(), h.header.size());
  for (size_t i = 0; i < h.header.size(); ++i) {
    ASSERT_TRUE(fin.contains(h.header[i])) << h.header[i];
    EXPECT_DOUBLE_EQ(fin.at(h.header[i]).get<double>(), h.rows.back()[i]) << h.header[i];
  }
  EXPECT_EQ(s.at("steps").get<int>(), static_cast<int>(fin.at("step").get<double>()));
  auto expect_scene = resolved_example({"scene.time.end=0.0005"});
  expect_scene["output"]["directory"] = "out";
  EXPECT_EQ(s.at("scene"), expect_scene);

  // a finished run leaves no temporaries, and wrote only into its output directory
  EXPECT_TRUE(temporaries(dir).empty());
  EXPECT_FALSE(fs::exists(dir / "out" / "block_compress"));
}

TEST(Cli, InvertedElementExits3AndNamesTheCause) {
  // 1 MN on the plate at once: the top layer is crushed in the first step
  const auto dir = test_dir("run_inverted");
  const GripRun r =
      grip(dir, "run '" + kExample +
                    "' --output out --set 'scene.constraints.top_plate.force=[0,0,-1e6]'"
                    " --set scene.constraints.top_plate.amplitude.type=constant");
  EXPECT_EQ(r.rc, 3) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("numerical failure: element ", 0), 0u) << r.err;
  EXPECT_NE(lines[0].find(" inverted (J = "), std::string::npos) << r.err;
  EXPECT_NE(lines[0].find(" at step "), std::string::npos) << r.err;
  EXPECT_NE(lines[0].find(", t = "), std::string::npos) << r.err;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "numerical_failure");
  EXPECT_EQ("numerical failure: " + s.at("message").get<std::string>(), lines[0]);
  EXPECT_GT(s.at("steps").get<int>(), 0);
  EXPECT_TRUE(temporaries(dir).empty());
}

TEST(Cli, FixedStepAboveTheStableStepBlowsUp) {
  // time.dt = 1e-4 s is ten times block_compress's stable step: it is allowed, warned about,
  // and the run stops at the first inverted element
  const auto dir = test_dir("run_dt");
  const GripRun r = grip(dir, "run '" + kExample + "' --output out --set scene.time.dt=1e-4");
  EXPECT_EQ(r.rc, 3) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().rfind("warning: scene.time.dt = 0.0001 s is above the stable step", 0),
            0u)
      << r.err;
  EXPECT_EQ(lines.back().rfind("numerical failure: element ", 0), 0u) << r.err;
  EXPECT_NE(lines.back().find(" inverted "), std::string::npos) << r.err;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "numerical_failure");
  EXPECT_EQ("numerical failure: " + s.at("message").get<std::string>(), lines.back());
  // grip.log has the warning and closes with the status and the message
  const auto log = lines_of(slurp(dir / "out" / "grip.log"));
  ASSERT_FALSE(log.empty());
  EXPECT_NE(slurp(dir / "out" / "grip.log").find("] warning: scene.time.dt = 0.0001 s is above"),
            std::string::npos);
  EXPECT_NE(log.back().find("] finished: status numerical_failure, "), std::string::npos)
      << log.back();
  EXPECT_NE(log.back().find(s.at("message").get<std::string>()), std::string::npos) << log.back();
}

// A run whose stdout and stderr are files (a batch job) prints a progress line at every tenth
// of time.end on stdout, and writes grip.log: the start, the resolved scene, the same progress
// lines, and the closing line with the status, steps and wall time.
TEST(Cli, BatchRunPrintsProgressLinesAndWritesTheLog) {
  const auto dir = test_dir("run_batch");
  const GripRun r = grip(dir, "run '" + kExample + "' --output out --set scene.time.end=0.0005");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto out = lines_of(r.out);
  // 0 %, 10 %, ..., 100 %: one line per tenth reached (the run takes far less than 30 s)
  ASSERT_EQ(out.size(), 11u) << r.out;
  for (size_t i = 0; i < out.size(); ++i) {
    const std::string& l = out[i];
    ASSERT_EQ(l.rfind("step ", 0), 0u) << l;
    const double t = std::stod(l.substr(l.find(" t ") + 3));
    EXPECT_EQ(static_cast<size_t>(std::floor(10 * t / 0.0005 * (1 + 1e-12))), i) << l;
    EXPECT_NE(l.find(" s of 5.0000e-04 s ("), std::string::npos) << l;
    EXPECT_NE(l.find(" ETA "), std::string::npos) << l;
  }
  const auto s = read_json(dir / "out" / "summary.json");
  const std::string text = slurp(dir / "out" / "grip.log");
  const auto log = lines_of(text);
  ASSERT_GE(log.size(), 3u);
  EXPECT_NE(log[0].find("] grip " GRIP_VERSION ": new run on 1 rank, output in out"),
            std::string::npos)
      << log[0];
  EXPECT_NE(log[1].find("] resolved scene:"), std::string::npos) << log[1];
  // the resolved scene, as summary.json stores it
  const size_t open = text.find("\n{\n"), close = text.find("\n}\n");
  ASSERT_NE(open, std::string::npos);
  ASSERT_NE(close, std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text.substr(open + 1, close - open + 1)).at("scene"),
            s.at("scene"));
  // every progress line of stdout, in order, after its time stamp
  std::vector<std::string> logged;
  for (const auto& l : log)
    if (l.find("] step ") != std::string::npos) logged.push_back(l.substr(l.find("] step ") + 2));
  EXPECT_EQ(logged, out);
  const std::string closing = fmt::format(
      "] finished: status ok, {} steps, t = 0.0005 s, wall time ", s.at("steps").get<int>());
  EXPECT_NE(log.back().find(closing), std::string::npos) << log.back();
}

// Between two tenths of time.end, a progress line comes when progress_seconds (30 s) have passed
// since the last one: with 0 s, at every step.
TEST(Cli, ProgressLineAfterTheWallInterval) {
  const auto dir = test_dir("progress_wall");
  grip::Json s = grip::read_scene_file(kExample);
  grip::apply_override(s, "scene.time.end=0.002");
  const grip::Json scene = grip::resolve_scene(s);
  auto progress_lines = [&](double seconds, int& steps) {
    grip::RunOptions o;
    o.output_dir = (dir / "out").string();
    o.progress_seconds = seconds;
    steps = grip::run_scene(scene, o).steps;
    int n = 0;
    for (const auto& l : lines_of(slurp(dir / "out" / "grip.log")))
      n += l.find("] step ") != std::string::npos;
    return n;
  };
  int steps = 0;
  EXPECT_EQ(progress_lines(30, steps), 11);
  EXPECT_EQ(progress_lines(0, steps), steps + 1);  // steps 0 ... steps
  EXPECT_GT(steps, 100);
}

TEST(Cli, EnergyWatchdogExits3) {
  const auto dir = test_dir("run_watchdog");
  const GripRun r =
      grip(dir, "run '" + kExample + "' --output out --set scene.watchdog.energy_error=1e-6");
  EXPECT_EQ(r.rc, 3) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("numerical failure: energy balance error ", 0), 0u) << r.err;
  EXPECT_NE(lines[0].find("above scene.watchdog.energy_error = 1e-06"), std::string::npos) << r.err;
  EXPECT_EQ(read_json(dir / "out" / "summary.json").at("status"), "numerical_failure");
}

// The thermal model's inputs that cannot work are input errors, those that run but miss what
// the user asked for warn: the heated strip (4 x 4 x 1, 20 ms, kappa = 1.2e-7 m^2/s, so heat
// diffuses d = sqrt(kappa 0.02 s) = 49 um deep in the run)
TEST(Cli, ThermalInputsThatCannotWork) {
  const auto dir = test_dir("thermal_inputs");
  const std::string strip =
      "check '" + std::string(GRIP_SOURCE_DIR) + "/inputs/studies/scenes/heated_strip.yaml' ";
  GripRun r = grip(dir, strip);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;  // 40 cells, grading 1.1
  // 5 cells of grading 1.2 over 1 mm: the first is 134 um thick, the heated layer 49 um
  r = grip(dir, strip + "--set 'scene.thermal.columns={cells: 5, depth: 0.001, grading: 1.2}'");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("warning: scene.thermal.columns: the cell at the depth heat diffuses in "
                       "the run, sqrt(kappa time.end) = 4.89e-05 m, is 0.000134 m thick"),
            std::string::npos)
      << r.err;
  r = grip(dir, strip + "--set scene.thermal.road_temperature=350");
  EXPECT_NE(r.err.find("warning: scene.thermal.road_temperature: ignored with "
                       "scene.thermal.road_conductance = 0"),
            std::string::npos)
      << r.err;
  r = grip(dir, strip + "--set scene.thermal.coupling_interval=0.015");
  EXPECT_NE(r.err.find("warning: scene.thermal.coupling_interval = 0.015 s is more than half of "
                       "time.end"),
            std::string::npos)
      << r.err;
  r = grip(dir, strip + "--set scene.thermal.initial_temperature=1500");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err,
            "input error: scene.thermal.initial_temperature: 1500 K is not below "
            "scene.watchdog.max_temperature = 1000 K (the run would stop at its first sync)\n");
  r = grip(dir, strip + "--set 'scene.thermal.columns={cells: 30, grading: 10}'");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("input error: scene.thermal.columns: grading^(cells - 1) = 1e+29 is above "
                        "1e12",
                        0),
            0u)
      << r.err;
}

TEST(Cli, MaxStepsExits3) {
  const auto dir = test_dir("run_max_steps");
  const GripRun r = grip(dir, "run '" + kExample + "' --output out --set scene.time.max_steps=10");
  EXPECT_EQ(r.rc, 3) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("numerical failure: scene.time.max_steps = 10 reached at t = ", 0), 0u)
      << r.err;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "numerical_failure");
  EXPECT_EQ(s.at("steps"), 10);
}

}  // namespace

namespace {

// `grip check` builds the scene as `grip run` does, short of stepping: every input error that a
// run raises before its first step, check raises with the same line and exit code 2.
TEST(Cli, CheckRefusesWhatRunRefuses) {
  const auto dir = test_dir("check_like_run");
  {
    std::ofstream s(dir / "base.yaml");
    s << "scene:\n"
         "  mesh: {size: [0.02, 0.02, 0.01], cells: [4, 4, 2]}\n"
         "  material: {model: neo_hookean, C10: 0.5e6, bulk_modulus: 50.0e6}\n"
         "  constraints:\n"
         "    plate: {nodes: top, type: rigid_plate, force: [0, 0, -100.0], fixed: [x, y]}\n"
         "  rigid_surfaces:\n"
         "    road: {type: plane}\n"
         "  contact: {slave: [bottom], master: road}\n"
         "  time: {end: 0.001}\n"
         "  output: {directory: out}\n";
    std::ofstream t(dir / "bad_table.csv");
    t << "log10_v,280,320\n-2,-0.5,0.7\n0,0.9,1.3\n";
  }
  const std::string table = " --set scene.contact.friction.rate_temperature.model=table";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set scene.contact.master=raod",
       "scene.contact.master: unknown rigid surface 'raod' (scene.rigid_surfaces has: road)"},
      {"--set scene.constraints.plate.nodes=topp",
       "scene.constraints.plate.nodes: unknown node set"},
      {"--set scene.constraints.plate.amplitude.type=smooth_step",
       "scene.constraints.plate.amplitude.end: must be > start (0) for a smooth_step amplitude "
       "(got 0)"},
      {"--set scene.mesh.generator=tapered_block",
       "scene.mesh.top_size: required for generator tapered_block"},
      {"--set scene.material.model=linear_elastic",
       "scene.material.E: required for model linear_elastic"},
      {table, "scene.contact.friction.rate_temperature.file: required for model table"},
      {table + " --set scene.contact.friction.rate_temperature.file=none.csv",
       "scene.contact.friction.rate_temperature.file: cannot open friction table '" +
           (dir / "none.csv").string() + "'"},
      {table + " --set scene.contact.friction.rate_temperature.file=bad_table.csv",
       "scene.contact.friction.rate_temperature.file: " + (dir / "bad_table.csv").string() +
           ":2: f must be > 0 (got -0.5 at log10 v = -2, T = 280 K)"},
      {"--set scene.mesh.generator=gmsh --set scene.mesh.file=none.msh",
       "scene.mesh.file: cannot open mesh file '" + (dir / "none.msh").string() + "'"},
      {"--set scene.loads.p.surface=roof --set scene.loads.p.value=1e5",
       "scene.loads.p.surface: unknown surface 'roof'"},
      {"--set scene.rigid_bodies.hub.nodes=top",
       "scene.rigid_bodies.hub.nodes: node 50 is also held by scene.constraints.plate"},
      {"--set scene.output.probes.p.nodes=topp",
       "scene.output.probes.p.nodes: unknown node set 'topp' (the mesh has: all, bottom,"},
      {"--set scene.output.probes.p.nodes=top --set scene.output.probes.p.at=[0,0,0]",
       "scene.output.probes.p: give either nodes (a node set: every node of it) or at"},
      {"--set scene.membranes.belt.surface=roof --set scene.membranes.belt.layers.a.stiffness=1e6",
       "scene.membranes.belt.surface: unknown surface 'roof'"},
      {"--set scene.membranes.belt.surface=top",
       "scene.membranes.belt.layers: a membrane needs at least one cord layer"},
      {"--set scene.membranes.belt.surface=top --set scene.membranes.belt.layers.a.stiffness=1e6 "
       "--set scene.membranes.belt.direction=[0,0,1]",
       "scene.membranes.belt: the reference direction is normal to quad 0"},
      {"--set scene.output.fields=[displacement,stres]",
       "scene.output.fields[1]: must be one of displacement | velocity |"},
  };
  // the output choices are accepted by check
  const GripRun ok = grip(dir,
                          "check base.yaml --set scene.output.probes.p.at=[0,0,0] --set "
                          "scene.output.probes.q.nodes=bottom --set scene.output.exact_times=true "
                          "--set scene.output.fields=[displacement,contact_pressure]");
  EXPECT_EQ(ok.rc, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"exact_times\": true"), std::string::npos) << ok.out;
  for (const auto& [args, message] : cases) {
    const GripRun c = grip(dir, "check base.yaml " + args);
    const GripRun r = grip(dir, "run base.yaml " + args);
    EXPECT_EQ(c.rc, 2) << args;
    EXPECT_EQ(r.rc, 2) << args;
    EXPECT_EQ(c.err, r.err) << args;
    EXPECT_EQ(c.err.rfind("input error: " + message, 0), 0u) << args << ": " << c.err;
    EXPECT_EQ(lines_of(c.err).size(), 1u) << c.err;
    EXPECT_TRUE(c.out.empty()) << args;
  }
}

// Keys that the scene's choices ignore, a run of a few steps and a body in millimetres warn,
// from check and run alike, and summary.json lists the warnings.
TEST(Cli, IgnoredKeysAndOddScenesWarn) {
  const auto dir = test_dir("warnings");
  {
    std::ofstream s(dir / "w.yaml");
    s << "scene:\n"
         "  mesh: {size: [0.02, 0.02, 0.01], cells: [2, 2, 1], file: block.msh}\n"
         "  material: {model: neo_hookean, E: 1.0e6, C10: 0.5e6, bulk_modulus: 50.0e6}\n"
         "  element: {formulation: fbar, hourglass_stiffness: 0.05}\n"
         "  rigid_surfaces:\n"
         "    road: {type: plane, radius: 0.1}\n"
         "  contact:\n"
         "    slave: [bottom]\n"
         "    master: road\n"
         "    area: nodal\n"
         "    pcam_alpha: 10.0\n"
         "    friction: {rate_temperature: {model: wlf_savkoor, file: f.csv}}\n"
         "  thermal: {conductivity: 0.3}\n"
         "  membranes:\n"
         "    m: {surface: top, direction: [1, 0, 0], axis: [0, 0, 1], layers: {l: {stiffness: "
         "1.0e6}}}\n"
         "    n: {surface: top, axis_point: [0, 0, 0], layers: {l: {stiffness: 1.0e6}}}\n"
         "  time: {end: 1.0e-3}\n"
         "  output: {directory: out}\n";
  }
  const std::vector<std::string> expected = {
      "scene.mesh.file: ignored with scene.mesh.generator = box (it uses cells, size, x_grading, "
      "y_grading, z_grading)",
      "scene.material.E: ignored with scene.material.model = neo_hookean (it uses C10, "
      "bulk_modulus)",
      "scene.element.hourglass_stiffness: ignored with scene.element.formulation = fbar",
      "scene.rigid_surfaces.road.radius: ignored with scene.rigid_surfaces.road.type = plane (it "
      "uses normal)",
      "scene.contact.pcam_alpha: ignored with scene.contact.area = nodal",
      "scene.contact.friction.rate_temperature.file: ignored with "
      "scene.contact.friction.rate_temperature.model = wlf_savkoor (it uses C1, C2, T_ref, f_min, "
      "h, v_eps, v_m)",
      "scene.thermal.conductivity: ignored with scene.thermal.enabled = false",
      "scene.membranes.m.direction: ignored with scene.membranes.m.axis given (the reference "
      "direction is circumferential)",
      "scene.membranes.n.axis_point: ignored without scene.membranes.n.axis"};
  for (const char* cmd : {"check", "run"}) {
    const GripRun r = grip(dir, std::string(cmd) + " w.yaml");
    EXPECT_EQ(r.rc, 0) << r.err;
    for (const auto& w : expected)
      EXPECT_NE(r.err.find("warning: " + w + "\n"), std::string::npos) << cmd << ": " << w;
  }
  const auto s = read_json(dir / "out" / "summary.json");
  std::vector<std::string> listed = s.at("warnings").get<std::vector<std::string>>();
  for (const auto& w : expected)
    EXPECT_NE(std::find(listed.begin(), listed.end(), w), listed.end()) << w;
  // a run of a few steps; a body given in millimetres
  const GripRun few = grip(dir, "check w.yaml --set scene.time.end=1e-6");
  EXPECT_NE(few.err.find("warning: scene.time.end = 1e-06 s is about 1 step(s)"), std::string::npos)
      << few.err;
  const GripRun mm = grip(dir, "check w.yaml --set scene.mesh.size=[20,20,10]");
  EXPECT_NE(mm.err.find("warning: scene.mesh: the body is 20 m across"), std::string::npos)
      << mm.err;
  // a clean scene warns of nothing
  const GripRun clean = grip(dir, "check '" + kExample + "'");
  EXPECT_EQ(clean.rc, 0);
  EXPECT_EQ(clean.err.find("warning:"), std::string::npos) << clean.err;
}

// A contact pair whose slave nodes never touch the master (here a road 1 m below the block)
// warns at the end of the run, on stderr and in summary.json; the sliding example, whose block is
// pressed onto the road from the first step, does not.
TEST(Cli, ContactThatNeverTouchesWarns) {
  const auto dir = test_dir("contact_warning");
  const std::string slide = GRIP_SOURCE_DIR "/inputs/examples/block_slide.yaml";
  const std::string w =
      "scene.contact: no slave node touched the master in this run (check scene.contact.slave "
      "and the position of scene.rigid_surfaces.road)";
  const GripRun away = grip(dir, "run '" + slide +
                                     "' --output away --set scene.time.end=2e-4 --set "
                                     "scene.rigid_surfaces.road.point=[0,0,-1]");
  EXPECT_EQ(away.rc, 0) << away.err;
  EXPECT_NE(away.err.find("warning: " + w + "\n"), std::string::npos) << away.err;
  const auto s = read_json(dir / "away" / "summary.json");
  const auto listed = s.at("warnings").get<std::vector<std::string>>();
  EXPECT_NE(std::find(listed.begin(), listed.end(), w), listed.end());
  const GripRun pressed =
      grip(dir, "run '" + slide + "' --output pressed --set scene.time.end=2e-4");
  EXPECT_EQ(pressed.rc, 0) << pressed.err;
  EXPECT_EQ(pressed.err.find("no slave node touched"), std::string::npos) << pressed.err;
}

// A prescribed spin that does not start at the spin of scene.initial_velocity (a table amplitude
// that starts at 0 under a rolling start) warns: the body's spin would jump in the first step.
// Within 1 % it does not, nor on a restart (which continues the checkpoint's spin).
TEST(Cli, PrescribedSpinThatJumpsAtTheStartWarns) {
  const auto dir = test_dir("spin_warning");
  {
    std::ofstream s(dir / "s.yaml");
    s << "scene:\n"
         "  mesh: {size: [0.02, 0.02, 0.01], cells: [2, 2, 1]}\n"
         "  material: {model: neo_hookean, C10: 0.5e6, bulk_modulus: 50.0e6}\n"
         "  rigid_bodies:\n"
         "    hub: {nodes: bottom, axis: [0, 0, 1], center: [0.01, 0.01, 0], fixed: [x, y, z],\n"
         "          spin: {type: prescribed, angular_velocity: 10.0,\n"
         "                 amplitude: {type: table, times: [0.0, 1.0e-4], values: [0.0, 1.0]}}}\n"
         "  initial_velocity: {type: rotation, axis: [0, 0, 1], point: [0.01, 0.01, 0],\n"
         "                     angular_velocity: 10.0}\n"
         "  time: {end: 2.0e-4}\n"
         "  output: {directory: out, checkpoint_interval: 1.0e-4}\n";
  }
  const std::string w =
      "warning: scene.rigid_bodies.hub.spin: the prescribed spin at t = 0 is 0 rad/s "
      "(angular_velocity times the amplitude at 0) but scene.initial_velocity turns the body's "
      "nodes at 10 rad/s about its axis: the spin jumps in the first step\n";
  const GripRun r = grip(dir, "run s.yaml");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find(w), std::string::npos) << r.err;
  const GripRun same =
      grip(dir, "check s.yaml --set scene.rigid_bodies.hub.spin.amplitude.values=[0.995,1]");
  EXPECT_EQ(same.err.find("the spin jumps"), std::string::npos) << same.err;
  const GripRun off = grip(dir, "check s.yaml --set scene.initial_velocity.type=none");
  EXPECT_EQ(off.err.find("the spin jumps"), std::string::npos) << "0 against 0: " << off.err;
  const GripRun at_rest = grip(dir,
                               "check s.yaml --set scene.initial_velocity.type=none --set "
                               "scene.rigid_bodies.hub.spin.amplitude.values=[1,1]");
  EXPECT_NE(at_rest.err.find("the prescribed spin at t = 0 is 10 rad/s (angular_velocity times "
                             "the amplitude at 0) but scene.initial_velocity turns the body's "
                             "nodes at 0 rad/s"),
            std::string::npos)
      << at_rest.err;
  const GripRun re = grip(dir, "run s.yaml --restart out -o out2 --set scene.time.end=3.0e-4");
  EXPECT_EQ(re.rc, 0) << re.err;
  EXPECT_EQ(re.err.find("the spin jumps"), std::string::npos) << re.err;
}

// An output directory that cannot be made is bad input: exit 2 and one line, before any run.
TEST(Cli, BadOutputDirectoryExits2) {
  const auto dir = test_dir("bad_output");
  std::ofstream(dir / "afile") << "x";
  const GripRun a = grip(dir, "run '" + kExample + "' --output afile/sub");
  EXPECT_EQ(a.rc, 2);
  EXPECT_EQ(a.err,
            "input error: --output: cannot create the output directory 'afile/sub' (Not a "
            "directory)\n");
  const GripRun b = grip(dir, "run '" + kExample + "' -o ''");
  EXPECT_EQ(b.rc, 2);
  EXPECT_EQ(b.err, "input error: --output: must be a directory path (got '')\n");
  const GripRun c = grip(dir, "run '" + kExample + "' --set scene.output.directory=afile");
  EXPECT_EQ(c.rc, 2);
  EXPECT_EQ(c.err,
            "input error: scene.output.directory: cannot create the output directory 'afile' "
            "(Not a directory)\n");
}

// Requirement: an input error found by the schema's checks leaves its summary.json in the
// directory the scene names (scene.output.directory, or --set of it), as a run of it would,
// and not in the default directory, whose summary may be another run's.
TEST(Cli, EarlyInputErrorWritesItsSummaryWhereTheSceneWrites) {
  const auto dir = test_dir("early_error_directory");
  std::ofstream(dir / "s.yaml") << "scene:\n  mesh: {cells: [2, 2, 2]}\n"
                                   "  time: {end: 1.0e-4, foo: 1}\n  output: {directory: mine}\n";
  GripRun r = grip(dir, "run s.yaml");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_TRUE(fs::exists(dir / "mine" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(read_json(dir / "mine" / "summary.json").at("status"), "input_error");
  EXPECT_EQ(read_json(dir / "mine" / "summary.json").at("ranks"), 1);
  r = grip(dir, "run s.yaml --set scene.output.directory=other");
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(fs::exists(dir / "other" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// Requirement: a scene file that is not UTF-8 is an input error naming the file, line and
// column of the first bad byte (exit 2, one line, a summary.json), not an internal error.
TEST(Cli, SceneThatIsNotUtf8Exits2) {
  const auto dir = test_dir("not_utf8");
  std::ofstream(dir / "s.yaml", std::ios::binary) << "scene:\n  title: Reifengr\xf6"
                                                     "\xdf"
                                                     "e\n  time: {end: 1.0e-4}\n";
  const GripRun r = grip(dir, "run s.yaml --output o");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err,
            "input error: s.yaml:2:18: not UTF-8 text (byte 0xF6); save the file as UTF-8\n");
  EXPECT_EQ(read_json(dir / "o" / "summary.json").at("status"), "input_error");
}

// Requirement: commands and meshes that cannot be are input errors with one line: an unknown
// command names itself; a box whose node count passes the int indices, or whose elements
// would not fit the machine's memory, names scene.mesh.cells; named contact pairs beside a
// pair's own key name that key; a restart to a time.end before its checkpoint names time.end.
TEST(Cli, ImpossibleRequestsExit2WithOneLine) {
  const auto dir = test_dir("impossible");
  GripRun r = grip(dir, "frobnicate");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err,
            "input error: unknown command 'frobnicate' (expected run, check, schema, outputs or "
            "study; grip --help)\n");
  r = grip(dir, "check '" + kExample + "' --set scene.mesh.cells=[1000,1000,1000]");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("input error: scene.mesh.cells: [1000, 1000, 1000] gives 1e+09 nodes", 0),
            0u)
      << r.err;
  r = grip(dir, "check '" + kExample + "' --set scene.mesh.cells=[800,800,800]");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("elements, about"), std::string::npos) << r.err;
  std::ofstream(dir / "pairs.yaml")
      << "scene:\n  mesh: {cells: [2, 2, 2]}\n  rigid_surfaces: {road: {type: plane}}\n"
         "  contact:\n    area: nodal\n    p1: {slave: [bottom], master: road}\n"
         "  time: {end: 1.0e-4}\n";
  r = grip(dir, "check pairs.yaml");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("input error: scene.contact.area: a key of one contact pair, beside "
                        "named pairs (p1)",
                        0),
            0u)
      << r.err;
  r = grip(dir, "run '" + kExample +
                    "' --output ck --set scene.time.end=2e-4 --set "
                    "scene.output.checkpoint_interval=1e-4");
  ASSERT_EQ(r.rc, 0) << r.err;
  r = grip(dir, "run '" + kExample + "' --output ck2 --restart ck --set scene.time.end=1e-4");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("input error: scene.time.end: 0.0001 s is before the time of the "
                       "checkpoint in ck (0.0002 s)"),
            std::string::npos)
      << r.err;
}

// Requirement: a study checks its quantity against the scene's outputs and makes its output
// directory before the first run: a column the scene does not have, or an output path that
// cannot be a directory, is exit 2 with nothing run; an error of the scene file itself names
// the file, not a run of the sweep.
TEST(Cli, StudyRefusesBeforeItRuns) {
  const auto dir = test_dir("study_refuses");
  std::ofstream(dir / "scene.yaml")
      << "scene:\n  mesh: {cells: [2, 2, 2]}\n  time: {end: 1.0e-4}\n";
  std::ofstream(dir / "bad_scene.yaml")
      << "scene:\n  mesh: {cells: [2, 2, 2]}\n  time: {end: 1.0e-4, foo: 1}\n";
  auto study = [&](const std::string& name, const std::string& scene, const std::string& col) {
    std::ofstream(dir / name) << "study:\n  scene: " << scene
                              << "\n  sweep: {scene.mesh.cells: [[2, 2, 2], [4, 4, 4]]}\n"
                                 "  quantity: {column: "
                              << col << "}\n  output: st\n";
  };
  study("nocol.yaml", "scene.yaml", "nope");
  GripRun r = grip(dir, "study nocol.yaml");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err,
            "input error: study.quantity.column: 'nope' is not a history column of the scene\n");
  EXPECT_FALSE(fs::exists(dir / "st" / "run_0"));
  // the study's summary.json has the status and the line
  auto s = read_json(dir / "st" / "summary.json");
  EXPECT_EQ(s.at("status"), "input_error");
  EXPECT_EQ(s.at("message"), "study.quantity.column: 'nope' is not a history column of the scene");
  study("badscene.yaml", "bad_scene.yaml", "internal_energy");
  r = grip(dir, "study badscene.yaml");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(
      r.err.rfind("input error: bad_scene.yaml (study.scene): scene.time.foo: unknown key", 0), 0u)
      << r.err;
  study("ok.yaml", "scene.yaml", "internal_energy");
  std::ofstream(dir / "afile") << "x";
  r = grip(dir, "study ok.yaml --output afile/sub");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("input error: --output: cannot create the output directory 'afile/sub'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
}

TEST(Cli, StudyWithAFailedRunExits3AndSaysSoInItsSummary) {
  // run 1's fixed step is ten times the stable one: it fails, the study records it and goes on
  const auto dir = test_dir("study_failed_run");
  std::ofstream(dir / "st.yaml") << "study:\n  scene: '" << kExample
                                 << "'\n  sweep: {scene.time.dt: [0.0, 1.0e-4, 0.0]}\n"
                                    "  quantity: {column: internal_energy}\n  output: st\n";
  const GripRun r = grip(dir, "study st.yaml");
  EXPECT_EQ(r.rc, 3) << r.err;
  const auto s = read_json(dir / "st" / "summary.json");
  EXPECT_EQ(s.at("status"), "numerical_failure");
  EXPECT_EQ(s.at("runs"), 3);
  EXPECT_EQ(s.at("failed_runs"), nlohmann::json::array({1}));
  EXPECT_EQ(s.at("message").get<std::string>().rfind("study run 1: element ", 0), 0u)
      << s.at("message");
  EXPECT_EQ(read_json(dir / "st" / "run_1" / "summary.json").at("status"), "numerical_failure");
}

}  // namespace
