#include "app/parts.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

Material build_material(const Json& m, const std::string& path) {
  const std::string model = m.at("model");
  if (model == "linear_elastic") {
    for (const char* k : {"E", "nu"})
      if (!m.contains(k))
        throw InputError(fmt::format("{}.{}: required for model linear_elastic", path, k));
    return LinearElastic{m["E"].get<double>(), m["nu"].get<double>()};
  }
  if (model == "neo_hookean")
    return NeoHookean{m["C10"].get<double>(), m["bulk_modulus"].get<double>()};
  return MooneyRivlin{m["C10"].get<double>(), m["C01"].get<double>(),
                      m["bulk_modulus"].get<double>()};
}

Prony build_prony(const Json& m, const std::string& path) {
  Prony p;
  if (!m.contains("viscoelastic")) return p;
  const std::string at = path + ".viscoelastic";
  const Json& v = m.at("viscoelastic");
  if (m.at("model") == "linear_elastic")
    throw InputError(fmt::format(
        "{}: needs a hyperelastic model (neo_hookean or mooney_rivlin), not linear_elastic", at));
  for (const char* k : {"g", "tau"})
    if (!v.contains(k))
      throw InputError(fmt::format("{}.{}: required (a list, one value per Prony term)", at, k));
  const std::vector<double> g = v.at("g"), tau = v.at("tau");
  if (g.size() > size_t(Prony::kMaxTerms))
    throw InputError(
        fmt::format("{}.g: at most {} Prony terms (got {})", at, Prony::kMaxTerms, g.size()));
  if (tau.size() != g.size())
    throw InputError(fmt::format(
        "{}.tau: {} relaxation times for {} relative moduli (one per term, equal lengths)", at,
        tau.size(), g.size()));
  double sum = 0;
  for (double x : g) sum += x;
  if (!(sum < 1.0))
    throw InputError(
        fmt::format("{}.g: the relative moduli must sum to less than 1 (got {})", at, sum));
  p.n = static_cast<int>(g.size());
  for (int i = 0; i < p.n; ++i) p.g[i] = g[i], p.tau[i] = tau[i];
  return p;
}

namespace {

ElementParams element_params(const Json& el, double density) {
  ElementParams p;
  const std::string form = el.at("formulation");
  p.formulation = form == "reduced"          ? Formulation::Reduced
                  : form == "full"           ? Formulation::Full
                  : form == "assumed_strain" ? Formulation::AssumedStrain
                  : form == "one_point_fbar" ? Formulation::OnePointFbar
                                             : Formulation::Fbar;
  p.density = density;
  p.hourglass_stiffness = el.at("hourglass_stiffness");
  p.bv_linear = el.at("bulk_viscosity_linear");
  p.bv_quadratic = el.at("bulk_viscosity_quadratic");
  return p;
}

std::string known_keys(const Json& j) {
  std::string s;
  for (const auto& [k, v] : j.items()) s += (s.empty() ? "" : ", ") + k;
  return s.empty() ? "none" : s;
}

}  // namespace

ElementParts::ElementParts(const Json& scene, const Mesh& mesh, LocalMesh& lm) {
  static const Json kNone = Json::object();
  const Json& parts = scene.contains("parts") ? scene.at("parts") : kNone;
  num_elements_ = static_cast<int>(lm.hex.size());
  part_of_.assign(num_elements_, -1);
  index_in_part_.assign(num_elements_, -1);
  if (parts.empty()) {
    // the single-part form: every element, in the local order (the block sees what one
    // block always saw)
    const Json& mat = scene.at("material");
    Part p;
    p.name = "all";
    p.elements.resize(num_elements_);
    for (int e = 0; e < num_elements_; ++e)
      p.elements[e] = e, part_of_[e] = 0, index_in_part_[e] = e;
    p.block = std::make_unique<ElementBlock>(
        std::move(lm.hex), lm.x0.data(), build_material(mat, "scene.material"),
        element_params(scene.at("element"), mat.at("density")), build_prony(mat, "scene.material"));
    parts_.push_back(std::move(p));
  } else {
    named_ = true;
    const Json& materials = scene.at("materials");
    // checked on the global mesh, which every rank holds: every rank raises the same error
    std::vector<int> global_part(mesh.num_elements(), -1);
    std::vector<std::string> names;
    for (const auto& [name, pj] : parts.items()) {
      const std::string path = "scene.parts." + name;
      const std::string set = pj.at("elements");
      const std::string mat = pj.at("material");
      if (set != "all" && !mesh.element_sets.count(set)) {
        std::string known = "all";
        for (const auto& [k, v] : mesh.element_sets) known += ", " + k;
        throw InputError(fmt::format("{}.elements: unknown element set '{}' (the mesh has: {}{})",
                                     path, set, known, mesh.sets_note));
      }
      if (!materials.contains(mat))
        throw InputError(fmt::format("{}.material: unknown material '{}' (scene.materials has: {})",
                                     path, mat, known_keys(materials)));
      std::vector<int> every;
      if (set == "all") {
        every.resize(mesh.num_elements());
        for (int e = 0; e < mesh.num_elements(); ++e) every[e] = e;
      }
      for (int e : set == "all" ? every : mesh.element_sets.at(set)) {
        if (global_part[e] >= 0)
          throw InputError(
              fmt::format("{}.elements: {} is also in part '{}' (an element "
                          "belongs to one part)",
                          path, mesh.element_name(e), names[global_part[e]]));
        global_part[e] = static_cast<int>(names.size());
      }
      names.push_back(name);
    }
    for (int e = 0; e < mesh.num_elements(); ++e)
      if (global_part[e] < 0)
        throw InputError(
            fmt::format("scene.parts: {} is in no part (every element needs "
                        "one: add a part for its element set, e.g. `all`)",
                        mesh.element_name(e)));
    int k = 0;
    for (const auto& [name, pj] : parts.items()) {
      Part p;
      p.name = name;
      std::vector<std::array<int, 8>> conn;
      for (int e = 0; e < num_elements_; ++e)
        if (global_part[lm.elem_gid[e]] == k) {
          part_of_[e] = k;
          index_in_part_[e] = static_cast<int>(p.elements.size());
          p.elements.push_back(e);
          conn.push_back(lm.hex[e]);
        }
      const std::string mat = pj.at("material");
      const Json& mj = materials.at(mat);
      p.block = std::make_unique<ElementBlock>(
          std::move(conn), lm.x0.data(), build_material(mj, "scene.materials." + mat),
          element_params(pj, mj.at("density")), build_prony(mj, "scene.materials." + mat));
      parts_.push_back(std::move(p));
      ++k;
    }
    lm.hex.clear();
  }
  part_energy_.assign(parts_.size(), 0.0);
}

