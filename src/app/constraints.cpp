// Prescribed motions and rigid plates (scene.constraints); theory: docs/theory.md section 1.
#include "app/constraints.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

namespace {

const char* kXYZ[3] = {"x", "y", "z"};

int component_mask(const std::string& c) {
  return c == "x" ? 1 : c == "y" ? 2 : c == "z" ? 4 : 7;
}
int component_index(const std::string& c) {
  return c == "x" ? 0 : c == "y" ? 1 : 2;
}

}  // namespace

Amplitude amplitude_from(const Json& j, const std::string& path) {
  Amplitude a;
  const std::string t = j.at("type");
  a.type = t == "ramp"          ? Amplitude::Type::Ramp
           : t == "smooth_step" ? Amplitude::Type::SmoothStep
           : t == "sine"        ? Amplitude::Type::Sine
           : t == "table"       ? Amplitude::Type::Table
                                : Amplitude::Type::Constant;
  a.start = j.at("start");
  a.end = j.at("end");
  a.frequency = j.at("frequency");
  if (a.type == Amplitude::Type::Table) {
    for (const char* k : {"times", "values"})
      if (!j.contains(k))
        throw InputError(fmt::format("{}.{}: required for a table amplitude", path, k));
    a.times = j.at("times").get<std::vector<double>>();
    a.values = j.at("values").get<std::vector<double>>();
    if (a.times.size() != a.values.size())
      throw InputError(fmt::format("{}.values: {} values for {} times (one value per time)", path,
                                   a.values.size(), a.times.size()));
    if (a.times.size() < 2)
      throw InputError(fmt::format("{}.times: a table amplitude needs at least 2 points (got {})",
                                   path, a.times.size()));
    for (size_t k = 1; k < a.times.size(); ++k)
      if (!(a.times[k] > a.times[k - 1]))
        throw InputError(fmt::format("{}.times: must increase (times[{}] = {} after {})", path, k,
                                     num(a.times[k]), num(a.times[k - 1])));
    return a;
  }
  if (a.type == Amplitude::Type::Sine && !(a.frequency > 0))
    throw InputError(
        fmt::format("{}.frequency: must be > 0 for a sine amplitude (got {})", path, a.frequency));
  if (a.type != Amplitude::Type::Constant && a.type != Amplitude::Type::Sine && !(a.end > a.start))
    throw InputError(fmt::format("{}.end: must be > start ({}) for a {} amplitude (got {})", path,
                                 a.start, t, a.end));
  return a;
}

const std::vector<int>& node_set(const Mesh& mesh, const LocalMesh& lm, const std::string& name,
                                 const std::string& path) {
  auto it = lm.node_sets.find(name);
  if (it == lm.node_sets.end() || !mesh.node_sets.count(name)) {
    std::string known;
    for (const auto& [k, s] : mesh.node_sets) known += (known.empty() ? "" : ", ") + k;
    throw InputError(fmt::format("{}: unknown node set '{}' (the mesh has: {}{})", path, name,
                                 known, mesh.sets_note));
  }
  return it->second;
}

// ---- prescribed motion -------------------------------------------------------------------

PrescribedMotion::PrescribedMotion(std::string name, bool velocity, int mask, double value,
                                   Amplitude amp)
    : velocity_(velocity), mask_(mask), value_(value), amp_(amp) {
  name_ = std::move(name);
}

// v(n+1/2) = value amp(t + dt/2) (velocity) or (value amp(t + dt) - u(n)) / dt (displacement);
// reaction R = m (v(n+1/2) - v(n-1/2)) / dt_avg - f(n), the force the constraint adds.
void PrescribedMotion::impose(const StepTimes& st, NodalFields& nf, NodeExchange&, bool,
                              PowerPair& power) {
  std::fill(reaction_, reaction_ + 3, 0.0);
  for (int d = 0; d < 3; ++d) {
    if (!(mask_ & (1 << d))) continue;
    for (size_t k = 0; k < nodes_.size(); ++k) {
      if (!(node_mask_[k] & (1 << d))) continue;
      const int i = nodes_[k];
      double& vi = nf.v[3 * i + d];
      if (velocity_)
        vi = value_ * amp_(st.t + 0.5 * st.dt_next);
      else
        vi = (value_ * amp_(st.t + st.dt_next) - nf.u[3 * i + d]) / st.dt_next;
      const double R = st.dt_avg > 0
                           ? nf.mass[i] * (vi - nf.v_prev[3 * i + d]) / st.dt_avg - nf.f[3 * i + d]
                           : -nf.f[3 * i + d];
      reaction_[d] += R;
      power.prev += R * nf.v_prev[3 * i + d];
      power.next += R * vi;
    }
  }
}

void PrescribedMotion::columns(std::vector<std::string>& names) const {
  for (int d = 0; d < 3; ++d) names.push_back(fmt::format("reaction_{}_{}", name_, kXYZ[d]));
}

