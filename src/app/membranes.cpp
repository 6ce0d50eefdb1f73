#include "app/membranes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

namespace {

void vec3(const Json& j, double* v) {
  for (int d = 0; d < 3; ++d) v[d] = j.at(d).get<double>();
}

}  // namespace

Membranes::Membranes(const Json& membranes, const Mesh& mesh, const LocalMesh& lm) {
  for (const auto& [name, m] : membranes.items()) {
    const std::string path = "scene.membranes." + name;
    const std::string surface = m.at("surface");
    if (!mesh.surfaces.count(surface)) {
      std::string known;
      for (const auto& [k, v] : mesh.surfaces) known += (known.empty() ? "" : ", ") + k;
      if (known.empty()) known = "no surfaces";
      throw InputError(fmt::format("{}.surface: unknown surface '{}' (the mesh has: {}{})", path,
                                   surface, known, mesh.sets_note));
    }
    std::vector<RebarLayer> layers;
    for (const auto& [lname, l] : m.at("layers").items()) {
      RebarLayer r;
      r.stiffness = l.at("stiffness");
      r.angle_deg = l.at("angle");
      r.compression_factor = l.at("compression_factor");
      layers.push_back(r);
    }
    if (layers.empty())
      throw InputError(fmt::format("{}.layers: a membrane needs at least one cord layer", path));
    MembraneDirection dir;
    vec3(m.at("direction"), dir.direction);
    if (m.contains("axis")) {
      dir.circumferential = true;
      vec3(m.at("axis"), dir.axis);
      vec3(m.at("axis_point"), dir.point);
      const double a = std::sqrt(dir.axis[0] * dir.axis[0] + dir.axis[1] * dir.axis[1] +
                                 dir.axis[2] * dir.axis[2]);
      if (!(a > 0)) throw InputError(fmt::format("{}.axis: must not be the zero vector", path));
      for (double& c : dir.axis) c /= a;
    } else if (!(std::abs(dir.direction[0]) + std::abs(dir.direction[1]) +
                     std::abs(dir.direction[2]) >
                 0)) {
      throw InputError(fmt::format("{}.direction: must not be the zero vector", path));
    }
    std::vector<std::array<int, 4>> quads = lm.surfaces.at(surface).faces;
    const double mpa = m.at("mass_per_area");
    try {
      entries_.push_back({name, std::make_unique<MembraneBlock>(std::move(quads), lm.x0.data(),
                                                                layers, dir, mpa)});
    } catch (const std::invalid_argument& e) {
      throw InputError(fmt::format("{}: {} of surface '{}'", path, e.what(), surface));
    }
  }
  energy_.assign(entries_.size(), 0.0);
}

void Membranes::add_lumped_mass(double* mass) const {
  for (const auto& e : entries_) e.block->add_lumped_mass(mass);
}

void Membranes::add_stiffness_row_sums(double* rows) const {
  for (const auto& e : entries_) e.block->add_stiffness_row_sums(rows);
}

double Membranes::stable_step(const double* rows, const double* mass, int num_owned) const {
  double w2 = 0;  // omega_max^2 <= max_i rows_i / m_i
  for (int i = 0; i < num_owned; ++i)
    for (int d = 0; d < 3; ++d)
      if (mass[i] > 0) w2 = std::max(w2, rows[3 * i + d] / mass[i]);
  return w2 > 0 ? 2.0 / std::sqrt(w2) : 1e300;
}

double Membranes::scale_mass(const double* rows, double* mass, int num_owned, double dt,
                             int& nodes) const {
  double added = 0;
  nodes = 0;
  for (int i = 0; i < num_owned; ++i) {
    const double r =
        std::max({rows[3 * i], rows[3 * i + 1], rows[3 * i + 2]});  // the stiffest component
    const double needed = 0.25 * r * dt * dt;
    if (needed > mass[i]) {
      added += needed - mass[i];
      mass[i] = needed;
      ++nodes;
    }
  }
  return added;
}

double Membranes::add_forces(const double* x0, const double* u, double* f, bool energies) {
  double total = 0;
  for (size_t k = 0; k < entries_.size(); ++k) {
    const MembraneStepResult r = entries_[k].block->add_forces(x0, u, f, energies);
    energy_[k] = r.strain_energy;
    total += r.strain_energy;
  }
  return total;
}

}  // namespace grip
