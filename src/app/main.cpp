// The grip command line: run, check, schema, outputs, study, --version.
// Exit codes: 0 ok, 1 anything else, 2 input error, 3 numerical failure, 128 + the signal after
// SIGTERM (143) or SIGINT (130) stopped a run; every non-zero exit of `run` and `study` prints
// one line to stderr and leaves summary.json with the status (a command line that does not parse
// included: then in the directory the command would have written).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <Tpetra_Core.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/simulation.hpp"
#include "app/stop_signal.hpp"
#include "app/study.hpp"
#include "common/error.hpp"
#include "fmt/format.h"
#include "input/schema.hpp"
#include "output/output_table.hpp"
#include "output/summary.hpp"

namespace {

// the directory of a scene file: relative paths in the scene are relative to it
std::string scene_dir_of(const std::string& file) {
  const std::string d = std::filesystem::path(file).parent_path().string();
  return d.empty() ? "." : d;
}

// The resolved scene, its file paths absolute; `warnings` gets the keys of the scene as written
// that its choices ignore. `directory`, when given, gets scene.output.directory as soon as the
// file and each --set are read, so that an input error of the schema's checks can leave its
// summary where the run would have written.
grip::Json load_scene(const std::string& file, const std::vector<std::string>& sets,
                      std::vector<std::string>& warnings, std::string* directory = nullptr) {
  grip::Json scene = grip::read_scene_file(file);
  auto note_directory = [&] {
    if (!directory || !scene.is_object() || !scene.contains("output")) return;
    const grip::Json& o = scene["output"];
    if (o.is_object() && o.contains("directory") && o["directory"].is_string() &&
        !o["directory"].get<std::string>().empty())
      *directory = o["directory"].get<std::string>();
  };
  note_directory();
  for (const auto& s : sets) {
    grip::apply_override(scene, s);
    note_directory();
  }
  grip::Json resolved = grip::resolve_scene(scene);
  warnings = grip::ignored_keys(scene);
  return grip::anchor_paths(resolved, scene_dir_of(file));
}

// summary.json for a run that stopped before its loop could write one
void early_summary(const std::string& dir, const std::string& status, const std::string& msg,
                   int ranks) {
  try {
    // the keys of a full summary, empty: the run never started
    grip::Json s = {{"status", status},
                    {"message", msg},
                    {"steps", 0},
                    {"wall_time_s", 0.0},
                    {"dt", 0.0},
                    {"ranks", ranks},
                    {"max_energy_error", 0.0},
                    {"final", grip::Json::object()},
                    {"scene", nullptr}};
    grip::write_summary(dir, s);
  } catch (...) {
  }
}

// The launcher's rank and size (Open MPI, MPICH/PMI) before MPI starts; 0 and 1 without one.
int launcher_value(const char* ompi, const char* pmi, int fallback) {
  const char* v = std::getenv(ompi);
  if (!v) v = std::getenv(pmi);
  return v ? std::atoi(v) : fallback;
}

// The output directory of a study that stopped with an error: --output, else the study
// file's `output` as far as it reads, else the default out/study.
std::string study_summary_dir(const std::string& file, const std::string& output) {
  if (!output.empty()) return output;
  std::string dir = "out/study";
  try {
    const grip::Json st = grip::read_yaml_tree(file, "study");
    if (st.is_object() && st.contains("output") && st["output"].is_string() &&
        !st["output"].get<std::string>().empty())
      dir = st["output"].get<std::string>();
  } catch (...) {
  }
  return dir;
}

// Where a command line that could not be parsed leaves its summary: `run` and `study` write
// one (their non-zero exits always do), `check`, `schema`, `outputs` have no output directory.
// The directory is the one the command would have written: --output, else the scene's
// output.directory (with the --set overrides that read) or the study's output, else the
// default. Read from argv by hand, since the parser refused it; "" for no summary.
std::string unparsed_summary_dir(int argc, char** argv) {
  if (argc < 2) return "";
  const std::string command = argv[1];
  if (command != "run" && command != "study") return "";
  std::string file, output;
  std::vector<std::string> sets;
  bool have_output = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& to) {
      if (i + 1 < argc) to = argv[++i];
    };
    if (a == "--output" || a == "-o") {
      value(output);
      have_output = true;
    } else if (a.rfind("--output=", 0) == 0) {
      output = a.substr(9);
      have_output = true;
    } else if (a == "--set") {
      std::string v;
      value(v);
      sets.push_back(v);
    } else if (a.rfind("--set=", 0) == 0) {
      sets.push_back(a.substr(6));
    } else if (a == "--restart") {
      std::string v;
      value(v);
    } else if (!a.empty() && a[0] != '-' && file.empty()) {
      file = a;
    }
  }
  if (have_output) return output;
  if (command == "study") return study_summary_dir(file, "");
  std::string dir = "out";
  if (file.empty()) return dir;
  try {
    std::vector<std::string> warnings;
    load_scene(file, sets, warnings, &dir);  // notes the directory as far as it reads
  } catch (...) {
  }
  return dir;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grip: explicit FE for rubber friction in contact (PCAM, surface heat)"};
  app.set_version_flag("--version", std::string("grip ") + GRIP_VERSION);
  app.require_subcommand(1);

  std::string file, output;
  std::vector<std::string> sets;
  auto* run = app.add_subcommand("run", "Run a scene");
  run->add_option("FILE", file, "Scene file (YAML)")->required();
  run->add_option("--set", sets,
                  "Override a key: --set scene.mesh.cells=[16,16,8] (a map: --set scene.a={k: v})");
  run->add_option("-o,--output", output, "Output directory (overrides scene.output.directory)");
  std::string restart;
  run->add_option(
      "--restart", restart,
      "Continue from the last checkpoint in this directory (output.checkpoint_interval)");
  auto* check = app.add_subcommand("check", "Validate a scene and print it resolved");
  check->add_option("FILE", file, "Scene file (YAML)")->required();
  check->add_option("--set", sets, "Override a key");
  app.add_subcommand("schema", "Print the input reference (Markdown)");
  app.add_subcommand("outputs", "Print the output reference: every file, column, field and key");
  auto* study = app.add_subcommand("study", "Error against run time over a sweep");
  study->add_option("FILE", file, "Study file (YAML, top-level key 'study')")->required();
  study->add_option("-o,--output", output, "Output directory (overrides study.output)");

  // The command line is parsed before MPI and Kokkos start, so that --help and usage errors
  // are grip's alone; under mpiexec only the first process speaks (its rank from the launcher's
  // environment: Open MPI, MPICH/PMI).
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const bool first = launcher_value("OMPI_COMM_WORLD_RANK", "PMI_RANK", 0) == 0;
    if (e.get_exit_code() == 0) {  // --help, --version
      if (first) app.exit(e);
      return 0;
    }
    if (first) {
      const std::string command = argc > 1 ? argv[1] : "";
      const bool known = command == "run" || command == "check" || command == "schema" ||
                         command == "outputs" || command == "study";
      std::string line;
      if (!command.empty() && command[0] != '-' && !known)
        line = "unknown command '" + command +
               "' (expected run, check, schema, outputs or study; grip --help)";
      else
        line = std::string(e.what()) + " (grip " + (known ? command + " " : "") + "--help)";
      std::cerr << "input error: " << line << "\n";
      const std::string dir = unparsed_summary_dir(argc, argv);
      if (!dir.empty())
        early_summary(dir, "input_error", line,
                      launcher_value("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", 1));
    }
    return 2;
  }
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  const int ranks = Tpetra::getDefaultComm()->getSize();

  if (app.got_subcommand("outputs")) {
    if (root) std::cout << grip::output_markdown();
    return 0;
  }
  if (app.got_subcommand("schema")) {
    if (root) std::cout << grip::schema_markdown(grip::scene_schema(), "scene");
    return 0;
  }
  if (app.got_subcommand("check")) {
    try {
      // built as a run builds it, short of stepping: the same input errors, the same warnings
      grip::RunOptions opt;
      const grip::Json scene = load_scene(file, sets, opt.warnings);
      opt.scene_dir = scene_dir_of(file);
      grip::check_scene(scene, opt);
      if (root) std::cout << grip::Json{{"scene", scene}}.dump(2) << "\n";
      return 0;
    } catch (const grip::InputError& e) {
      if (root) std::cerr << "input error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      if (root) std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }

  if (app.got_subcommand("study")) {
    try {
      return grip::run_study(file, output, root);
    } catch (const grip::InputError& e) {
      if (root) {
        std::cerr << "input error: " << e.what() << "\n";
        early_summary(study_summary_dir(file, output), "input_error", e.what(), ranks);
      }
      return 2;
    } catch (const std::exception& e) {
      if (root) {
        std::cerr << "error: " << e.what() << "\n";
        early_summary(study_summary_dir(file, output), "error", e.what(), ranks);
      }
      return 1;
    }
  }

  // run: errors while reading the scene get a summary here; errors of the run itself get
  // theirs from run_scene, with the partial results
  const bool given = app.get_subcommand("run")->count("--output") > 0;
  std::string dir = given ? output : "out";
  grip::Json scene;
  std::vector<std::string> warnings;
  bool dir_ok = true;
  try {
    if (given && output.empty()) {
      dir_ok = false;
      throw grip::InputError("--output: must be a directory path (got '')");
    }
    // without --output: the scene's directory, known as soon as the file parses (an error of
    // the schema's checks leaves its summary there, not in the default directory)
    scene = load_scene(file, sets, warnings, given ? nullptr : &dir);
    if (!given) dir = scene.at("output").at("directory").get<std::string>();
    scene["output"]["directory"] = dir;
    // the output directory, made before anything runs: a path that cannot be one is bad input
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
      dir_ok = false;
      throw grip::InputError(fmt::format("{}: cannot create the output directory '{}' ({})",
                                         given ? "--output" : "scene.output.directory", dir,
                                         ec ? ec.message() : "not a directory"));
    }
  } catch (const grip::InputError& e) {
    if (root) {
      std::cerr << "input error: " << e.what() << "\n";
      if (dir_ok) early_summary(dir, "input_error", e.what(), ranks);
    }
    return 2;
  }
  try {
    grip::RunOptions opt;
    opt.output_dir = dir;
    opt.scene_dir = scene_dir_of(file);
    opt.warnings = warnings;
    // a terminal gets the live line; otherwise (a batch job, a pipe) progress lines on stdout
    opt.progress = isatty(STDERR_FILENO);
    opt.progress_lines = !opt.progress;
    opt.restart_dir = restart;
    // SIGTERM / SIGINT from here on stop the run at the next step, with its outputs written
    grip::install_stop_handlers();
    const grip::RunResult r = grip::run_scene(scene, opt);
    if (r.stop_signal) {
      if (root) std::cerr << "interrupted: " << r.stop_message << "\n";
      return 128 + r.stop_signal;
    }
    if (root) {
      // one closing line: the run time and the run's own error indicators beside it (also in
      // summary.json "indicators", with the wall time per component in "timers")
      std::string ind = fmt::format("penetration {:.2e} of face length, hourglass {:.2f} %",
                                    r.max_penetration, 100 * r.max_hourglass_share);
      if (!r.thermal.empty())
        ind += fmt::format(", CVODE local error {:.2e}, coupling lag {}",
                           r.thermal.at("est_local_error").get<double>(),
                           r.thermal.at("coupling_lag").is_number()
                               ? fmt::format("{:.2e}", r.thermal.at("coupling_lag").get<double>())
                               : std::string("not measured (under two intervals with power)"));
      std::string times;
      for (const auto& [k, v] : r.timers.items())
        if (k == "elements_s" || k == "contact_s" || k == "thermal_s" || k == "output_s")
          times += fmt::format("{}{} {:.2f}", times.empty() ? "" : ", ", k.substr(0, k.size() - 2),
                               v.get<double>());
      fmt::print(stderr,
                 "grip: {} steps in {:.2f} s ({} s) on {} rank{}, max energy error {:.2e}, {}; "
                 "output in {}\n",
                 r.steps, r.wall_time_s, times, r.ranks, r.ranks > 1 ? "s" : "", r.max_energy_error,
                 ind, dir);
    }
    return 0;
  } catch (const grip::InputError& e) {
    if (root) std::cerr << "input error: " << e.what() << "\n";
    return 2;
  } catch (const grip::NumericalFailure& e) {
    if (root) std::cerr << "numerical failure: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    if (root) {
      std::cerr << "error: " << e.what() << "\n";
      early_summary(dir, "error", e.what(), ranks);
    }
    return 1;
  }
}
