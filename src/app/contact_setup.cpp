#include "app/contact_setup.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "app/constraints.hpp"
#include "common/error.hpp"
#include "fmt/format.h"
#include "input/json_tree.hpp"

namespace grip {

namespace {

std::array<double, 3> vec3(const Json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

}  // namespace

ContactSetup build_contact(const Json& scene, const Json& c, const std::string& cpath,
                           const Mesh& mesh, const LocalMesh& lm, const ElementParts& parts,
                           const double* mass, NodeExchange& ex, const std::string& scene_dir) {
  ContactSetup out;
  const Json& surfaces = scene.at("rigid_surfaces");
  const std::string master = c.at("master");
  if (!surfaces.contains(master)) {
    std::string known;
    for (const auto& [k, v] : surfaces.items()) known += (known.empty() ? "" : ", ") + k;
    throw InputError(
        fmt::format("{}.master: unknown rigid surface '{}' (scene.rigid_surfaces "
                    "has: {})",
                    cpath, master, known.empty() ? "none" : known));
  }
  const Json& r = surfaces.at(master);
  const std::string rpath = "scene.rigid_surfaces." + master;
  RigidSurface rs;
  rs.type = r.at("type") == "plane" ? RigidSurface::Type::Plane : RigidSurface::Type::Cylinder;
  auto unit = [&](const char* key, double* out) {
    const auto v = vec3(r.at(key));
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(l > 0)) throw InputError(fmt::format("{}.{}: must be a nonzero vector", rpath, key));
    for (int k = 0; k < 3; ++k) out[k] = v[k] / l;
  };
  const auto pt = vec3(r.at("point")), vel = vec3(r.at("velocity"));
  std::copy(pt.begin(), pt.end(), rs.point);
  std::copy(vel.begin(), vel.end(), rs.velocity);
  unit("normal", rs.normal);
  unit("axis", rs.axis);
  if (rs.type == RigidSurface::Type::Cylinder) {
    if (!r.contains("radius")) throw InputError(rpath + ".radius: required for type cylinder");
    rs.radius = r.at("radius");
  }
  rs.omega = r.at("angular_velocity");
  rs.amp = amplitude_from(r.at("amplitude"), rpath + ".amplitude");
  const Json& sa = r.at("slip_angle");
  rs.slip_angle = sa.at("value").get<double>() * M_PI / 180.0;
  rs.slip_amp = amplitude_from(sa.at("amplitude"), rpath + ".slip_angle.amplitude");
  if (rs.slip_angle != 0.0 && rs.type != RigidSurface::Type::Plane)
    throw InputError(rpath + ".slip_angle: turns a plane's velocity; type is cylinder");