void PrescribedMotion::values(NodeExchange& ex, std::vector<double>& row) const {
  double R[3] = {reaction_[0], reaction_[1], reaction_[2]};
  ex.sum(R, 3);
  row.insert(row.end(), R, R + 3);
}

// ---- rigid plate ---------------------------------------------------------------------------

RigidPlate::RigidPlate(std::string name, std::vector<int> owned_nodes, const double force[3],
                       const bool fixed[3], double added_mass, Amplitude amp)
    : nodes_(std::move(owned_nodes)), added_mass_(added_mass), amp_(amp) {
  name_ = std::move(name);
  std::copy(force, force + 3, force_);
  std::copy(fixed, fixed + 3, fixed_);
}

void RigidPlate::setup(const NodalFields& nf, NodeExchange& ex) {
  double m = 0;
  for (int i : nodes_) m += nf.mass[i];
  ex.sum(&m, 1);
  mass_ = m + added_mass_;
  if (!(mass_ > 0))
    throw InputError(fmt::format(
        "scene.constraints.{}.nodes: the plate's nodes have no mass (nodes of no element) and "
        "scene.constraints.{}.mass is 0: give the plate a mass",
        name(), name()));
}

// The body's velocity: M (v(n+1/2) - v(n-1/2)) / dt_avg = sum of its nodes' forces + applied
// force amp(t) F; reaction = what holds its fixed components.
void RigidPlate::impose(const StepTimes& st, NodalFields& nf, NodeExchange& ex, bool root,
                        PowerPair& power) {
  double F[3] = {0, 0, 0};
  for (int i : nodes_)
    for (int d = 0; d < 3; ++d) F[d] += nf.f[3 * i + d];
  ex.sum(F, 3);
  const double a = amp_(st.t);
  for (int d = 0; d < 3; ++d) {
    v_prev_[d] = v_[d];
    if (fixed_[d]) {
      v_[d] = 0;
    } else {
      v_[d] += st.dt_avg * (F[d] + a * force_[d]) / mass_;
    }
    reaction_[d] = st.dt_avg > 0 ? mass_ * (v_[d] - v_prev_[d]) / st.dt_avg - F[d] : -F[d];
    // every rank knows the plate; its power enters the sum over ranks once
    if (root) {
      power.prev += reaction_[d] * v_prev_[d];
      power.next += reaction_[d] * v_[d];
    }
    for (int i : nodes_) nf.v[3 * i + d] = v_[d];
  }
}

void RigidPlate::advance(double dt) {
  for (int d = 0; d < 3; ++d) u_[d] += dt * v_[d];
}

void RigidPlate::columns(std::vector<std::string>& names) const {
  for (int d = 0; d < 3; ++d) names.push_back(fmt::format("reaction_{}_{}", name_, kXYZ[d]));
  for (int d = 0; d < 3; ++d) names.push_back(fmt::format("displacement_{}_{}", name_, kXYZ[d]));
}

void RigidPlate::values(NodeExchange&, std::vector<double>& row) const {
  row.insert(row.end(), reaction_, reaction_ + 3);
  row.insert(row.end(), u_, u_ + 3);
}

void RigidPlate::add_kinetic_energy(double w_prev, double& KE) const {
  for (int d = 0; d < 3; ++d) {
    const double vn = v_prev_[d] + w_prev * (v_[d] - v_prev_[d]);
    KE += 0.5 * added_mass_ * vn * vn;
  }
}

void RigidPlate::save(std::vector<double>& buf) const {
  for (const double* a : {u_, v_, v_prev_, reaction_}) buf.insert(buf.end(), a, a + 3);
}

void RigidPlate::load(const std::vector<double>& buf, size_t& pos) {
  for (double* a : {u_, v_, v_prev_, reaction_}) {
    if (pos + 3 > buf.size()) throw std::runtime_error("checkpoint: plate state truncated");
    std::copy(buf.begin() + pos, buf.begin() + pos + 3, a);
    pos += 3;
  }
}

// ---- builder -------------------------------------------------------------------------------

