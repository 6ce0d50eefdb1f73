// Scene assembly and the explicit central-difference loop (DESIGN 1.1 and 2).
//
// One step, at time t(n) with u(n) and v(n-1/2) known:
//   f(n) = f_ext(n) - f_int(u(n), v(n-1/2)) - alpha m v(n-1/2)      (elements, loads, damping)
//   assemble f over ranks; dt(n+1/2) = safety * stable step at n
//   v(n+1/2) = v(n-1/2) + (dt(n-1/2) + dt(n+1/2))/2 * f/m, then prescribed motions
//   energies at n (trapezoidal work, Belytschko, Liu & Moran 2000, section 6.2.3)
//   u(n+1) = u(n) + dt(n+1/2) v(n+1/2); ghosts updated.
#include "app/simulation.hpp"

#include <mpi.h>
#include <unistd.h>

#include <Teuchos_Time.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/thermal_coupling.hpp"
#include "common/amplitude.hpp"
#include "common/error.hpp"
#include "contact/contact_pair.hpp"
#include "fmt/format.h"
#include "input/schema.hpp"
#include "mesh/mesh.hpp"
#include "output/fields_writer.hpp"
#include "output/history.hpp"
#include "output/summary.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"
#include "physics/element_block.hpp"

namespace grip {

double RunResult::final_value(const std::string& name) const {
  if (history.empty()) throw std::runtime_error("no history rows");
  return history.back().at(column(name));
}

int RunResult::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  throw std::runtime_error("no history column " + name);
}

Json resolve_scene(const Json& scene) {
  return validate(scene, scene_schema(), "scene");
}

