#include "input/json_tree.hpp"

#include <cctype>
#include <cstdlib>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

Json parse_scalar(const std::string& raw) {
  const std::string t = trim(raw);
  if (t.size() >= 2 &&
      ((t.front() == '"' && t.back() == '"') || (t.front() == '\'' && t.back() == '\'')))
    return t.substr(1, t.size() - 2);
  if (t == "true" || t == "True") return true;
  if (t == "false" || t == "False") return false;
  if (!t.empty()) {
    char* end = nullptr;
    const long long i = std::strtoll(t.c_str(), &end, 10);
    if (*end == '\0') return i;
    const double d = std::strtod(t.c_str(), &end);
    if (*end == '\0') return d;
  }
  return t;
}

}  // namespace

Json parse_value(const std::string& text) {
  const std::string t = trim(text);
  if (!t.empty() && t.front() == '{') return parse_yaml_map(t, "the map");
  if (!t.empty() && t.front() == '[') {
    if (t.back() != ']') throw InputError(fmt::format("malformed list '{}': missing ']'", t));
    Json list = Json::array();
    const std::string inner = trim(t.substr(1, t.size() - 2));
    if (inner.empty()) return list;
    size_t start = 0;
    while (true) {
      const size_t comma = inner.find(',', start);
      list.push_back(parse_scalar(inner.substr(start, comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    // A list of integers and reals is a list of reals.
    bool any_real = false, all_number = true;
    for (const auto& v : list) {
      any_real |= v.is_number_float();
      all_number &= v.is_number();
    }
    if (any_real && all_number)
      for (auto& v : list) v = v.get<double>();
    return list;
  }
  return parse_scalar(t);
}

void apply_override(Json& scene, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(
        fmt::format("--set {}: expected KEY=VALUE, e.g. scene.mesh.cells=[16,16,8]", assignment));
  const std::string key = trim(assignment.substr(0, eq));
  Json value;
  try {
    value = parse_value(assignment.substr(eq + 1));
  } catch (const InputError& e) {
    throw InputError(fmt::format("--set {}: {}", key, e.what()));
  }
  if (key.rfind("scene.", 0) != 0)
    throw InputError(fmt::format("--set {}: keys start with 'scene.' (e.g. scene.time.end)", key));
  Json* node = &scene;
  std::string path = "scene";
  size_t start = 6;
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot - start);
    if (part.empty()) throw InputError(fmt::format("--set {}: empty key component", key));
    if (!node->is_object())
      throw InputError(fmt::format("--set {}: {} is a value, not a map", key, path));
    path += "." + part;
    if (dot == std::string::npos) {
      (*node)[part] = value;
      return;
    }
    node = &(*node)[part];
    if (node->is_null()) *node = Json::object();
    start = dot + 1;
  }
}

std::string describe(const Json& v) {
  if (v.is_string()) return "'" + v.get<std::string>() + "'";
  if (v.is_object()) return "a map";
  if (v.is_null()) return "nothing";
  return v.dump();
}

}  // namespace grip
