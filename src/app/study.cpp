#include "app/study.hpp"

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "app/convergence.hpp"
#include "app/probes.hpp"
#include "app/simulation.hpp"
#include "common/error.hpp"
#include "fmt/format.h"
#include "output/summary.hpp"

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

// a list of integers and reals is a list of reals (the rule of the --set text form)
void normalise_lists(Json& v) {
  if (v.is_object()) {
    for (auto& [k, c] : v.items()) normalise_lists(c);
    return;
  }
  if (!v.is_array()) return;
  bool any_real = false, all_number = true;
  for (auto& c : v) {
    normalise_lists(c);
    any_real |= c.is_number_float();
    all_number &= c.is_number();
  }
  if (any_real && all_number)
    for (auto& c : v) c = c.get<double>();
}

// a text is parsed as a --set value; any other JSON value (number, bool, list, nested list, map)
// is the key's value as it stands
void set_key(Json& scene, const std::string& key, const Json& value) {
  if (value.is_string()) {
    apply_override(scene, key + "=" + value.get<std::string>());
    return;
  }
  Json v = value;
  normalise_lists(v);
  Json* node = &scene;
  std::string path = "scene";
  size_t start = 6;  // after "scene."
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot - start);
    if (part.empty()) throw InputError(fmt::format("study.sweep.{}: empty key component", key));
    if (!node->is_object())
      throw InputError(fmt::format("study.sweep.{}: {} is a value, not a map", key, path));
    path += "." + part;
    if (dot == std::string::npos) {
      (*node)[part] = v;
      return;
    }
    node = &(*node)[part];
    if (node->is_null()) *node = Json::object();
    start = dot + 1;
  }
}

// the optional order and ratio of a reference; NaN when absent
double optional_number(const Json& r, const char* key) {
  return r.contains(key) ? number(r, key, "study.reference") : NAN;
}

}  // namespace

Json validate_study(Json s) {
  only_keys(s, "study", {"title", "scene", "sweep", "series", "quantity", "reference", "output"});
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
  if (s.contains("series")) {
    const Json& k = s.at("series");
    if (!k.is_string() || !s.at("sweep").contains(k.get<std::string>()))
      throw InputError(
          fmt::format("study.series: must be one of the swept keys (got {})", describe(k)));
  }
  if (!s.contains("quantity")) throw InputError("study.quantity: required ({column: NAME})");
  Json& q = s["quantity"];
  only_keys(q, "study.quantity",
            {"column", "probe", "at", "from", "to", "offset", "scale", "name"});
  // probe: the column is one of a probe's values (probes.csv), its mean over the probe's nodes
  if (q.contains("probe") &&
      (!q.at("probe").is_string() || q.at("probe").get<std::string>().empty()))
    throw InputError(fmt::format(
        "study.quantity.probe: must be the name of a probe of scene.output.probes (got {})",
        describe(q.at("probe"))));
  if (!q.contains("column") || !q.at("column").is_string())
    throw InputError(
        q.contains("probe")
            ? "study.quantity.column: required (a probes.csv value: " + Probes::value_names() + ")"
            : "study.quantity.column: required (a history.csv column)");
  if (q.contains("probe") && Probes::value_index(q.at("column")) < 0)
    throw InputError(
        fmt::format("study.quantity.column: '{}' is not a probe value (with quantity.probe: {})",
                    q.at("column").get<std::string>(), Probes::value_names()));
  // scale: a derived quantity proportional to the column (e.g. a displacement 2 W / (p A) from
  // an energy W), named by `name` in the table and the plot
  if (!q.contains("scale")) q["scale"] = 1.0;
  if (number(q, "scale", "study.quantity") == 0.0)
    throw InputError("study.quantity.scale: must not be 0");
  if (!q.contains("name"))
    q["name"] = q.contains("probe")
                    ? q.at("probe").get<std::string>() + "." + q.at("column").get<std::string>()
                    : q.at("column").get<std::string>();
  if (!q.at("name").is_string() || q.at("name").get<std::string>().empty())
    throw InputError(fmt::format("study.quantity.name: must be a non-empty text (got {})",
                                 describe(q.at("name"))));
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
  only_keys(r, "study.reference", {"type", "value", "order", "ratio", "uncertainty"});
  const std::string type = r.value("type", std::string("finest"));
  r["type"] = type;
  if (r.contains("uncertainty") && type != "analytic")
    throw InputError(
        "study.reference.uncertainty: only with type analytic (the uncertainty of "
        "a given value)");
  if (r.contains("uncertainty") && !(number(r, "uncertainty", "study.reference") >= 0))
    throw InputError("study.reference.uncertainty: must be >= 0 (relative)");
  if (type == "analytic") {
    number(r, "value", "study.reference");
  } else if (type == "richardson") {
    if (n < 2) throw InputError("study.reference: richardson needs at least two runs");
    number(r, "order", "study.reference");
    number(r, "ratio", "study.reference");
  } else if (type != "finest") {
    throw InputError(fmt::format(
        "study.reference.type: must be one of analytic, finest, richardson (got '{}')", type));
  }
  // order and ratio: required by richardson; with the other types, optional (the assumed order
  // the observed one is checked against)
  if (r.contains("order") && number(r, "order", "study.reference") <= 0)
    throw InputError("study.reference.order: must be > 0");
  if (r.contains("ratio") && number(r, "ratio", "study.reference") <= 1)
    throw InputError("study.reference.ratio: must be > 1 (refinement ratio of successive runs)");
  if (r.contains("order") != r.contains("ratio"))
    throw InputError(fmt::format(
        "study.reference.{}: required with {} (the observed order needs "
        "both)",
        r.contains("order") ? "ratio" : "order", r.contains("order") ? "order" : "ratio"));
  if (!s.contains("output")) s["output"] = "out/study";
  if (!s.contains("title")) s["title"] = "";
  return s;
}