namespace {

std::array<double, 3> vec3(const Json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Amplitude amplitude_from(const Json& j, const std::string& path) {
  Amplitude a;
  const std::string t = j.at("type");
  a.type = t == "ramp"          ? Amplitude::Type::Ramp
           : t == "smooth_step" ? Amplitude::Type::SmoothStep
                                : Amplitude::Type::Constant;
  a.start = j.at("start");
  a.end = j.at("end");
  if (a.type != Amplitude::Type::Constant && !(a.end > a.start))
    throw InputError(fmt::format("{}.end: must be > start ({}) for a {} amplitude (got {})", path,
                                 a.start, t, a.end));
  return a;
}

Mesh build_mesh(const Json& m, const std::string& scene_dir) {
  const std::string gen = m.at("generator");
  const auto size = vec3(m.at("size"));
  const std::array<int, 3> cells = {m["cells"][0].get<int>(), m["cells"][1].get<int>(),
                                    m["cells"][2].get<int>()};
  const std::array<double, 3> grading = {m.at("x_grading").get<double>(),
                                         m.at("y_grading").get<double>(),
                                         m.at("z_grading").get<double>()};
  if (gen == "box") return make_box(size, cells, grading);
  if (gen == "tapered_block") {
    if (!m.contains("top_size"))
      throw InputError("scene.mesh.top_size: required for generator tapered_block");
    return make_tapered_block(
        size, {m["top_size"][0].get<double>(), m["top_size"][1].get<double>()}, cells, grading);
  }
  if (!m.contains("file")) throw InputError("scene.mesh.file: required for generator gmsh");
  std::filesystem::path f = m.at("file").get<std::string>();
  if (f.is_relative()) f = std::filesystem::path(scene_dir) / f;
  if (!std::filesystem::is_regular_file(f))
    throw InputError(fmt::format("scene.mesh.file: cannot open mesh file '{}'", f.string()));
  return read_gmsh(f.string());
}

Material build_material(const Json& m) {
  const std::string model = m.at("model");
  if (model == "linear_elastic") {
    for (const char* k : {"E", "nu"})
      if (!m.contains(k))
        throw InputError(fmt::format("scene.material.{}: required for model linear_elastic", k));
    return LinearElastic{m["E"].get<double>(), m["nu"].get<double>()};
  }
  if (model == "neo_hookean")
    return NeoHookean{m["C10"].get<double>(), m["bulk_modulus"].get<double>()};
  return MooneyRivlin{m["C10"].get<double>(), m["C01"].get<double>(),
                      m["bulk_modulus"].get<double>()};
}

int component_mask(const std::string& c) {
  return c == "x" ? 1 : c == "y" ? 2 : c == "z" ? 4 : 7;
}
int component_index(const std::string& c) {
  return c == "x" ? 0 : c == "y" ? 1 : 2;
}

// A displacement or velocity prescribed on some components of a node set.
struct PrescribedMotion {
  std::string name;
  bool velocity = false;
  int mask = 0;
  double value = 0;
  Amplitude amp;
  std::vector<int> nodes;      // owned local nodes
  std::vector<int> node_mask;  // components of each node this entry prescribes
  double reaction[3] = {0, 0, 0};
};

// All nodes of a set translate as one body.
struct RigidPlate {
  std::string name;
  std::vector<int> nodes;  // owned local nodes
  double force[3] = {0, 0, 0};
  bool fixed[3] = {false, false, false};
  double added_mass = 0, mass = 0;
  Amplitude amp;
  double v[3] = {0, 0, 0}, v_prev[3] = {0, 0, 0}, u[3] = {0, 0, 0};
  double reaction[3] = {0, 0, 0};
};

// Follower pressure on the faces of a surface (faces of this rank's elements).
struct PressureLoad {
  std::string name;
  double value = 0;
  Amplitude amp;
  std::vector<std::array<int, 4>> faces;
};

const char* kXYZ[3] = {"x", "y", "z"};

// The energy error is relative to the energies themselves, which start at zero: over the first
// steps of a ramp the trapezoidal work has few points and the ratio is large while the absolute
// error is tiny (block_compress: 0.28 at step 3 for 1e-13 J, 2e-3 at step 30). max_energy_error
// and the watchdog therefore count from this step on (docs/theory.md).
constexpr int kEnergyCheckStart = 100;

class Simulation {
 public:
  Simulation(const Json& scene, const RunOptions& opt) : scene_(scene), opt_(opt) {
    out_dir_ = opt.output_dir.empty() ? scene.at("output").at("directory").get<std::string>()
                                      : opt.output_dir;
  }

  RunResult run();
  const RunResult& result() const { return res_; }
  bool is_root() const { return !ex_ || ex_->rank() == 0; }
  const std::string& output_dir() const { return out_dir_; }

 private:
  void assemble();
  void assemble_contact();
  void compute_forces(bool energies);
  void write_frame(double t);
  void fail(const std::string& what);
  void finish_result();

  Json scene_;
  RunOptions opt_;
  std::string out_dir_;
  Mesh mesh_;
  LocalMesh lm_;
  std::unique_ptr<NodeExchange> ex_;
  std::unique_ptr<ElementBlock> block_;
  std::vector<PrescribedMotion> motions_;
  std::vector<RigidPlate> plates_;
  std::vector<PressureLoad> loads_;
  double alpha_damp_ = 0;
  double added_mass_ = 0;
  // contact (built only when the scene has a contact block)
  std::unique_ptr<ContactPair> contact_;
  ContactTotals ctot_;
  std::vector<double> T_node_;
  double T0_ = 0;
  std::vector<std::array<int, 4>> slave_faces_global_;  ///< global node ids, for the thermal model
  // thermal (built only when scene.thermal.enabled)
  std::unique_ptr<ThermalCoupling> thermal_;
  double dt_prev_ = 0;
  // nodal fields over local (owned + ghost) nodes, [n][3]
  std::vector<double> u_, v_, v_prev_, f_, f_ext_, mass_, inv_mass_;
  ElementStepResult elem_;
  double t_ = 0;
  int step_ = 0;
  std::unique_ptr<FieldsWriter> fields_;
  std::unique_ptr<HistoryWriter> history_;
  RunResult res_;
  std::chrono::steady_clock::time_point wall0_;
  Teuchos::Time t_elements_{"elements"}, t_exchange_{"exchange"}, t_update_{"update"},
      t_output_{"output"}, t_contact_{"contact"}, t_thermal_{"thermal"};
};

void Simulation::assemble() {
  const std::string sd = opt_.scene_dir;
  mesh_ = build_mesh(scene_.at("mesh"), sd);
  // Tpetra is initialised by the caller; the exchange asks it for the communicator
  const auto [rank, size] = NodeExchange::rank_and_size(opt_.serial);
  lm_ = distribute(mesh_, rank, size);
  ex_ = std::make_unique<NodeExchange>(lm_, opt_.serial);
  const Json& mat = scene_.at("material");
  const Json& el = scene_.at("element");
  ElementParams p;
  const std::string form = el.at("formulation");
  p.formulation = form == "reduced" ? Formulation::Reduced
                  : form == "full"  ? Formulation::Full
                                    : Formulation::Fbar;
  p.density = mat.at("density");
  p.hourglass_stiffness = el.at("hourglass_stiffness");
  p.bv_linear = el.at("bulk_viscosity_linear");
  p.bv_quadratic = el.at("bulk_viscosity_quadratic");
  // the block keeps the connectivity; the local mesh does not need a copy
  block_ =
      std::make_unique<ElementBlock>(std::move(lm_.hex), lm_.x0.data(), build_material(mat), p);
  lm_.hex.clear();

  const int n = lm_.num_local();
  u_.assign(3 * size_t(n), 0.0);
  v_ = u_;
  v_prev_ = u_;
  f_ = u_;
  mass_.assign(n, 0.0);

  auto node_set = [&](const std::string& name, const std::string& path) -> const std::vector<int>& {
    auto it = lm_.node_sets.find(name);
    if (it == lm_.node_sets.end() || !mesh_.node_sets.count(name)) {
      std::string known;
      for (const auto& [k, s] : mesh_.node_sets) known += (known.empty() ? "" : ", ") + k;
      throw InputError(
          fmt::format("{}: unknown node set '{}' (the mesh has: {})", path, name, known));
    }
    return it->second;
  };
  auto owned_only = [&](const std::vector<int>& nodes) {
    std::vector<int> o;
    for (int i : nodes)
      if (i < lm_.num_owned) o.push_back(i);
    return o;
  };
  // Each node component has at most one prescribed motion: where displacement/velocity
  // entries overlap, the later entry in the file takes the component (and only its reaction
  // counts it). A rigid plate's nodes may not be constrained by any other entry.
  const Json& constraints = scene_.at("constraints");
  std::vector<int> taken(lm_.num_local(), 0);  // bit d: component d has a motion
  std::vector<std::string> plate_of(lm_.num_local());
  for (const auto& [name, c] : constraints.items())
    if (c.at("type") == "rigid_plate")
      for (int i : node_set(c.at("nodes"), "scene.constraints." + name + ".nodes")) {
        if (!plate_of[i].empty())
          throw InputError(
              fmt::format("scene.constraints.{}.nodes: node {} is also on the rigid "
                          "plate '{}' (a node belongs to one plate)",
                          name, lm_.node_gid[i], plate_of[i]));
        plate_of[i] = name;
      }
  std::vector<std::pair<std::string, Json>> entries;
  for (const auto& [name, c] : constraints.items()) entries.emplace_back(name, c);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    const std::string& name = it->first;
    const Json& c = it->second;
    const std::string path = "scene.constraints." + name;
    const std::string type = c.at("type");
    const auto& nodes = node_set(c.at("nodes"), path + ".nodes");
    if (type == "rigid_plate") {
      RigidPlate pl;
      pl.name = name;
      pl.nodes = owned_only(nodes);
      const auto F = vec3(c.at("force"));
      std::copy(F.begin(), F.end(), pl.force);
      for (const auto& comp : c.at("fixed")) pl.fixed[component_index(comp)] = true;
      pl.added_mass = c.at("mass");
      pl.amp = amplitude_from(c.at("amplitude"), path + ".amplitude");
      plates_.insert(plates_.begin(), std::move(pl));
    } else {
      if (!c.contains("component"))
        throw InputError(
            fmt::format("{}.component: required for type {} (x, y, z or all)", path, type));
      PrescribedMotion m;
      m.name = name;
      m.velocity = type == "velocity";
      m.mask = component_mask(c.at("component"));
      m.value = c.at("value");
      m.amp = amplitude_from(c.at("amplitude"), path + ".amplitude");
      for (int i : nodes) {
        if (!plate_of[i].empty()) {
          // consistent with the plate only if it holds these components at zero, as the plate
          // does with its fixed ones: then the plate takes the node
          const auto& pf = constraints.at(plate_of[i]).at("fixed");
          bool consistent = m.value == 0.0;
          for (int d = 0; d < 3; ++d)
            if (m.mask & (1 << d)) {
              bool fixed = false;
              for (const auto& comp : pf) fixed |= component_index(comp) == d;
              consistent &= fixed;
            }
          if (consistent) continue;
          throw InputError(
              fmt::format("{}.nodes: node {} is on the rigid plate '{}' (a plate's "
                          "nodes move with the plate; only a zero motion of a "
                          "component the plate holds fixed may overlap it)",
                          path, lm_.node_gid[i], plate_of[i]));
        }
        const int free = m.mask & ~taken[i];
        if (free && i < lm_.num_owned) {
          m.nodes.push_back(i);
          m.node_mask.push_back(free);
        }
        taken[i] |= m.mask;
      }
      motions_.insert(motions_.begin(), std::move(m));
    }
  }
  for (const auto& [name, l] : scene_.at("loads").items()) {
    const std::string path = "scene.loads." + name;
    const std::string s = l.at("surface");
    if (!mesh_.surfaces.count(s)) {
      std::string known;
      for (const auto& [k, v] : mesh_.surfaces) known += (known.empty() ? "" : ", ") + k;
      throw InputError(
          fmt::format("{}.surface: unknown surface '{}' (the mesh has: {})", path, s, known));
    }
    PressureLoad pl;
    pl.name = name;
    pl.value = l.at("value");
    pl.amp = amplitude_from(l.at("amplitude"), path + ".amplitude");
    pl.faces = lm_.surfaces.at(s).faces;
    loads_.push_back(std::move(pl));
  }
  if (!loads_.empty()) f_ext_.assign(3 * size_t(n), 0.0);
  alpha_damp_ = scene_.at("damping").at("mass_proportional");

  // fixed mass scaling: raise the density of elements whose step is below the target
  const double target = scene_.at("time").at("mass_scaling_dt");
  const double safety = scene_.at("time").at("dt_safety");
  if (target > 0) {
    const auto dts = block_->reference_stable_steps();
    std::vector<double> factor(dts.size(), 1.0);
    for (size_t e = 0; e < dts.size(); ++e)
      factor[e] = std::max(1.0, std::pow(target / (safety * dts[e]), 2));
    double added = block_->scale_density(factor);
    ex_->sum(&added, 1);
    added_mass_ = added;
  }
  block_->add_lumped_mass(mass_.data());
  block_->release_setup_data();
  ex_->sum_to_owned(mass_.data(), 1);
  ex_->owned_to_ghosts(mass_.data(), 1);
  inv_mass_.resize(n);
  for (int i = 0; i < n; ++i) inv_mass_[i] = mass_[i] > 0 ? 1.0 / mass_[i] : 0.0;
  for (auto& pl : plates_) {
    double m = 0;
    for (int i : pl.nodes) m += mass_[i];
    ex_->sum(&m, 1);
    pl.mass = m + pl.added_mass;
  }
  if (scene_.contains("contact")) assemble_contact();
  if (scene_.at("thermal").at("enabled").get<bool>()) {
    if (!contact_)
      throw InputError(
          "scene.thermal.enabled: the thermal model is heated by friction and needs a contact "
          "block (scene.contact)");
    thermal_ =
        std::make_unique<ThermalCoupling>(scene_.at("thermal"), mesh_, slave_faces_global_, lm_,
                                          *contact_, opt_.serial ? MPI_COMM_SELF : MPI_COMM_WORLD);
  }
}

void Simulation::assemble_contact() {
  const Json& c = scene_.at("contact");
  const Json& surfaces = scene_.at("rigid_surfaces");
  const std::string master = c.at("master");
  if (!surfaces.contains(master)) {
    std::string known;
    for (const auto& [k, v] : surfaces.items()) known += (known.empty() ? "" : ", ") + k;
    throw InputError(
        fmt::format("scene.contact.master: unknown rigid surface '{}' (scene.rigid_surfaces "
                    "has: {})",
                    master, known.empty() ? "none" : known));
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

  // slave faces: the named surfaces, `sides` expanded where the mesh lacks it; each face once
  std::vector<std::array<int, 4>> faces;
  std::vector<int> elems;
  std::map<std::array<int, 4>, int> seen, seen_global;
  for (const auto& name_j : c.at("slave")) {
    const std::string name = name_j;
    std::vector<std::string> parts = {name};
    if (name == "sides" && !mesh_.surfaces.count("sides")) parts = {"xmin", "xmax", "ymin", "ymax"};
    for (const auto& part : parts) {
      if (!mesh_.surfaces.count(part)) {
        std::string known;
        for (const auto& [k, v] : mesh_.surfaces) known += (known.empty() ? "" : ", ") + k;
        throw InputError(fmt::format("scene.contact.slave: unknown surface '{}' (the mesh has: {})",
                                     part, known));
      }
      for (const auto& gf : mesh_.surfaces.at(part).faces) {
        std::array<int, 4> key = gf;
        std::sort(key.begin(), key.end());
        if (seen_global.emplace(key, 1).second) slave_faces_global_.push_back(gf);
      }
      const QuadSurface& q = lm_.surfaces.at(part);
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
  const double M = block_->wave_modulus();
  std::vector<double> kf(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    const double* X = lm_.x0.data();
    double d1[3], d2[3];
    for (int k = 0; k < 3; ++k) {
      d1[k] = X[3 * faces[f][2] + k] - X[3 * faces[f][0] + k];
      d2[k] = X[3 * faces[f][3] + k] - X[3 * faces[f][1] + k];
    }
    const double a[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                         d1[0] * d2[1] - d1[1] * d2[0]};
    const double A2 = 0.25 * (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    kf[f] = M * A2 / block_->volumes()[elems[f]];
  }
  ContactParams prm;
  prm.penalty_scale = c.at("penalty_scale");
  prm.damping = c.at("damping");
  prm.pcam = c.at("area") == "pcam";
  prm.pcam_alpha = c.at("pcam_alpha");
  prm.pcam_gap = c.at("pcam_gap");
  const Json& fr = c.at("friction");
  prm.elastic_slip = fr.at("elastic_slip");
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
  const double T0 = scene_.at("thermal").at("initial_temperature");
  if (law.model == FrictionLaw::Model::WlfSavkoor && !(T0 - law.T_ref > -law.C2))
    throw InputError(
        fmt::format("scene.thermal.initial_temperature: T - T_ref = {} K is at or "
                    "below the WLF pole -C2 = {} K (scene.contact.friction."
                    "rate_temperature)",
                    T0 - law.T_ref, -law.C2));
  if (law.model == FrictionLaw::Model::Table) {
    if (!rt.contains("file"))
      throw InputError("scene.contact.friction.rate_temperature.file: required for model table");
    std::filesystem::path f = rt.at("file").get<std::string>();
    if (f.is_relative()) f = std::filesystem::path(opt_.scene_dir) / f;
    read_friction_table(f.string(), law);
  }
  T_node_.assign(lm_.num_local(), T0);
  T0_ = T0;
  contact_ = std::make_unique<ContactPair>(std::move(faces), std::move(kf), lm_.x0.data(),
                                           mass_.data(), lm_.num_local(), lm_.num_owned, rs, prm,
                                           [this](double* a, int nc) { ex_->sum_to_owned(a, nc); });
}

// f = f_ext - f_int - alpha m v on the local nodes, assembled on the owners.
void Simulation::compute_forces(bool energies) {
  std::fill(f_.begin(), f_.end(), 0.0);
  t_elements_.start();
  elem_ = block_->internal_forces(u_.data(), v_.data(), f_.data(), energies);
  t_elements_.stop();
  if (!loads_.empty()) {
    // follower pressure, 2x2 Gauss on the current bilinear face: f_a = -p int N_a x_xi x x_eta
    std::fill(f_ext_.begin(), f_ext_.end(), 0.0);
    static const double g = 1.0 / std::sqrt(3.0);
    static const double xi[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& L : loads_) {
      const double p = L.value * L.amp(t_);
      if (p == 0.0) continue;
      for (const auto& face : L.faces) {
        double x[4][3];
        for (int a = 0; a < 4; ++a)
          for (int d = 0; d < 3; ++d) x[a][d] = lm_.x0[3 * face[a] + d] + u_[3 * face[a] + d];
        for (int q = 0; q < 4; ++q) {
          const double s = xi[q][0] * g, r = xi[q][1] * g;
          double ts[3] = {}, tr[3] = {}, N[4];
          for (int a = 0; a < 4; ++a) {
            N[a] = 0.25 * (1 + xi[a][0] * s) * (1 + xi[a][1] * r);
            for (int d = 0; d < 3; ++d) {
              ts[d] += 0.25 * xi[a][0] * (1 + xi[a][1] * r) * x[a][d];
              tr[d] += 0.25 * xi[a][1] * (1 + xi[a][0] * s) * x[a][d];
            }
          }
          const double n[3] = {ts[1] * tr[2] - ts[2] * tr[1], ts[2] * tr[0] - ts[0] * tr[2],
                               ts[0] * tr[1] - ts[1] * tr[0]};
          for (int a = 0; a < 4; ++a)
            for (int d = 0; d < 3; ++d) f_ext_[3 * face[a] + d] -= p * N[a] * n[d];
        }
      }
    }
    for (size_t k = 0; k < f_.size(); ++k) f_[k] += f_ext_[k];
  }
  if (alpha_damp_ > 0) {
    // owned nodes only: the exchange adds the ghosts' entries to their owners
    const int n = lm_.num_owned;
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) f_[3 * i + d] -= alpha_damp_ * mass_[i] * v_[3 * i + d];
  }
  if (contact_) {
    t_contact_.start();
    ctot_ = contact_->apply(lm_.x0.data(), u_.data(), v_.data(), dt_prev_, t_, T_node_.data(),
                            f_.data(), [this](double* a, int nc) { ex_->sum_to_owned(a, nc); });
    t_contact_.stop();
  }
  t_exchange_.start();
  ex_->sum_to_owned(f_.data(), 3);
  // the owners' f_ext, for the power of the loads (the ghosts' shares are on other ranks)
  if (!loads_.empty() && ex_->size() > 1) ex_->sum_to_owned(f_ext_.data(), 3);
  t_exchange_.stop();
}

void Simulation::write_frame(double t) {
  t_output_.start();
  const int n = lm_.num_local();
  const int ne = block_->num_elements();
  std::vector<double> sym(6 * size_t(ne)), stress(9 * size_t(ne)), sed(ne);
  block_->element_fields(u_.data(), sym.data(), sed.data());
  // element_fields gives xx yy zz xy yz xz. Written as the full 3 x 3 tensor, row-major (XDMF
  // "Tensor", for ParaView's tensor filters; its readers label the components 0..8), and as
  // the six named scalars stress_xx ... stress_xz that every reader shows by name. (A symmetric
  // "Tensor6" is stored xx xy xz yy yz zz by the XDMF convention but labelled XX YY ZZ XY YZ XZ
  // by ParaView's Xdmf3 reader: its "ZZ" would show a shear stress.)
  for (int e = 0; e < ne; ++e) {
    const double* a = &sym[6 * size_t(e)];
    const double t[9] = {a[0], a[3], a[5], a[3], a[1], a[4], a[5], a[4], a[2]};
    std::copy(t, t + 9, &stress[9 * size_t(e)]);
  }
  // on one rank these are the local arrays themselves; on more, rank 0's gathered copies
  std::vector<double> bu, bv, bs, bw, bc;
  const double* U = ex_->gather_nodes(u_.data(), 3, bu);
  const double* V = ex_->gather_nodes(v_.data(), 3, bv);
  const double* S = ex_->gather_elements(stress.data(), 9, bs);
  const double* W = ex_->gather_elements(sed.data(), 1, bw);
  // contact fields on local nodes: status, p, A, p_nodal, A_nodal, mu, slip rate, energy
  // density, energy, road-facing area (gathered only when the scene has contact; otherwise
  // every frame gets one zero field)
  constexpr int kC = 10;
  const double* CF = nullptr;
  std::vector<double> cf;
  if (contact_) {
    cf.assign(kC * size_t(n), 0.0);
    contact_->compute_other_area(lm_.x0.data(), u_.data(),
                                 [this](double* a, int nc) { ex_->sum_to_owned(a, nc); });
    const auto& nodes = contact_->slave_nodes();
    for (int s = 0; s < contact_->num_slave(); ++s) {
      if (!contact_->owned(s)) continue;
      double* c = &cf[kC * size_t(nodes[s])];
      c[0] = contact_->status()[s];
      c[1] = contact_->pressure_pcam()[s];
      c[2] = contact_->area_pcam()[s];
      c[3] = contact_->pressure_nodal()[s];
      c[4] = contact_->area_nodal()[s];
      c[5] = contact_->mu()[s];
      c[6] = contact_->slip_rate()[s];
      c[7] = contact_->energy_density(s);
      c[8] = contact_->dissipated()[s];
      c[9] = contact_->road_facing_area(s);
    }
    CF = ex_->gather_nodes(cf.data(), kC, bc);
  }
  // surface temperature: T_node_ of the owned nodes (thermal.initial_temperature off the surface)
  std::vector<double> bt;
  const double* TN = thermal_ ? ex_->gather_nodes(T_node_.data(), 1, bt) : nullptr;
  if (ex_->rank() == 0) {
    const int N = lm_.global_nodes;
    std::vector<double> temp(N, contact_ ? T0_ : 0.0);
    if (TN)
      for (int i = 0; i < N; ++i) temp[i] = TN[i];
    std::vector<std::vector<double>> c(contact_ ? kC : 1, std::vector<double>(N, 0.0));
    if (contact_)
      for (int i = 0; i < N; ++i)
        for (int k = 0; k < kC; ++k) c[k][i] = CF[kC * size_t(i) + k];
    auto C = [&](int k) { return c[contact_ ? k : 0].data(); };
    std::vector<FieldsWriter::Field> nf = {
        {"displacement", 3, U},          {"velocity", 3, V},
        {"contact_status", 1, C(0)},     {"contact_pressure", 1, C(1)},
        {"contact_area", 1, C(2)},       {"contact_pressure_nodal", 1, C(3)},
        {"contact_area_nodal", 1, C(4)}, {"friction_coefficient", 1, C(5)},
        {"slip_rate", 1, C(6)},          {"surface_temperature", 1, temp.data()},
        {"frictional_energy", 1, C(8)},  {"frictional_energy_density", 1, C(7)},
        {"road_facing_area", 1, C(9)}};
    const int NE = lm_.global_elements;
    static const std::pair<const char*, int> kPart[6] = {{"stress_xx", 0}, {"stress_yy", 4},
                                                         {"stress_zz", 8}, {"stress_xy", 1},
                                                         {"stress_yz", 5}, {"stress_xz", 2}};
    std::vector<std::vector<double>> parts(6, std::vector<double>(NE));
    for (int k = 0; k < 6; ++k)
      for (int e = 0; e < NE; ++e) parts[k][e] = S[9 * size_t(e) + kPart[k].second];
    std::vector<FieldsWriter::Field> ef = {{"stress", 9, S}};
    for (int k = 0; k < 6; ++k) ef.push_back({kPart[k].first, 1, parts[k].data()});
    ef.push_back({"strain_energy_density", 1, W});
    fields_->write_frame(t, nf, ef);
  }
  t_output_.stop();
}

void Simulation::fail(const std::string& what) {
  finish_result();
  throw NumericalFailure(what);
}

RunResult Simulation::run() {
  const auto wall0 = wall0_ = std::chrono::steady_clock::now();
  RunResult& res = res_;
  res.ranks = 1;
  assemble();
  const bool root = ex_->rank() == 0;
  const Json& tm = scene_.at("time");
  const double t_end = tm.at("end"), safety = tm.at("dt_safety"), dt_fixed = tm.at("dt");
  const long long max_steps = tm.at("max_steps");
  const Json& out = scene_.at("output");
  double h_int = out.at("history_interval"), f_int = out.at("field_interval");
  if (h_int <= 0) h_int = t_end / 1000;
  if (f_int <= 0) f_int = t_end / 10;
  const double energy_limit = scene_.at("watchdog").at("energy_error");
  const double pen_limit = scene_.at("watchdog").at("penetration");
  const double wlf_limit = scene_.at("watchdog").at("wlf_clamps").get<double>();
  const double T_limit = scene_.at("watchdog").at("max_temperature");

  res.ranks = ex_->size();
  res.columns = history_base_columns();
  for (const auto& m : motions_)
    for (int d = 0; d < 3; ++d)
      res.columns.push_back(fmt::format("reaction_{}_{}", m.name, kXYZ[d]));
  for (const auto& p : plates_) {
    for (int d = 0; d < 3; ++d)
      res.columns.push_back(fmt::format("reaction_{}_{}", p.name, kXYZ[d]));
    for (int d = 0; d < 3; ++d)
      res.columns.push_back(fmt::format("displacement_{}_{}", p.name, kXYZ[d]));
  }
  if (thermal_) res.columns.push_back("heat_losses");
  const int n_own = lm_.num_owned;
  double W_ext = 0, D_visc = 0;  // accumulated to t(n) - (second halves are added after)
  double E0 = 0;
  double& dt_prev = dt_prev_;
  double FD = 0;  // frictional dissipation
  double next_hist = 0, next_field = 0, next_sync = 0;
  bool warned_dt = false;
  double dt_min = 1e300, dt_max = 0;

  // Checkpoints (output.checkpoint_interval): the state at the top of a step, one file per
  // rank, written to a temporary and renamed; --restart loads it and continues the loop, so
  // that the restarted run repeats the uninterrupted one bit for bit (docs/theory.md).
  const double ckpt_int = out.at("checkpoint_interval");
  const bool restart = !opt_.restart_dir.empty();
  const int ncs = 23;  // scalars in a checkpoint
  auto ckpt_path = [&](const std::string& dir) {
    return fmt::format("{}/checkpoint/rank_{}_of_{}.bin", dir, ex_->rank(), ex_->size());
  };
  auto pack = [&]() {
    std::vector<double> b = {7.3e7,
                             double(ex_->size()),
                             double(lm_.num_local()),
                             double(plates_.size()),
                             t_,
                             double(step_),
                             dt_prev,
                             W_ext,
                             D_visc,
                             FD,
                             E0,
                             next_hist,
                             next_field,
                             next_sync,
                             dt_min,
                             dt_max,
                             res.max_energy_error,
                             res.max_penetration,
                             res.max_hourglass_share,
                             res.dt_initial,
                             double(res.dt_element),
                             warned_dt ? 1.0 : 0.0,
                             0.0};
    b.insert(b.end(), u_.begin(), u_.end());
    b.insert(b.end(), v_.begin(), v_.end());
    for (const auto& p : plates_) {
      b.insert(b.end(), p.u, p.u + 3);
      b.insert(b.end(), p.v, p.v + 3);
      b.insert(b.end(), p.v_prev, p.v_prev + 3);
      b.insert(b.end(), p.reaction, p.reaction + 3);
    }
    if (contact_) contact_->save_state(b);
    if (thermal_) thermal_->save_state(b);
    return b;
  };
  int start_step = 0;
  double t_ckpt = 0;
  if (restart) {
    const std::string f = ckpt_path(opt_.restart_dir);
    std::ifstream in(f, std::ios::binary);
    if (!in)
      throw InputError(fmt::format("--restart {}: no checkpoint for rank {} of {} ({})",
                                   opt_.restart_dir, ex_->rank(), ex_->size(), f));
    std::vector<double> b;
    in.seekg(0, std::ios::end);
    const auto bytes = static_cast<size_t>(in.tellg());
    in.seekg(0);
    b.resize(bytes / sizeof(double));
    in.read(reinterpret_cast<char*>(b.data()),
            static_cast<std::streamsize>(b.size() * sizeof(double)));
    if (b.size() < size_t(ncs) || b[0] != 7.3e7 || b[1] != ex_->size() || b[2] != lm_.num_local() ||
        b[3] != double(plates_.size()))
      throw InputError(
          fmt::format("--restart {}: the checkpoint does not belong to this scene on "
                      "{} rank(s)",
                      opt_.restart_dir, ex_->size()));
    t_ = b[4];
    start_step = static_cast<int>(b[5]);
    dt_prev = b[6];
    W_ext = b[7];
    D_visc = b[8];
    FD = b[9];
    E0 = b[10];
    next_hist = b[11];
    next_field = b[12];
    next_sync = b[13];
    dt_min = b[14];
    dt_max = b[15];
    res.max_energy_error = b[16];
    res.max_penetration = b[17];
    res.max_hourglass_share = b[18];
    res.dt_initial = b[19];
    res.dt_element = static_cast<long long>(b[20]);
    warned_dt = b[21] != 0;
    size_t pos = ncs;
    const size_t n3 = u_.size();
    if (b.size() < pos + 2 * n3 + 12 * plates_.size())
      throw InputError(fmt::format("--restart {}: checkpoint truncated", opt_.restart_dir));
    std::copy(b.begin() + pos, b.begin() + pos + n3, u_.begin());
    pos += n3;
    std::copy(b.begin() + pos, b.begin() + pos + n3, v_.begin());
    pos += n3;
    for (auto& p : plates_) {
      for (double* a : {p.u, p.v, p.v_prev, p.reaction}) {
        std::copy(b.begin() + pos, b.begin() + pos + 3, a);
        pos += 3;
      }
    }
    if (contact_) contact_->load_state(b, pos);
    if (thermal_) thermal_->load_state(b, pos, T_node_.data());
    t_ckpt = t_;
  }
  double next_ckpt = ckpt_int > 0 ? t_ + ckpt_int : 1e300;

  if (opt_.write_files && root) {
    // on restart, the rows before the checkpoint come from the restart directory's history
    std::vector<std::string> old_rows;
    if (restart) {
      std::ifstream h(opt_.restart_dir + "/history.csv");
      std::string line;
      std::getline(h, line);  // header
      while (std::getline(h, line)) {
        if (line.empty()) continue;
        if (std::stod(line.substr(0, line.find(','))) < t_ckpt * (1 - 1e-12))
          old_rows.push_back(line);
      }
    }
    std::filesystem::create_directories(out_dir_);
    history_ = std::make_unique<HistoryWriter>(out_dir_ + "/history.csv", res.columns);
    for (const auto& l : old_rows) history_->write_raw_row(l);
    fields_ = std::make_unique<FieldsWriter>(out_dir_, mesh_.x0, mesh_.hex);
    // a run killed from here on leaves a summary that says it never finished
    write_summary(out_dir_, {{"status", "running"}, {"ranks", ex_->size()}, {"scene", scene_}});
  }
  // the global mesh has served (partition, output mesh); its sets and surfaces stay for messages
  mesh_.x0 = {};
  mesh_.hex = {};
  auto last_progress = wall0;

  for (step_ = start_step;; ++step_) {
    const bool final = t_ >= t_end * (1 - 1e-12);
    if (ckpt_int > 0 && !final && step_ > start_step && t_ >= next_ckpt - 1e-9 * ckpt_int) {
      // the state at the top of this step: what the loop below starts from
      const std::vector<double> b = pack();
      const std::string f = ckpt_path(out_dir_);
      std::filesystem::create_directories(std::filesystem::path(f).parent_path());
      {
        std::ofstream o(f + ".tmp", std::ios::binary | std::ios::trunc);
        o.write(reinterpret_cast<const char*>(b.data()),
                static_cast<std::streamsize>(b.size() * sizeof(double)));
      }
      std::filesystem::rename(f + ".tmp", f);
      while (next_ckpt <= t_ + 1e-9 * ckpt_int) next_ckpt += ckpt_int;
    }
    const bool hist = final || t_ >= next_hist - 1e-9 * h_int;
    const bool frame = final || t_ >= next_field - 1e-9 * f_int;
    compute_forces(hist);
    if (thermal_ && (final || t_ >= next_sync - 1e-9 * thermal_->interval())) {
      // the dissipation up to t(n) heats the surface over the interval just ended; the new
      // temperatures enter mu from the next step on
      t_thermal_.start();
      thermal_->sync(t_, *contact_, T_node_.data());
      t_thermal_.stop();
      while (next_sync <= t_ + 1e-9 * thermal_->interval()) next_sync += thermal_->interval();
      // temperature watchdog: NaN or above the limit at any surface node
      double tw[2] = {-1e300, 0};  // max T, NaN count
      const auto& sn = contact_->slave_nodes();
      for (int s = 0; s < contact_->num_slave(); ++s)
        if (contact_->owned(s)) {
          const double T = T_node_[sn[s]];
          if (!std::isfinite(T))
            tw[1] += 1;
          else
            tw[0] = std::max(tw[0], T);
        }
      ex_->max(tw, 2);
      if (tw[1] > 0)
        fail(
            fmt::format("surface temperature is not finite at {:.0f} node(s) at step {}, t = "
                        "{:.6g} s",
                        tw[1], step_, t_));
      if (tw[0] > T_limit)
        fail(
            fmt::format("surface temperature {:.1f} K above scene.watchdog.max_temperature = "
                        "{:.1f} K at step {}, t = {:.6g} s",
                        tw[0], T_limit, step_, t_));
    }
    if (elem_.inverted >= 0)
      fail(fmt::format("element {} inverted (J = {:.3g}) at step {}, t = {:.6g} s",
                       lm_.elem_gid[elem_.inverted], elem_.inverted_J, step_, t_));
    double dts[1] = {elem_.dt_min};
    ex_->min(dts, 1);
    if (contact_) {
      dts[0] = contact_->stable_step(dts[0]);
      ex_->min(dts, 1);
    }
    const double dt_stable = dts[0];
    double dt = dt_fixed > 0 ? dt_fixed : safety * dt_stable;
    if (dt_fixed > 0 && dt_fixed > dt_stable && !warned_dt && root) {
      fmt::print(stderr, "warning: scene.time.dt = {:.4g} s is above the stable step {:.4g} s\n",
                 dt_fixed, dt_stable);
      warned_dt = true;
    }
    if (!final) {
      if (t_ + dt > t_end || t_end - (t_ + dt) < 1e-3 * dt) dt = t_end - t_;
      dt_min = std::min(dt_min, dt);
      dt_max = std::max(dt_max, dt);
      if (step_ == 0) {
        res.dt_initial = dt;
        // the element that sets the first step: the lowest global id among the elements with
        // the smallest step (the same on any number of ranks)
        double best = elem_.dt_min;
        ex_->min(&best, 1);
        double id = elem_.dt_element >= 0 && elem_.dt_min == best
                        ? -double(lm_.elem_gid[elem_.dt_element])
                        : -1e300;
        ex_->max(&id, 1);
        res.dt_element = static_cast<long long>(-id);
      }
    }
    // the last step is a virtual one of the previous size: v(n) and reactions, no update
    const double dt_next = final ? dt_prev : dt;
    const double dt_avg = 0.5 * (dt_prev + dt_next);
    const double w_prev = dt_prev + dt_next > 0 ? dt_prev / (dt_prev + dt_next) : 0.0;

    t_update_.start();
    std::copy(v_.begin(), v_.begin() + 3 * n_own, v_prev_.begin());
    double check = 0;
    for (int i = 0; i < n_own; ++i) {
      const double s = dt_avg * inv_mass_[i];
      for (int d = 0; d < 3; ++d) {
        const double vn = v_[3 * i + d] + s * f_[3 * i + d];
        v_[3 * i + d] = vn;
        check += std::abs(vn);
      }
    }
    // prescribed motions: velocity at n+1/2, reaction R = m a - f
    double pw_prev = 0, pw_next = 0;  // power of external forces with v(n-1/2) and v(n+1/2)
    for (auto& m : motions_) {
      std::fill(m.reaction, m.reaction + 3, 0.0);
      for (int d = 0; d < 3; ++d) {
        if (!(m.mask & (1 << d))) continue;
        for (size_t k = 0; k < m.nodes.size(); ++k) {
          if (!(m.node_mask[k] & (1 << d))) continue;
          const int i = m.nodes[k];
          double& vi = v_[3 * i + d];
          if (m.velocity)
            vi = m.value * m.amp(t_ + 0.5 * dt_next);
          else
            vi = (m.value * m.amp(t_ + dt_next) - u_[3 * i + d]) / dt_next;
          const double R = dt_avg > 0
                               ? mass_[i] * (vi - v_prev_[3 * i + d]) / dt_avg - f_[3 * i + d]
                               : -f_[3 * i + d];
          m.reaction[d] += R;
          pw_prev += R * v_prev_[3 * i + d];
          pw_next += R * vi;
        }
      }
    }
    for (auto& p : plates_) {
      double F[3] = {0, 0, 0};
      for (int i : p.nodes)
        for (int d = 0; d < 3; ++d) F[d] += f_[3 * i + d];
      ex_->sum(F, 3);
      const double a = p.amp(t_);
      for (int d = 0; d < 3; ++d) {
        p.v_prev[d] = p.v[d];
        if (p.fixed[d]) {
          p.v[d] = 0;
        } else {
          p.v[d] += dt_avg * (F[d] + a * p.force[d]) / p.mass;
        }
        p.reaction[d] = dt_avg > 0 ? p.mass * (p.v[d] - p.v_prev[d]) / dt_avg - F[d] : -F[d];
        // every rank knows the plate; its power enters the sum over ranks once
        if (root) {
          pw_prev += p.reaction[d] * p.v_prev[d];
          pw_next += p.reaction[d] * p.v[d];
        }
        for (int i : p.nodes) v_[3 * i + d] = p.v[d];
      }
    }
    if (!loads_.empty()) {
      // f_ext assembled on the owners (compute_forces): its power with the owned velocities,
      // which are the only ones this step has updated (ghosts still hold v(n-1/2))
      for (int i = 0; i < n_own; ++i)
        for (int d = 0; d < 3; ++d) {
          const double fe = f_ext_[3 * i + d];
          if (fe == 0.0) continue;
          pw_prev += fe * v_prev_[3 * i + d];
          pw_next += fe * v_[3 * i + d];
        }
    }
    double pd_prev = 0, pd_next = 0;  // Rayleigh damping dissipation rates
    if (alpha_damp_ > 0)
      for (int i = 0; i < n_own; ++i)
        for (int d = 0; d < 3; ++d) {
          const double fd = alpha_damp_ * mass_[i] * v_prev_[3 * i + d];
          pd_prev += fd * v_prev_[3 * i + d];
          pd_next += fd * v_[3 * i + d];
        }
    t_update_.stop();

    // contact: the road's prescribed motion does work at the rate road_power; normal contact
    // damping is viscous; slip dissipation of the last step is added as it happened
    const double road = contact_ ? ctot_.road_power : 0.0;
    const double cdamp = contact_ ? ctot_.damping_power : 0.0;
    double sums[12] = {pw_prev + road,
                       pw_next + road,
                       pd_prev + elem_.viscous_power + cdamp,
                       pd_next + elem_.viscous_power + cdamp,
                       check,
                       0.0};
    if (contact_) {
      sums[5] = ctot_.frictional_power * dt_prev;
      sums[6] = ctot_.normal_force;
      sums[7] = ctot_.friction_force[0];
      sums[8] = ctot_.friction_force[1];
      sums[9] = ctot_.friction_force[2];
      sums[10] = ctot_.contact_area;
      sums[11] = ctot_.contact_energy;
    }
    ex_->sum(sums, 12);
    double cmax[3] = {contact_ ? ctot_.max_pressure : 0.0, contact_ ? ctot_.wlf_clamped : 0.0,
                      contact_ ? ctot_.max_penetration : 0.0};
    ex_->max(cmax, 3);
    if (contact_) {
      res.max_penetration = std::max(res.max_penetration, cmax[2]);
      if (cmax[2] > pen_limit) {
        // the node: the lowest global id among the ranks that hold the largest value
        double id = ctot_.max_penetration == cmax[2] && ctot_.max_penetration_node >= 0
                        ? -double(lm_.node_gid[ctot_.max_penetration_node])
                        : -1e300;
        ex_->max(&id, 1);
        fail(
            fmt::format("node {} penetrates the master by {:.3g} of its face length, above "
                        "scene.watchdog.penetration = {:.3g}, at step {}, t = {:.6g} s (raise "
                        "contact.penalty_scale)",
                        static_cast<long long>(-id), cmax[2], pen_limit, step_, t_));
      }
      if (cmax[1] > wlf_limit)
        fail(
            fmt::format("{:.0f} contact nodes had T - T_ref at or below the WLF pole -C2 in one "
                        "step, above scene.watchdog.wlf_clamps = {:.0f}, at step {}, t = {:.6g} s",
                        cmax[1], wlf_limit, step_, t_));
    }
    FD += sums[5];
    if (!std::isfinite(sums[4]))
      fail(fmt::format("velocity is not finite at step {}, t = {:.6g} s (dt = {:.3g} s)", step_, t_,
                       dt_next));
    const double W_n = W_ext + 0.5 * dt_prev * sums[0];
    const double D_n = D_visc + 0.5 * dt_prev * sums[2];
    W_ext += 0.5 * dt_prev * sums[0] + 0.5 * dt_next * sums[1];
    D_visc += 0.5 * dt_prev * sums[2] + 0.5 * dt_next * sums[3];

    if (hist) {
      // v(n) interpolated between the half steps; kinetic energy of owned nodes + plate masses
      double e[3] = {0, elem_.strain_energy, elem_.hourglass_energy};
      for (int i = 0; i < n_own; ++i)
        for (int d = 0; d < 3; ++d) {
          const double vn = v_prev_[3 * i + d] + w_prev * (v_[3 * i + d] - v_prev_[3 * i + d]);
          e[0] += 0.5 * mass_[i] * vn * vn;
        }
      ex_->sum(e, 3);
      for (const auto& p : plates_)
        for (int d = 0; d < 3; ++d) {
          const double vn = p.v_prev[d] + w_prev * (p.v[d] - p.v_prev[d]);
          e[0] += 0.5 * p.added_mass * vn * vn;
        }
      const double KE = e[0], IE = e[1] + e[2];
      const double Ec = sums[11];
      const double Etot = KE + IE + D_n + FD + Ec - W_n;
      if (step_ == 0) E0 = Etot;
      const double denom = std::max({KE, IE, std::abs(W_n)});
      const double err = denom > 0 ? std::abs(Etot - E0) / denom : 0.0;
      if (step_ >= kEnergyCheckStart) {
        res.max_energy_error = std::max(res.max_energy_error, err);
        if (IE > 0) res.max_hourglass_share = std::max(res.max_hourglass_share, e[2] / IE);
      }
      // columns of physics the scene lacks (contact, thermal) are zero
      const double Ft = std::sqrt(sums[7] * sums[7] + sums[8] * sums[8] + sums[9] * sums[9]);
      const double mu_eff = sums[6] > 0 ? Ft / sums[6] : 0.0;
      // surface temperatures: area-weighted mean over the nodes in contact, max over the
      // slave surface (without the thermal model they stay thermal.initial_temperature)
      double T_c = 0, T_max = 0, Q_body = 0, Q_road = 0;
      if (contact_) {
        double ts[2] = {0, 0}, tmax = -1e300;
        const auto& sn = contact_->slave_nodes();
        const auto& A = contact_->area();
        const auto& st = contact_->status();
        for (int s = 0; s < contact_->num_slave(); ++s) {
          if (!contact_->owned(s)) continue;
          const double T = T_node_[sn[s]];
          tmax = std::max(tmax, T);
          if (st[s] != 0) {
            ts[0] += A[s] * T;
            ts[1] += A[s];
          }
        }
        ex_->sum(ts, 2);
        ex_->max(&tmax, 1);
        T_c = ts[1] > 0 ? ts[0] / ts[1] : T0_;
        T_max = tmax > -1e300 ? tmax : T0_;
      }
      if (thermal_) {
        Q_body = thermal_->totals().heat_into_body;
        Q_road = thermal_->totals().heat_to_road;
      }
      std::vector<double> row = {t_,     KE,       IE,      W_n,     FD,           D_n,
                                 Ec,     err,      sums[6], sums[7], sums[8],      sums[9],
                                 mu_eff, sums[10], cmax[0], T_c,     T_max,        Q_body,
                                 Q_road, e[2],     e[1],    dt_next, double(step_)};
      for (auto& m : motions_) {
        double R[3] = {m.reaction[0], m.reaction[1], m.reaction[2]};
        ex_->sum(R, 3);
        row.insert(row.end(), R, R + 3);
      }
      for (const auto& p : plates_) {
        row.insert(row.end(), p.reaction, p.reaction + 3);
        row.insert(row.end(), p.u, p.u + 3);
      }
      if (thermal_) row.push_back(thermal_->totals().losses);
      res.history.push_back(row);
      if (history_) history_->write_row(row);
      while (next_hist <= t_ + 1e-9 * h_int) next_hist += h_int;
      if (step_ >= kEnergyCheckStart && err > energy_limit)
        fail(
            fmt::format("energy balance error {:.3g} above scene.watchdog.energy_error = {:.3g} "
                        "at step {}, t = {:.6g} s",
                        err, energy_limit, step_, t_));
    }
    if (frame) {
      if (opt_.write_files) write_frame(t_);
      while (next_field <= t_ + 1e-9 * f_int) next_field += f_int;
    }
    if (opt_.progress && root) {
      const auto now = std::chrono::steady_clock::now();
      if (final || std::chrono::duration<double>(now - last_progress).count() > 0.5) {
        last_progress = now;
        const double el = std::chrono::duration<double>(now - wall0).count();
        const double eta = t_ > 0 ? el * (t_end - t_) / t_ : 0.0;
        const double err = res.history.empty() ? 0.0 : res.history.back()[7];
        fmt::print(
            stderr,
            "\rstep {:>8}  t {:.4e} s  dt {:.3e} s  ETA {:>6.1f} s  energy error {:.2e}   {}",
            step_, t_, dt_next, eta, err, final ? "\n" : "");
      }
    }
    if (final) break;
    if (max_steps > 0 && step_ + 1 >= max_steps)
      fail(fmt::format("scene.time.max_steps = {} reached at t = {:.6g} s of {:.6g} s", max_steps,
                       t_, t_end));

    // positions: u(n+1) = u(n) + dt v(n+1/2); plates' displacement
    t_update_.start();
    for (int i = 0; i < 3 * n_own; ++i) u_[i] += dt * v_[i];
    for (auto& p : plates_)
      for (int d = 0; d < 3; ++d) p.u[d] += dt * p.v[d];
    t_update_.stop();
    t_exchange_.start();
    ex_->owned_to_ghosts(u_.data(), 3);
    ex_->owned_to_ghosts(v_.data(), 3);
    t_exchange_.stop();
    t_ += dt;
    dt_prev = dt;
  }
  finish_result();
  res.dt_min = dt_min;
  res.dt_max = dt_max;
  return res;
}

void Simulation::finish_result() {
  res_.steps = step_;
  res_.added_mass = added_mass_;
  res_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  res_.timers = {{"elements_s", t_elements_.totalElapsedTime()},
                 {"exchange_s", t_exchange_.totalElapsedTime()},
                 {"update_s", t_update_.totalElapsedTime()},
                 {"output_s", t_output_.totalElapsedTime()},
                 {"contact_s", t_contact_.totalElapsedTime()}};
  if (contact_) res_.timers["contact_areas_s"] = contact_->area_seconds();  // inside contact_s
  if (thermal_) {
    res_.timers["thermal_s"] = t_thermal_.totalElapsedTime();
    res_.thermal = thermal_->stats();
  }
}

Json summary_of(const RunResult& r, const Json& scene, const std::string& status) {
  Json s;
  s["status"] = status;
  s["steps"] = r.steps;
  s["wall_time_s"] = r.wall_time_s;
  s["dt"] = r.dt_initial;
  s["dt_min"] = r.dt_min;
  s["dt_max"] = r.dt_max;
  s["dt_element"] = r.dt_element;
  s["ranks"] = r.ranks;
  s["max_energy_error"] = r.max_energy_error;
  s["added_mass_kg"] = r.added_mass;
  s["timers"] = r.timers;
  if (!r.thermal.empty()) s["thermal"] = r.thermal;
  // the run's own error indicators, beside its run time (issue 5)
  Json ind = {{"energy_error", r.max_energy_error},
              {"max_penetration_per_face_length", r.max_penetration},
              {"max_hourglass_share", r.max_hourglass_share}};
  if (!r.thermal.empty()) {
    ind["cvode_est_local_error"] = r.thermal.at("est_local_error");
    ind["coupling_lag"] = r.thermal.at("coupling_lag");  // mean relative change per interval
    ind["coupling_lag_max"] = r.thermal.at("coupling_lag_max");
    ind["thermal_closure_error"] = r.thermal.at("closure_error");
  }
  ind["wall_time_s"] = r.wall_time_s;
  s["indicators"] = ind;
  Json fin = Json::object();
  if (!r.history.empty())
    for (size_t i = 0; i < r.columns.size(); ++i) fin[r.columns[i]] = r.history.back()[i];
  s["final"] = fin;
  s["scene"] = scene;
  return s;
}

}  // namespace

RunResult run_scene(const Json& resolved, const RunOptions& options) {
  Simulation sim(resolved, options);
  auto summary = [&](const std::string& status, const std::string& message) {
    if (!options.write_files || !sim.is_root()) return;
    Json s = summary_of(sim.result(), resolved, status);
    if (!message.empty()) s["message"] = message;
    write_summary(sim.output_dir(), s);
  };
  try {
    RunResult r = sim.run();
    summary("ok", "");
    return r;
  } catch (const InputError& e) {
    summary("input_error", e.what());
    throw;
  } catch (const NumericalFailure& e) {
    summary("numerical_failure", e.what());
    throw;
  }
}

}  // namespace grip
