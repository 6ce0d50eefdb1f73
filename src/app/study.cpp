#include "app/study.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/simulation.hpp"
#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

namespace {

const char* kStudy = "study";

// the text a --set would carry for a value of the sweep list
std::string as_text(const Json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

double number(const Json& m, const std::string& key, const std::string& path) {
  if (!m.contains(key)) throw InputError(fmt::format("{}.{}: required", path, key));
  if (!m.at(key).is_number())
    throw InputError(
        fmt::format("{}.{}: must be a number (got {})", path, key, describe(m.at(key))));
  return m.at(key).get<double>();
}

void only_keys(const Json& m, const std::string& path, std::initializer_list<const char*> keys) {
  if (!m.is_object()) throw InputError(fmt::format("{}: must be a map", path));
  for (const auto& [k, v] : m.items()) {
    bool ok = false;
    for (const char* a : keys) ok = ok || k == a;
    if (!ok) {
      std::string known;
      for (const char* a : keys) known += (known.empty() ? "" : ", ") + std::string(a);
      throw InputError(fmt::format("{}.{}: unknown key (expected one of: {})", path, k, known));
    }
  }
}

}  // namespace

Json read_study(const std::string& file) {
  Json s = read_yaml_tree(file, kStudy);
  only_keys(s, "study", {"title", "scene", "sweep", "quantity", "reference", "output"});
  if (!s.contains("scene") || !s.at("scene").is_string())
    throw InputError("study.scene: required (the scene file, relative to the study file)");
  if (!s.contains("sweep") || !s.at("sweep").is_object() || s.at("sweep").empty())
    throw InputError("study.sweep: required (a map of scene keys to lists of values)");
  size_t n = 0;
  for (const auto& [k, v] : s.at("sweep").items()) {
    const std::string path = "study.sweep." + k;
    if (k.rfind("scene.", 0) != 0)
      throw InputError(fmt::format("{}: the key must be a scene key path (scene.…)", path));
    if (!v.is_array() || v.empty())
      throw InputError(fmt::format("{}: must be a non-empty list of values", path));
    if (n == 0) n = v.size();
    if (v.size() != n)
      throw InputError(
          fmt::format("{}: {} values, but the first swept key has {} (the keys "
                      "are swept together, run i takes value i of each)",
                      path, v.size(), n));
  }
  if (!s.contains("quantity")) throw InputError("study.quantity: required ({column: NAME})");
  Json& q = s["quantity"];
  only_keys(q, "study.quantity", {"column", "at", "from", "to", "offset"});
  if (!q.contains("column") || !q.at("column").is_string())
    throw InputError("study.quantity.column: required (a history.csv column)");
  if (!q.contains("at")) q["at"] = "final";
  const std::string at = q.at("at").is_string() ? q.at("at").get<std::string>() : "";
  if (at != "final" && at != "mean" && at != "max" && at != "min")
    throw InputError(fmt::format("study.quantity.at: must be one of final, mean, max, min (got {})",
                                 describe(q.at("at"))));
  if (!q.contains("offset")) q["offset"] = 0.0;  // e.g. T0: errors relative to the rise
  number(q, "offset", "study.quantity");
  if (!q.contains("from")) q["from"] = 0.0;
  if (!q.contains("to")) q["to"] = 1e300;
  number(q, "from", "study.quantity");
  number(q, "to", "study.quantity");
  if (!s.contains("reference")) s["reference"] = Json{{"type", "finest"}};
  Json& r = s["reference"];
  only_keys(r, "study.reference", {"type", "value", "order", "ratio"});
  const std::string type = r.value("type", std::string("finest"));
  r["type"] = type;
  if (type == "analytic") {
    number(r, "value", "study.reference");
  } else if (type == "richardson") {
    if (n < 2) throw InputError("study.reference: richardson needs at least two runs");
    if (number(r, "order", "study.reference") <= 0)
      throw InputError("study.reference.order: must be > 0");
    if (number(r, "ratio", "study.reference") <= 1)
      throw InputError(
          "study.reference.ratio: must be > 1 (refinement ratio of the last two runs)");
  } else if (type != "finest") {
    throw InputError(fmt::format(
        "study.reference.type: must be one of analytic, finest, richardson (got '{}')", type));
  }
  if (!s.contains("output")) s["output"] = "out/study";
  if (!s.contains("title")) s["title"] = "";
  return s;
}

int run_study(const std::string& file, const std::string& output_override, bool root) {
  const Json st = read_study(file);
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  std::filesystem::path scene_file = st.at("scene").get<std::string>();
  if (scene_file.is_relative()) scene_file = dir / scene_file;
  const std::string out =
      output_override.empty() ? st.at("output").get<std::string>() : output_override;
  const Json& sweep = st.at("sweep");
  const Json& q = st.at("quantity");
  const std::string column = q.at("column"), at = q.at("at");
  const double from = q.at("from"), to = q.at("to"), offset = q.at("offset");
  const size_t n = sweep.begin()->size();
  // validate every variant before running any (a bad value stops the study at once)
  std::vector<Json> scenes;
  for (size_t i = 0; i < n; ++i) {
    Json scene = read_scene_file(scene_file.string());
    for (const auto& [k, v] : sweep.items()) apply_override(scene, k + "=" + as_text(v[i]));
    try {
      scenes.push_back(resolve_scene(scene));
    } catch (const InputError& e) {
      throw InputError(fmt::format("study run {} ({}): {}", i, sweep.begin().key(), e.what()));
    }
  }
  struct Row {
    double wall = 0, value = NAN;
    long steps = 0;
    std::string status = "ok";
  };
  std::vector<Row> rows(n);
  int code = 0;
  for (size_t i = 0; i < n; ++i) {
    std::string label;
    for (const auto& [k, v] : sweep.items())
      label += (label.empty() ? "" : " ") + k.substr(k.rfind('.') + 1) + "=" + as_text(v[i]);
    RunOptions o;
    o.output_dir = fmt::format("{}/run_{}", out, i);
    o.scene_dir = scene_file.parent_path().string();
    if (o.scene_dir.empty()) o.scene_dir = ".";
    Row& row = rows[i];
    try {
      const RunResult r = run_scene(scenes[i], o);
      row.wall = r.wall_time_s;
      row.steps = r.steps;
      int c = -1;
      for (size_t k = 0; k < r.columns.size(); ++k)
        if (r.columns[k] == column) c = static_cast<int>(k);
      if (c < 0)
        throw InputError(fmt::format(
            "study.quantity.column: '{}' is not a history column of the scene", column));
      const int ct = r.column("time");
      if (at == "final") {
        row.value = r.history.back()[c];
      } else {
        double acc = at == "mean" ? 0.0 : at == "max" ? -INFINITY : INFINITY;
        int m = 0;
        for (const auto& h : r.history) {
          if (h[ct] < from || h[ct] > to) continue;
          acc = at == "mean" ? acc + h[c] : at == "max" ? std::max(acc, h[c]) : std::min(acc, h[c]);
          ++m;
        }
        if (m == 0)
          throw InputError(fmt::format("study.quantity: no history row in [{}, {}] s", from, to));
        row.value = at == "mean" ? acc / m : acc;
      }
      row.value -= offset;
    } catch (const NumericalFailure& e) {
      row.status = "numerical_failure";
      code = 3;
      if (root) fmt::print(stderr, "study: run {} failed: {}\n", i, e.what());
    }
    if (root)
      fmt::print(stderr, "study: run {}/{} ({}): {:.2f} s, {} steps, {} = {:.8g}\n", i + 1, n,
                 label, row.wall, row.steps, column, row.value);
  }
  // reference and errors
  const Json& ref = st.at("reference");
  const std::string type = ref.at("type");
  double vref = NAN;
  if (type == "analytic") {
    vref = ref.at("value");
  } else if (type == "finest") {
    vref = rows.back().value;
  } else {
    const double p = ref.at("order"), ratio = ref.at("ratio");
    const double a = rows[n - 2].value, b = rows[n - 1].value;
    vref = b + (b - a) / (std::pow(ratio, p) - 1.0);
  }
  if (root) {
    std::filesystem::create_directories(out);
    const std::string csv = out + "/study.csv";
    std::ofstream f(csv + ".tmp");
    f << "label";
    for (const auto& [k, v] : sweep.items()) f << "," << csv_field(k);
    f << ",wall_time_s,steps,quantity,value,error,status\n";
    for (size_t i = 0; i < n; ++i) {
      const Row& r = rows[i];
      const double err =
          std::abs(vref) > 0 ? std::abs(r.value - vref) / std::abs(vref) : std::abs(r.value - vref);
      f << "run_" << i;
      for (const auto& [k, v] : sweep.items()) f << "," << csv_field(as_text(v[i]));
      f << fmt::format(",{:.6g},{},{},{:.12g},{:.6e},{}\n", r.wall, r.steps, column, r.value, err,
                       r.status);
    }
    f << std::flush;
    f.close();
    std::filesystem::rename(csv + ".tmp", csv);
    fmt::print(stderr, "study: reference {} = {:.10g} ({}); table {}\n", column, vref, type, csv);
    // the plot: scripts/plot_study (matplotlib); a missing Python is a warning, not a failure
    const std::string cmd = fmt::format(
        "/usr/bin/python3 '{}/scripts/plot_study' '{}' > /dev/null 2>&1", GRIP_SOURCE_DIR, csv);
    if (std::system(cmd.c_str()) != 0)
      fmt::print(stderr, "study: warning: no plot ({} failed)\n", cmd);
    else
      fmt::print(stderr, "study: plot {}/study.png\n", out);
  }
  return code;
}

}  // namespace grip