  // slave faces: the named surfaces, `sides` expanded where the mesh lacks it; each face once
  std::vector<std::array<int, 4>> faces;
  std::vector<int> elems;
  std::map<std::array<int, 4>, int> seen, seen_global;
  if (c.at("slave").empty())
    throw InputError(fmt::format(
        "{}.slave: must name at least one surface of the mesh (e.g. [bottom]); got []", cpath));
  for (const auto& name_j : c.at("slave")) {
    const std::string name = name_j;
    std::vector<std::string> parts = {name};
    if (name == "sides" && !mesh.surfaces.count("sides")) parts = {"xmin", "xmax", "ymin", "ymax"};
    for (const auto& part : parts) {
      if (!mesh.surfaces.count(part)) {
        std::string known;
        for (const auto& [k, v] : mesh.surfaces) known += (known.empty() ? "" : ", ") + k;
        if (known.empty()) known = "no surfaces";
        throw InputError(fmt::format("{}.slave: unknown surface '{}' (the mesh has: {}{})", cpath,
                                     part, known, mesh.sets_note));
      }
      for (const auto& gf : mesh.surfaces.at(part).faces) {
        std::array<int, 4> key = gf;
        std::sort(key.begin(), key.end());
        if (seen_global.emplace(key, 1).second) out.slave_faces_global.push_back(gf);
      }
      const QuadSurface& q = lm.surfaces.at(part);
      for (size_t f = 0; f < q.faces.size(); ++f) {
        std::array<int, 4> key = q.faces[f];
        std::sort(key.begin(), key.end());
        if (seen.emplace(key, 1).second) {
          faces.push_back(q.faces[f]);
          elems.push_back(q.elements[f]);
        }
      }
    }
  }
  // element stiffness estimate of a face: M A_f^2 / V_e (LS-DYNA's segment stiffness form)
  std::vector<double> kf(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    const double* X = lm.x0.data();
    double d1[3], d2[3];
    for (int k = 0; k < 3; ++k) {
      d1[k] = X[3 * faces[f][2] + k] - X[3 * faces[f][0] + k];
      d2[k] = X[3 * faces[f][3] + k] - X[3 * faces[f][1] + k];
    }
    const double a[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                         d1[0] * d2[1] - d1[1] * d2[0]};
    const double A2 = 0.25 * (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    kf[f] = parts.wave_modulus(elems[f]) * A2 / parts.volume(elems[f]);
  }
  ContactParams prm;
  prm.penalty_scale = c.at("penalty_scale");
  prm.damping = c.at("damping");
  prm.pcam = c.at("area") == "pcam";
  prm.pcam_alpha = c.at("pcam_alpha");
  prm.pcam_gap = c.at("pcam_gap");
  prm.pcam_penetrated_floor = c.at("pcam_floor").get<std::string>() == "penetrated";
  const Json& fr = c.at("friction");
  prm.elastic_slip = fr.at("elastic_slip");
  prm.stick_damping = fr.at("stick_damping");
  FrictionLaw& law = prm.law;
  law.mu0 = fr.at("mu0");
  law.p_ref = fr.at("p_ref");
  law.k = fr.at("k");
  law.p_floor = fr.at("p_floor");
  law.mu_max = fr.at("mu_max");
  const Json& rt = fr.at("rate_temperature");
  const std::string model = rt.at("model");
  law.model = model == "none"      ? FrictionLaw::Model::None
              : model == "savkoor" ? FrictionLaw::Model::Savkoor
              : model == "table"   ? FrictionLaw::Model::Table
                                   : FrictionLaw::Model::WlfSavkoor;
  law.f_min = rt.at("f_min");
  law.h = rt.at("h");
  law.v_m = rt.at("v_m");
  law.v_eps = rt.at("v_eps");
  law.C1 = rt.at("C1");
  law.C2 = rt.at("C2");
  law.T_ref = rt.at("T_ref");
  const double T0 = scene.at("thermal").at("initial_temperature");
  if (law.model == FrictionLaw::Model::WlfSavkoor && !(T0 - law.T_ref > -law.C2))
    throw InputError(
        fmt::format("scene.thermal.initial_temperature: T - T_ref = {} K is at or "
                    "below the WLF pole -C2 = {} K ({}.friction."
                    "rate_temperature)",
                    num(T0 - law.T_ref), num(-law.C2), cpath));
  if (law.model == FrictionLaw::Model::Table) {
    if (!rt.contains("file"))
      throw InputError(cpath + ".friction.rate_temperature.file: required for model table");
    std::filesystem::path f = rt.at("file").get<std::string>();
    if (f.is_relative()) f = std::filesystem::path(scene_dir) / f;
    read_friction_table(f.string(), law, cpath + ".friction.rate_temperature.file");
  }
  out.T0 = T0;
  out.pair = std::make_unique<ContactPair>(std::move(faces), std::move(kf), lm.x0.data(), mass,
                                           lm.num_local(), lm.num_owned, rs, prm,
                                           [&ex](double* a, int nc) { ex.sum_to_owned(a, nc); });
  return out;
}

namespace {

// the named form: a non-empty map without the single pair's slave and master (its entries are
// the pairs, checked by resolve_contact)
bool named_pairs(const Json& contact) {
  return contact.is_object() && !contact.empty() && !contact.contains("slave") &&
         !contact.contains("master");
}

}  // namespace

std::vector<std::pair<std::string, Json>> contact_pairs(const Json& scene) {
  std::vector<std::pair<std::string, Json>> out;
  if (!scene.contains("contact")) return out;
  const Json& c = scene.at("contact");
  if (named_pairs(c)) {
    for (const auto& [name, pair] : c.items()) out.emplace_back(name, pair);
  } else {
    out.emplace_back("", c);
  }
  return out;
}

Json resolve_contact(const Json& contact, const SchemaNode& pair_schema) {
  if (!named_pairs(contact)) return validate(contact, pair_schema, "scene.contact");
  std::string names;
  for (const auto& [name, pair] : contact.items())
    if (pair.is_object()) names += (names.empty() ? "" : ", ") + name;
  for (const auto& [name, pair] : contact.items()) {
    const bool pair_key = std::any_of(pair_schema.children.begin(), pair_schema.children.end(),
                                      [&name = name](const auto& c) { return c.first == name; });
    if (pair_key)
      throw InputError(fmt::format(
          "scene.contact.{}: a key of one contact pair, beside named pairs ({}): set it in each "
          "pair (scene.contact.<pair>.{}), or give scene.contact.slave and master for one pair",
          name, names.empty() ? "none" : names, name));
    if (!pair.is_object())
      throw InputError(fmt::format(
          "scene.contact.{}: must be a contact pair, a map with slave, master, ... (got {})", name,
          describe(pair)));
  }
  Json out = Json::object();
  for (const auto& [name, pair] : contact.items())
    out[name] = validate(pair, pair_schema, "scene.contact." + name);
  return out;
}

}  // namespace grip
