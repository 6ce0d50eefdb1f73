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

}  // namespace

Json parse_value(const std::string& text, const std::string& key) {
  const std::string t = trim(text);
  if (t.size() >= 2 &&
      ((t.front() == '"' && t.back() == '"') || (t.front() == '\'' && t.back() == '\'')))
    return parse_yaml_value(t, key);  // a quoted scalar: a string (YAML's escapes)
  if (!t.empty() && t.front() == '[' && t.back() != ']')
    throw InputError(fmt::format("malformed list '{}': missing ']'", t));
  if (!t.empty() && (t.front() == '{' || t.front() == '[')) {
    Json v = parse_yaml_value(t, key);
    if (v.is_array()) {
      // A list of integers and reals is a list of reals.
      bool any_real = false, all_number = true;
      for (const auto& x : v) {
        any_real |= x.is_number_float();
        all_number &= x.is_number();
      }
      if (any_real && all_number)
        for (auto& x : v) x = x.get<double>();
    }
    return v;
  }
  // a plain scalar, typed by the core schema; a text YAML reads as something else stays text
  try {
    const Json v = parse_yaml_value(t, key);
    if (!v.is_object() && !v.is_array() && !v.is_string()) return v;  // a string: as written
  } catch (const InputError&) {
  }
  // inf, nan and the like: numbers (the schema then says they are not finite)
  if (!t.empty()) {
    char* end = nullptr;
    const double d = std::strtod(t.c_str(), &end);
    if (*end == '\0') return d;
  }
  return t;
}

void apply_override(Json& scene, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(
        fmt::format("--set {}: expected KEY=VALUE, e.g. scene.mesh.cells=[16,16,8]", assignment));
  const std::string key = trim(assignment.substr(0, eq));
  Json value;
  try {
    value = parse_value(assignment.substr(eq + 1), key);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind("--set ", 0) == 0) throw;  // it names the key already
    throw InputError(fmt::format("--set {}: {}", key, what));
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