Json read_study(const std::string& file) {
  return validate_study(read_yaml_tree(file, kStudy));
}

std::vector<std::string> varying_keys(const Json& sweep) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : sweep.items()) {
    bool varies = false;
    for (const auto& x : v) varies = varies || x != v.front();
    if (varies) keys.push_back(k);
  }
  if (keys.empty())
    for (const auto& [k, v] : sweep.items()) keys.push_back(k);
  return keys;
}

Json sweep_variant(const Json& scene, const Json& sweep, size_t i) {
  Json s = scene;
  for (const auto& [k, v] : sweep.items()) set_key(s, k, v.at(i));
  return s;
}

namespace {

// value(h) of a run: the quantity's column in history row h, or the probe's mean of that row;
// an InputError when the run has no such column or probe (r must outlive the function)
std::function<double(size_t)> quantity_of(const RunResult& r, const std::string& column,
                                          const std::string& probe) {
  if (probe.empty()) {
    const auto c = std::find(r.columns.begin(), r.columns.end(), column);
    if (c == r.columns.end())
      throw InputError(
          fmt::format("study.quantity.column: '{}' is not a history column of the scene", column));
    const size_t k = size_t(c - r.columns.begin());
    return [&r, k](size_t h) { return r.history[h][k]; };
  }
  const auto p = std::find(r.probe_names.begin(), r.probe_names.end(), probe);
  if (p == r.probe_names.end())
    throw InputError(fmt::format(
        "study.quantity.probe: '{}' is not a probe of the scene (scene.output.probes)", probe));
  const size_t at_value =
      Probes::kValues * size_t(p - r.probe_names.begin()) + size_t(Probes::value_index(column));
  return [&r, at_value](size_t h) { return r.probe_history[h][at_value]; };
}

}  // namespace

int run_study(const std::string& file, const std::string& output_override, bool root) {
  return run_study(read_study(file), std::filesystem::path(file).parent_path().string(),
                   output_override, root);
}