ElementStepResult ElementParts::internal_forces(const double* u, const double* v, double* f,
                                                bool energies, double dt) {
  if (parts_.size() == 1) {
    ElementStepResult r = parts_[0].block->internal_forces(u, v, f, energies, dt);
    if (energies) part_energy_[0] = r.strain_energy + r.hourglass_energy;
    if (named_) {
      if (r.dt_element >= 0) r.dt_element = parts_[0].elements[r.dt_element];
      if (r.inverted >= 0) r.inverted = parts_[0].elements[r.inverted];
    }
    return r;
  }
  ElementStepResult all;
  for (size_t k = 0; k < parts_.size(); ++k) {
    const Part& p = parts_[k];
    const ElementStepResult r = p.block->internal_forces(u, v, f, energies, dt);
    if (r.dt_min < all.dt_min) {
      all.dt_min = r.dt_min;
      all.dt_element = r.dt_element >= 0 ? p.elements[r.dt_element] : -1;
    }
    all.viscous_power += r.viscous_power;
    all.viscoelastic_dissipation += r.viscoelastic_dissipation;
    all.strain_energy += r.strain_energy;
    all.hourglass_energy += r.hourglass_energy;
    if (all.inverted < 0 && r.inverted >= 0) {
      all.inverted = p.elements[r.inverted];
      all.inverted_J = r.inverted_J;
    }
    if (energies) part_energy_[k] = r.strain_energy + r.hourglass_energy;
  }
  return all;
}

bool ElementParts::viscoelastic() const {
  for (const auto& p : parts_)
    if (p.block->viscoelastic()) return true;
  return false;
}

int ElementParts::state_size() const {
  int n = 0;
  for (const auto& p : parts_)
    if (p.block->viscoelastic())
      n = std::max(n, p.block->state_points() * p.block->prony().stride());
  return n;
}

void ElementParts::export_state(double* per_element) const {
  const size_t n = state_size();
  std::fill(per_element, per_element + n * num_elements_, 0.0);
  for (const auto& p : parts_) {
    if (!p.block->viscoelastic()) continue;
    const size_t m = size_t(p.block->state_points()) * p.block->prony().stride();
    const std::vector<double>& s = p.block->viscoelastic_state();
    for (size_t j = 0; j < p.elements.size(); ++j)
      std::copy(&s[m * j], &s[m * j] + m, per_element + n * size_t(p.elements[j]));
  }
}

void ElementParts::import_state(const double* per_element) {
  const size_t n = state_size();
  for (auto& p : parts_) {
    if (!p.block->viscoelastic()) continue;
    const size_t m = size_t(p.block->state_points()) * p.block->prony().stride();
    std::vector<double>& s = p.block->viscoelastic_state();
    for (size_t j = 0; j < p.elements.size(); ++j)
      std::copy(per_element + n * size_t(p.elements[j]),
                per_element + n * size_t(p.elements[j]) + m, &s[m * j]);
  }
}

void ElementParts::add_lumped_mass(double* mass) const {
  for (const auto& p : parts_) p.block->add_lumped_mass(mass);
}

void ElementParts::release_setup_data() {
  for (auto& p : parts_) p.block->release_setup_data();
}

void ElementParts::element_fields(const double* u, double* stress6, double* sed) const {
  if (parts_.size() == 1 && !named_) {
    parts_[0].block->element_fields(u, stress6, sed);
    return;
  }
  std::vector<double> s, w;
  for (const auto& p : parts_) {
    const size_t n = p.elements.size();
    s.resize(6 * n);
    w.resize(n);
    p.block->element_fields(u, s.data(), w.data());
    for (size_t j = 0; j < n; ++j) {
      std::copy(&s[6 * j], &s[6 * j] + 6, stress6 + 6 * size_t(p.elements[j]));
      sed[p.elements[j]] = w[j];
    }
  }
}

std::vector<double> ElementParts::reference_stable_steps() const {
  std::vector<double> dt(num_elements_, 0.0);
  for (const auto& p : parts_) {
    const std::vector<double> d = p.block->reference_stable_steps();
    for (size_t j = 0; j < d.size(); ++j) dt[p.elements[j]] = d[j];
  }
  return dt;
}

double ElementParts::scale_density(const std::vector<double>& factor) {
  double added = 0;
  for (auto& p : parts_) {
    std::vector<double> f(p.elements.size());
    for (size_t j = 0; j < f.size(); ++j) f[j] = factor[p.elements[j]];
    added += p.block->scale_density(f);
  }
  return added;
}

}  // namespace grip