void check_node_overlaps(const Json& constraints, const Json& bodies, const Mesh& mesh) {
  const size_t N = mesh.x0.size() / 3;
  auto set_of = [&](const Json& entry) -> const std::vector<int>* {
    auto it = mesh.node_sets.find(entry.at("nodes").get<std::string>());
    return it == mesh.node_sets.end() ? nullptr : &it->second;  // unknown: node_set() says so
  };
  std::vector<std::string> plate_of(N);
  for (const auto& [name, c] : constraints.items())
    if (c.at("type") == "rigid_plate")
      if (const auto* nodes = set_of(c))
        for (int g : *nodes) {
          if (!plate_of[g].empty())
            throw InputError(
                fmt::format("scene.constraints.{}.nodes: node {} is also on the rigid "
                            "plate '{}' (a node belongs to one plate)",
                            name, g, plate_of[g]));
          plate_of[g] = name;
        }
  std::vector<std::pair<std::string, Json>> entries;
  for (const auto& [name, c] : constraints.items()) entries.emplace_back(name, c);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    const Json& c = it->second;
    if (c.at("type") == "rigid_plate" || !c.contains("component")) continue;
    const auto* nodes = set_of(c);
    if (!nodes) continue;
    const int mask = component_mask(c.at("component"));
    const double value = c.at("value");
    for (int g : *nodes) {
      if (plate_of[g].empty()) continue;
      bool consistent = value == 0.0;
      for (int d = 0; d < 3; ++d)
        if (mask & (1 << d)) {
          bool fixed = false;
          for (const auto& comp : constraints.at(plate_of[g]).at("fixed"))
            fixed |= component_index(comp) == d;
          consistent &= fixed;
        }
      if (!consistent)
        throw InputError(
            fmt::format("scene.constraints.{}.nodes: node {} is on the rigid plate '{}' (a "
                        "plate's nodes move with the plate; only a zero motion of a component "
                        "the plate holds fixed may overlap it)",
                        it->first, g, plate_of[g]));
    }
  }
  if (bodies.empty()) return;
  std::vector<std::string> held(N);
  for (const auto& [name, c] : constraints.items())
    if (const auto* nodes = set_of(c))
      for (int g : *nodes) held[g] = "scene.constraints." + name;
  for (const auto& [name, b] : bodies.items())
    if (const auto* nodes = set_of(b))
      for (int g : *nodes) {
        const std::string path = "scene.rigid_bodies." + name;
        if (!held[g].empty())
          throw InputError(fmt::format(
              "{}.nodes: node {} is also held by {} (a body's nodes move with the body only)", path,
              g, held[g]));
        held[g] = path;
      }
}

std::vector<std::unique_ptr<Constraint>> build_constraints(const Json& constraints,
                                                           const Mesh& mesh, const LocalMesh& lm) {
  auto owned_only = [&](const std::vector<int>& nodes) {
    std::vector<int> o;
    for (int i : nodes)
      if (i < lm.num_owned) o.push_back(i);
    return o;
  };
  // the overlaps that cannot hold are check_node_overlaps' input errors (on the global mesh)
  std::vector<int> taken(lm.num_local(), 0);  // bit d: component d has a motion
  std::vector<char> on_plate(lm.num_local(), 0);
  for (const auto& [name, c] : constraints.items())
    if (c.at("type") == "rigid_plate")
      for (int i : node_set(mesh, lm, c.at("nodes"), "scene.constraints." + name + ".nodes"))
        on_plate[i] = 1;
  // the entries from the last to the first: a later entry takes the components it shares
  std::vector<std::unique_ptr<PrescribedMotion>> motions;
  std::vector<std::unique_ptr<RigidPlate>> plates;
  std::vector<std::pair<std::string, Json>> entries;
  for (const auto& [name, c] : constraints.items()) entries.emplace_back(name, c);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    const std::string& name = it->first;
    const Json& c = it->second;
    const std::string path = "scene.constraints." + name;
    const std::string type = c.at("type");
    const auto& nodes = node_set(mesh, lm, c.at("nodes"), path + ".nodes");
    if (type == "rigid_plate") {
      double F[3];
      bool fixed[3] = {false, false, false};
      for (int d = 0; d < 3; ++d) F[d] = c.at("force")[d].get<double>();
      for (const auto& comp : c.at("fixed")) fixed[component_index(comp)] = true;
      plates.insert(plates.begin(),
                    std::make_unique<RigidPlate>(
                        name, owned_only(nodes), F, fixed, c.at("mass").get<double>(),
                        amplitude_from(c.at("amplitude"), path + ".amplitude")));
      continue;
    }
    if (!c.contains("component"))
      throw InputError(
          fmt::format("{}.component: required for type {} (x, y, z or all)", path, type));
    const int mask = component_mask(c.at("component"));
    const double value = c.at("value");
    auto m =
        std::make_unique<PrescribedMotion>(name, type == "velocity", mask, value,
                                           amplitude_from(c.at("amplitude"), path + ".amplitude"));
    for (int i : nodes) {
      // a zero motion of components the plate holds fixed: the plate takes the node
      if (on_plate[i]) continue;
      const int free = mask & ~taken[i];
      if (free && i < lm.num_owned) m->add_node(i, free);
      taken[i] |= mask;
    }
    motions.insert(motions.begin(), std::move(m));
  }
  std::vector<std::unique_ptr<Constraint>> all;
  for (auto& m : motions) all.push_back(std::move(m));
  for (auto& p : plates) all.push_back(std::move(p));
  return all;
}

}  // namespace grip
