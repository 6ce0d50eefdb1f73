// Keys a scene gives that its choices ignore (a material's E under neo_hookean, a mesh file with
// the box generator, ...): one warning line each, naming the key and the choice that ignores it.
#include <set>

#include "fmt/format.h"
#include "fmt/ranges.h"
#include "input/schema.hpp"

namespace grip {

namespace {

using Keys = std::set<std::string>;

std::string join(const Keys& k) {
  std::string s;
  for (const auto& x : k) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The keys of `node` outside `common` that the choice `node[selector]` (default `fallback`)
/// does not use, given what each choice uses.
void check_choice(const Json& node, const std::string& path, const std::string& selector,
                  const std::string& fallback, const Keys& common,
                  const std::map<std::string, Keys>& uses, std::vector<std::string>& out) {
  if (!node.is_object()) return;
  const std::string choice = node.contains(selector) && node.at(selector).is_string()
                                 ? node.at(selector).get<std::string>()
                                 : fallback;
  auto it = uses.find(choice);
  if (it == uses.end()) return;  // an unknown choice is the schema's error
  Keys every;
  for (const auto& [c, k] : uses) every.insert(k.begin(), k.end());
  for (const auto& [key, value] : node.items()) {
    if (key == selector || common.count(key) || !every.count(key) || it->second.count(key))
      continue;
    out.push_back(
        fmt::format("{}.{}: ignored with {}.{} = {}{}", path, key, path, selector, choice,
                    it->second.empty() ? std::string() : " (it uses " + join(it->second) + ")"));
  }
}

void material(const Json& m, const std::string& path, std::vector<std::string>& out) {
  check_choice(m, path, "model", "neo_hookean", {"density"},
               {{"linear_elastic", {"E", "nu"}},
                {"neo_hookean", {"C10", "bulk_modulus"}},
                {"mooney_rivlin", {"C10", "C01", "bulk_modulus"}}},
               out);
}

void element(const Json& e, const std::string& path, std::vector<std::string>& out) {
  check_choice(e, path, "formulation", "one_point_fbar",
               {"bulk_viscosity_linear", "bulk_viscosity_quadratic"},
               {{"reduced", {"hourglass_stiffness"}},
                {"full", {}},
                {"fbar", {}},
                {"assumed_strain", {}},
                {"one_point_fbar", {}}},
               out);
}

void contact_pair(const Json& c, const std::string& path, std::vector<std::string>& out) {
  check_choice(c, path, "area", "pcam", {}, {{"pcam", {"pcam_alpha", "pcam_gap"}}, {"nodal", {}}},
               out);
  if (c.contains("friction") && c.at("friction").contains("rate_temperature"))
    check_choice(c.at("friction").at("rate_temperature"), path + ".friction.rate_temperature",
                 "model", "none", {},
                 {{"none", {}},
                  {"savkoor", {"f_min", "h", "v_m", "v_eps"}},
                  {"wlf_savkoor", {"f_min", "h", "v_m", "v_eps", "C1", "C2", "T_ref"}},
                  {"table", {"file"}}},
                 out);
}

}  // namespace

std::vector<std::string> ignored_keys(const Json& s) {
  std::vector<std::string> out;
  if (!s.is_object()) return out;
  auto each = [&](const char* key, auto f) {
    if (s.contains(key) && s.at(key).is_object())
      for (const auto& [name, v] : s.at(key).items()) f(v, fmt::format("scene.{}.{}", key, name));
  };
  if (s.contains("mesh"))
    check_choice(
        s.at("mesh"), "scene.mesh", "generator", "box", {},
        {{"box", {"size", "cells", "z_grading", "x_grading", "y_grading"}},
         {"tapered_block", {"size", "cells", "z_grading", "x_grading", "y_grading", "top_size"}},
         {"gmsh", {"file"}},
         {"tire", {"tire", "pattern"}}},
        out);
  if (s.contains("mesh") && s.at("mesh").is_object() && s.at("mesh").contains("pattern"))
    check_choice(s.at("mesh").at("pattern"), "scene.mesh.pattern", "type", "smooth", {},
                 {{"smooth", {}},
                  {"ribs", {"grooves", "groove_width"}},
                  {"blocks", {"grooves", "groove_width", "pitches", "lateral_groove_width"}},
                  {"lugs", {"pitches", "lateral_groove_width", "lug_angle"}}},
                 out);
  if (s.contains("material")) material(s.at("material"), "scene.material", out);
  each("materials", [&](const Json& m, const std::string& p) { material(m, p, out); });
  if (s.contains("element")) element(s.at("element"), "scene.element", out);
  each("parts", [&](const Json& p, const std::string& path) { element(p, path, out); });
  each("constraints", [&](const Json& c, const std::string& p) {
    check_choice(c, p, "type", "", {"nodes", "amplitude"},
                 {{"displacement", {"component", "value"}},
                  {"velocity", {"component", "value"}},
                  {"rigid_plate", {"force", "fixed", "mass"}}},
                 out);
  });
  each("rigid_bodies", [&](const Json& b, const std::string& p) {
    if (b.contains("spin"))
      check_choice(b.at("spin"), p + ".spin", "type", "prescribed", {"amplitude", "inertia"},
                   {{"prescribed", {"angular_velocity"}}, {"free", {"torque"}}}, out);
  });
  each("membranes", [&](const Json& m, const std::string& p) {
    if (!m.is_object()) return;
    if (m.contains("axis") && m.contains("direction"))
      out.push_back(fmt::format(
          "{}.direction: ignored with {}.axis given (the reference direction is circumferential)",
          p, p));
    if (m.contains("axis_point") && !m.contains("axis"))
      out.push_back(fmt::format("{}.axis_point: ignored without {}.axis", p, p));
  });
  if (s.contains("initial_velocity"))
    check_choice(s.at("initial_velocity"), "scene.initial_velocity", "type", "none", {},
                 {{"none", {}}, {"rotation", {"axis", "point", "angular_velocity", "velocity"}}},
                 out);
  each("rigid_surfaces", [&](const Json& r, const std::string& p) {
    check_choice(r, p, "type", "", {"point", "velocity", "amplitude"},
                 {{"plane", {"normal"}}, {"cylinder", {"axis", "radius", "angular_velocity"}}},
                 out);
  });
  if (s.contains("contact") && s.at("contact").is_object()) {
    const Json& c = s.at("contact");
    if (c.contains("master") || c.contains("slave"))
      contact_pair(c, "scene.contact", out);
    else
      for (const auto& [name, pair] : c.items())
        if (pair.is_object()) contact_pair(pair, "scene.contact." + name, out);
  }
  if (s.contains("thermal") && s.at("thermal").is_object()) {
    const Json& t = s.at("thermal");
    const bool on =
        t.contains("enabled") && t.at("enabled").is_boolean() && t.at("enabled").get<bool>();
    if (!on) {
      // one line for the whole block (a thermal block kept switched off has many keys);
      // initial_temperature still gives the temperature outputs
      std::vector<std::string> keys;
      for (const auto& [key, v] : t.items())
        if (key != "enabled" && key != "initial_temperature") keys.push_back(key);
      if (keys.size() == 1)
        out.push_back(
            fmt::format("scene.thermal.{}: ignored with scene.thermal.enabled = false", keys[0]));
      else if (keys.size() > 1)
        out.push_back(fmt::format("scene.thermal: {} ignored with scene.thermal.enabled = false",
                                  fmt::join(keys, ", ")));
    } else {
      check_choice(t, "scene.thermal", "model", "columns", {},
                   {{"columns", {"columns"}}, {"layer", {"layer"}}}, out);
      if (t.contains("partition"))
        check_choice(t.at("partition"), "scene.thermal.partition", "type", "effusivity", {},
                     {{"effusivity", {"road_effusivity"}}, {"fixed", {"beta"}}}, out);
      // a temperature seen only through its transfer coefficient, which is 0 unless given
      auto zero = [&](const char* key) {
        return !t.contains(key) || (t.at(key).is_number() && t.at(key).get<double>() == 0.0);
      };
      if (t.contains("road_temperature") && zero("road_conductance"))
        out.push_back(
            "scene.thermal.road_temperature: ignored with scene.thermal.road_conductance = 0 "
            "(the road's temperature enters as road_conductance (T_road - T_s) at nodes in "
            "contact)");
      if (t.contains("air_temperature") && zero("convection"))
        out.push_back(
            "scene.thermal.air_temperature: ignored with scene.thermal.convection = 0 (the air's "
            "temperature enters as convection (T_air - T_s) at nodes out of contact)");
    }
  }
  return out;
}

}  // namespace grip