int run_study(const Json& study, const std::string& study_dir, const std::string& output_override,
              bool root) {
  const auto started = std::chrono::steady_clock::now();
  const Json st = validate_study(study);
  std::filesystem::path scene_file = st.at("scene").get<std::string>();
  if (scene_file.is_relative()) scene_file = std::filesystem::path(study_dir) / scene_file;
  const std::string out =
      output_override.empty() ? st.at("output").get<std::string>() : output_override;
  const Json& sweep = st.at("sweep");
  const Json& q = st.at("quantity");
  const std::string column = q.at("column"), at = q.at("at"), name = q.at("name");
  const std::string probe = q.value("probe", std::string());
  const double from = q.at("from"), to = q.at("to"), offset = q.at("offset"), scale = q.at("scale");
  const size_t n = sweep.begin()->size();
  const std::vector<std::string> shown = varying_keys(sweep);
  // validate every variant before running any (a bad value stops the study at once)
  const Json base = read_scene_file(scene_file.string());
  std::vector<Json> scenes;
  for (size_t i = 0; i < n; ++i) {
    try {
      scenes.push_back(resolve_scene(sweep_variant(base, sweep, i)));
    } catch (const InputError& e) {
      // an error at a swept key is the run's; any other is the scene file's own
      const std::string what = e.what();
      std::string swept;
      for (const auto& [k, v] : sweep.items())
        if (what.rfind(k, 0) == 0 || k.rfind(what.substr(0, what.find(':')), 0) == 0)
          swept = fmt::format("{} = {}", k, as_text(v.at(i)));
      if (swept.empty())
        throw InputError(fmt::format("{} (study.scene): {}", scene_file.string(), what));
      throw InputError(fmt::format("study run {} ({}): {}", i, swept, what));
    }
  }
  // the quantity exists in the scene's outputs, checked on the first run's scene before any
  // run: a history column, or a probe of scene.output.probes
  {
    RunOptions o;
    o.scene_dir = scene_file.parent_path().string();
    if (o.scene_dir.empty()) o.scene_dir = ".";
    o.quiet = true;  // its runs give the warnings
    const RunResult c = check_scene(scenes[0], o);
    quantity_of(c, column, probe);  // throws if it is not there
  }
  // the output directory, made before anything runs: a path that cannot be one is bad input
  {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out))
      throw InputError(fmt::format("{}: cannot create the output directory '{}' ({})",
                                   output_override.empty() ? "study.output" : "--output", out,
                                   ec ? ec.message() : "not a directory"));
  }
  struct Row {
    double wall = 0, value = NAN, error = NAN, order = NAN, energy_error = 0;
    long steps = 0;
    std::string status = "ok", label, message;
    size_t series = 0;
  };
  std::vector<Row> rows(n);
  int code = 0;
  for (size_t i = 0; i < n; ++i) {
    Row& row = rows[i];
    for (const std::string& k : shown)
      row.label += (row.label.empty() ? "" : " ") + k.substr(k.rfind('.') + 1) + "=" +
                   as_text(sweep.at(k).at(i));
    RunOptions o;
    o.output_dir = fmt::format("{}/run_{}", out, i);
    o.scene_dir = scene_file.parent_path().string();
    if (o.scene_dir.empty()) o.scene_dir = ".";
    try {
      const RunResult r = run_scene(scenes[i], o);
      row.wall = r.wall_time_s;
      row.steps = r.steps;
      row.energy_error = r.max_energy_error;
      const int ct = r.column("time");
      const std::function<double(size_t)> value = quantity_of(r, column, probe);
      if (at == "final") {
        row.value = value(r.history.size() - 1);
      } else {
        double acc = at == "mean" ? 0.0 : at == "max" ? -INFINITY : INFINITY;
        int m = 0;
        for (size_t h = 0; h < r.history.size(); ++h) {
          if (r.history[h][ct] < from || r.history[h][ct] > to) continue;
          const double x = value(h);
          acc = at == "mean" ? acc + x : at == "max" ? std::max(acc, x) : std::min(acc, x);
          ++m;
        }
        if (m == 0)
          throw InputError(fmt::format("study.quantity: no history row in [{}, {}] s", from, to));
        row.value = at == "mean" ? acc / m : acc;
      }
      row.value = scale * (row.value - offset);
    } catch (const NumericalFailure& e) {
      row.status = "numerical_failure";
      row.message = e.what();
      code = 3;
      if (root) fmt::print(stderr, "study: run {} failed: {}\n", i, e.what());
    }
    if (root)
      fmt::print(stderr, "study: run {}/{} ({}): {:.2f} s, {} steps, {} = {:.8g}\n", i + 1, n,
                 row.label, row.wall, row.steps, name, row.value);
  }
  // the refinement series: every run, or the runs sharing a value of the series key
  const std::string series_key = st.value("series", std::string());
  std::vector<std::vector<size_t>> series;
  std::vector<std::string> series_name;
  {
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < n; ++i) {
      const std::string v = series_key.empty() ? "" : as_text(sweep.at(series_key).at(i));
      auto it = index.find(v);
      if (it == index.end()) {
        it = index.emplace(v, series.size()).first;
        series.emplace_back();
        series_name.push_back(series_key.empty() ? "all runs" : series_key + "=" + v);
      }
      rows[i].series = it->second;
      series[it->second].push_back(i);
    }
  }
  // reference: the analytic value, the finest run, or the Richardson extrapolation of the last
  // two runs of the finest run's series
  const Json& ref = st.at("reference");
  const std::string type = ref.at("type");
  const double order = optional_number(ref, "order"), ratio = optional_number(ref, "ratio");
  const std::vector<size_t>& last_series = series[rows[n - 1].series];
  double vref = NAN;
  if (type == "analytic") {
    vref = ref.at("value");
  } else if (type == "finest") {
    vref = rows.back().value;
  } else {
    if (last_series.size() < 2)
      throw InputError(
          fmt::format("study.reference: richardson needs two runs in the series "
                      "of the last run ({})",
                      series_name[rows[n - 1].series]));
    const double a = rows[last_series[last_series.size() - 2]].value, b = rows[n - 1].value;
    vref = b + (b - a) / (std::pow(ratio, order) - 1.0);
  }
  // convergence of each series (src/app/convergence.hpp: the rule)
  std::vector<Convergence> verdicts;
  for (const auto& members : series) {
    std::vector<double> v;
    for (size_t i : members) v.push_back(rows[i].value);
    verdicts.push_back(assess_convergence(v, type == "analytic" ? vref : NAN, order, ratio,
                                          ref.value("uncertainty", 0.0)));
    for (size_t j = 0; j < members.size(); ++j)
      rows[members[j]].order = verdicts.back().observed_order[j];
  }
  // errors against a reference taken from the runs only when its series converges
  const bool reported = type == "analytic" ||
                        verdicts[rows[n - 1].series].verdict != Convergence::Verdict::not_converged;
  if (reported)
    for (Row& r : rows)
      r.error =
          std::abs(vref) > 0 ? std::abs(r.value - vref) / std::abs(vref) : std::abs(r.value - vref);
  if (root) {
    for (size_t s = 0; s < series.size(); ++s)
      fmt::print(stderr, "study: converged ({}): {}: {}\n", series_name[s],
                 verdict_name(verdicts[s].verdict), verdicts[s].reason);
    std::filesystem::create_directories(out);
    const std::string csv = out + "/study.csv";
    std::ofstream f(csv + ".tmp");
    f << "label";
    for (const auto& [k, v] : sweep.items()) f << "," << csv_field(k);
    f << ",wall_time_s,steps,quantity,value,error,observed_order,converged,status\n";
    for (size_t i = 0; i < n; ++i) {
      const Row& r = rows[i];
      f << "run_" << i;
      for (const auto& [k, v] : sweep.items()) f << "," << csv_field(as_text(v[i]));
      f << fmt::format(",{:.6g},{},{},{:.12g},{},{},{},{}\n", r.wall, r.steps, csv_field(name),
                       r.value, std::isfinite(r.error) ? fmt::format("{:.6e}", r.error) : "",
                       std::isfinite(r.order) ? fmt::format("{:.4g}", r.order) : "",
                       verdict_name(verdicts[r.series].verdict), r.status);
    }
    f << std::flush;
    f.close();
    std::filesystem::rename(csv + ".tmp", csv);
    // what the plot needs besides the table: title, the keys that vary, the reference
    Json meta = {{"title", st.at("title")},
                 {"quantity", name},
                 {"column", column},
                 {"probe", probe.empty() ? Json() : Json(probe)},
                 {"scale", scale},
                 {"offset", offset},
                 {"varying_keys", shown},
                 {"series", series_key},
                 {"reference",
                  {{"type", type},
                   {"value", std::isfinite(vref) ? Json(vref) : Json()},
                   {"run", type == "finest" ? Json(n - 1) : Json()},
                   {"order", std::isfinite(order) ? Json(order) : Json()},
                   {"ratio", std::isfinite(ratio) ? Json(ratio) : Json()},
                   {"uncertainty", ref.value("uncertainty", 0.0)}}},
                 {"errors_reported", reported},
                 {"convergence", Json::array()}};
    for (size_t s = 0; s < series.size(); ++s)
      meta["convergence"].push_back({{"series", series_name[s]},
                                     {"runs", series[s]},
                                     {"converged", verdict_name(verdicts[s].verdict)},
                                     {"reason", verdicts[s].reason}});
    std::ofstream(out + "/study.json") << meta.dump(2) << "\n";
    // summary.json as a run writes one: the status of the whole study (numerical_failure when
    // a run failed), its steps and wall time, and the study as read
    {
      long steps = 0;
      double energy_error = 0;
      Json failed = Json::array();
      std::string message;
      for (size_t i = 0; i < n; ++i) {
        steps += rows[i].steps;
        energy_error = std::max(energy_error, rows[i].energy_error);
        if (rows[i].status != "ok") {
          failed.push_back(i);
          if (message.empty()) message = fmt::format("study run {}: {}", i, rows[i].message);
        }
      }
      Json sum = {
          {"status", code == 0 ? "ok" : "numerical_failure"},
          {"steps", steps},
          {"wall_time_s",
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()},
          {"ranks", Tpetra::getDefaultComm()->getSize()},
          {"max_energy_error", energy_error},
          {"runs", n},
          {"failed_runs", failed},
          {"study", st}};
      if (!message.empty()) sum["message"] = message;
      write_summary(out, sum);
    }
    if (reported)
      fmt::print(stderr, "study: reference {} = {:.10g} ({}); table {}\n", name, vref, type, csv);
    else
      fmt::print(stderr,
                 "study: NOT CONVERGED: the reference ({} = {:.10g}, {}) is not a converged "
                 "value, so no errors are reported; table {}\n",
                 name, vref, type, csv);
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
