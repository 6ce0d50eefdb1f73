// Scene assembly and the explicit central-difference loop (docs/theory.md sections 1-7).
//
// One step, at time t(n) with u(n) and v(n-1/2) known:
//   f(n) = f_ext(n) - f_int(u(n), v(n-1/2)) - alpha m v(n-1/2) + f_contact  (forces)
//   assemble f over ranks; dt(n+1/2) = safety * stable step at n              (stable step)
//   v(n+1/2) = v(n-1/2) + (dt(n-1/2) + dt(n+1/2))/2 * f/m, then constraints   (velocities)
//   energies at n (trapezoidal work, Belytschko, Liu & Moran 2000, 6.2.3)     (ledger)
//   thermal sync, history row, frame, watchdogs when due                      (output)
//   u(n+1) = u(n) + dt(n+1/2) v(n+1/2); ghosts updated                         (positions)
// The kinds of things in a scene (constraints, loads, contact, thermal model) are built in
// assemble() by their own builders and called through their interfaces (step_objects.hpp).
#include <mpi.h>
#include <unistd.h>

#include <Teuchos_Time.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>

#include "app/constraints.hpp"
#include "app/contact_setup.hpp"
#include "app/energy_ledger.hpp"
#include "app/exact_times.hpp"
#include "app/frame_output.hpp"
#include "app/loads.hpp"
#include "app/parts.hpp"
#include "app/probes.hpp"
#include "app/rigid_body.hpp"
#include "app/simulation_impl.hpp"
#include "app/step_objects.hpp"
#include "app/stop_signal.hpp"
#include "app/thermal_coupling.hpp"
#include "app/watchdogs.hpp"
#include "common/error.hpp"
#include "contact/contact_pair.hpp"
#include "fmt/format.h"
#include "input/schema.hpp"
#include "mesh/mesh.hpp"
#include "mesh/tire.hpp"
#include "output/checkpoint_file.hpp"
#include "output/fields_writer.hpp"
#include "output/history.hpp"
#include "output/run_log.hpp"
#include "output/summary.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"
#include "physics/element_block.hpp"
#include "thermal/surface_heat.hpp"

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
  // the two forms of the bulk: one part of all elements, or named materials and parts
  auto given = [&](const char* key) {
    return scene.is_object() && scene.contains(key) && !scene.at(key).empty();
  };
  const char* multi = given("parts") ? "parts" : given("materials") ? "materials" : nullptr;
  const char* single = given("material") ? "material" : given("element") ? "element" : nullptr;
  if (multi && single)
    throw InputError(fmt::format(
        "scene.{}: cannot be combined with scene.{} (scene.material + scene.element make one "
        "part of all elements; with scene.parts give the materials under scene.materials and "
        "the element keys in each part)",
        multi, single));
  if (given("materials") && !given("parts"))
    throw InputError("scene.materials: needs scene.parts (the element sets that use them)");
  if (given("parts") && !given("materials"))
    throw InputError("scene.parts: needs scene.materials (the materials the parts name)");
  // scene.contact: one pair, or named pairs with the keys of one pair each
  const SchemaNode* pair_schema = nullptr;
  for (const auto& [key, child] : scene_schema().children)
    if (key == "contact") pair_schema = &child;
  Json r;
  const auto pairs = contact_pairs(scene);  // the named form: pairs with names
  if (!pairs.empty() && !pairs.front().first.empty()) {
    Json rest = scene;
    rest.erase("contact");
    const Json v = validate(rest, scene_schema(), "scene");
    const Json c = resolve_contact(scene.at("contact"), *pair_schema);
    // keep the schema's key order: contact before thermal
    r = Json::object();
    for (const auto& [key, child] : scene_schema().children) {
      if (key == "contact")
        r["contact"] = c;
      else if (v.contains(key))
        r[key] = v.at(key);
    }
  } else {
    r = validate(scene, scene_schema(), "scene");
  }
  // the tire's keys only with the tire generator (the other scenes resolve as before)
  if (r.contains("mesh") && r.at("mesh").at("generator") != "tire") {
    r["mesh"].erase("tire");
    r["mesh"].erase("pattern");
  }
  // the resolved scene keeps the form it was given in (and resolves to itself)
  if (multi) {
    r.erase("material");
    r.erase("element");
  } else {
    r.erase("materials");
    r.erase("parts");
  }
  return r;
}

Json anchor_paths(const Json& resolved, const std::string& scene_dir) {
  Json r = resolved;
  auto anchor = [&](Json& holder) {
    if (!holder.is_object() || !holder.contains("file") || !holder.at("file").is_string()) return;
    const std::filesystem::path f = holder.at("file").get<std::string>();
    if (f.empty() || f.is_absolute()) return;
    holder["file"] =
        std::filesystem::absolute(std::filesystem::path(scene_dir) / f).lexically_normal().string();
  };
  if (r.contains("mesh")) anchor(r["mesh"]);
  if (r.contains("contact") && r.at("contact").is_object()) {
    Json& c = r["contact"];
    auto pair = [&](Json& p) {
      if (p.is_object() && p.contains("friction") && p["friction"].contains("rate_temperature"))
        anchor(p["friction"]["rate_temperature"]);
    };
    if (c.contains("friction")) {
      pair(c);  // one pair
    } else {
      for (auto it = c.begin(); it != c.end(); ++it) pair(it.value());  // named pairs
    }
  }
  return r;
}

namespace {

/// Whether two paths name one directory (a restart continuing in the directory it reads).
bool same_directory(const std::string& a, const std::string& b) {
  std::error_code ec;
  const bool eq = std::filesystem::equivalent(a, b, ec);
  if (!ec) return eq;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

std::array<double, 3> vec3(const Json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// scene.mesh.tire and scene.mesh.pattern (validated, defaults filled) as the generator's input
TireParams tire_params(const Json& m) {
  const Json& t = m.at("tire");
  TireParams p;
  p.outer_radius = t.at("outer_radius");
  p.rim_diameter = t.at("rim_diameter");
  p.rim_width = t.at("rim_width");
  p.section_width = t.at("section_width");
  p.tread_width = t.at("tread_width");
  p.tread_depth = t.at("tread_depth");
  p.tread_base = t.at("tread_base");
  p.carcass_thickness = t.at("carcass_thickness");
  p.widest_height = t.at("widest_height");
  p.center =
      t.contains("center") ? vec3(t.at("center")) : std::array<double, 3>{0.0, 0.0, p.outer_radius};
  p.cells_around = t.at("cells_around");
  p.cells_across = t.at("cells_across");
  p.cells_depth = t.at("cells_depth");
  p.cells_base = t.at("cells_base");
  p.cells_carcass = t.at("cells_carcass");
  p.cells_sidewall = t.at("cells_sidewall");
  p.cells_apex = t.at("cells_apex");
  const Json& pt = m.at("pattern");
  const std::string type = pt.at("type");
  p.pattern.type = type == "ribs"     ? TirePattern::Type::Ribs
                   : type == "blocks" ? TirePattern::Type::Blocks
                   : type == "lugs"   ? TirePattern::Type::Lugs
                                      : TirePattern::Type::Smooth;
  p.pattern.grooves = pt.at("grooves");
  p.pattern.groove_width = pt.at("groove_width");
  p.pattern.pitches = pt.at("pitches");
  p.pattern.lateral_groove_width = pt.at("lateral_groove_width");
  p.pattern.lug_angle = pt.at("lug_angle");
  return p;
}

// A block mesh that this machine can hold, checked before it is built: 3 values per node
// indexed by int in the flat arrays, and about 1 kB per element over the ranks (the measured
// 620-960 B of the element, nodal and exchange data) plus 100 B per element on every rank (the
// whole mesh before it is partitioned) within the physical memory
void check_block_mesh_size(const std::array<int, 3>& c) {
  const double ne = double(c[0]) * c[1] * c[2];
  const double nn = double(c[0] + 1) * (c[1] + 1) * (c[2] + 1);
  const std::string cells = fmt::format("[{}, {}, {}]", c[0], c[1], c[2]);
  if (3 * nn > double(std::numeric_limits<int>::max()))
    throw InputError(
        fmt::format("scene.mesh.cells: {} gives {:.3g} nodes, more than the {:.3g} "
                    "that grip's int indices allow",
                    cells, nn, std::numeric_limits<int>::max() / 3.0));
  int ranks = 1, mpi_on = 0;
  MPI_Initialized(&mpi_on);
  if (mpi_on) MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const double need = ne * (1000.0 / ranks + 100.0);
  const double pages = double(sysconf(_SC_PHYS_PAGES)), page = double(sysconf(_SC_PAGE_SIZE));
  if (pages > 0 && page > 0 && need > pages * page)
    throw InputError(fmt::format(
        "scene.mesh.cells: {} is {:.3g} elements, about {:.3g} GB per process on {} rank(s) (1 kB "
        "per element over the ranks, 100 B on each); this machine has {:.3g} GB",
        cells, ne, need / 1e9, ranks, pages * page / 1e9));
}

Mesh build_mesh(const Json& m, const std::string& scene_dir) {
  const std::string gen = m.at("generator");
  const auto size = vec3(m.at("size"));
  const std::array<int, 3> cells = {m["cells"][0].get<int>(), m["cells"][1].get<int>(),
                                    m["cells"][2].get<int>()};
  const std::array<double, 3> grading = {m.at("x_grading").get<double>(),
                                         m.at("y_grading").get<double>(),
                                         m.at("z_grading").get<double>()};
  if (gen == "box" || gen == "tapered_block") check_block_mesh_size(cells);
  if (gen == "box") return make_box(size, cells, grading);
  if (gen == "tire") return make_tire(tire_params(m));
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
  try {
    return read_gmsh(f.string());
  } catch (const InputError& e) {
    throw InputError(std::string("scene.mesh.file: ") + e.what());  // the key, then the file
  }
}

}  // namespace

void Simulation::assemble() {
  mesh_ = build_mesh(scene_.at("mesh"), opt_.scene_dir);
  // Tpetra is initialised by the caller; the exchange asks it for the communicator
  const auto [rank, size] = NodeExchange::rank_and_size(opt_.serial);
  lm_ = distribute(mesh_, rank, size);
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (size_t k = 0; k < mesh_.x0.size(); ++k)
      lo[k % 3] = std::min(lo[k % 3], mesh_.x0[k]), hi[k % 3] = std::max(hi[k % 3], mesh_.x0[k]);
    for (int d = 0; d < 3; ++d) body_size_ = std::max(body_size_, hi[d] - lo[d]);
  }
  ex_ = std::make_unique<NodeExchange>(lm_, opt_.serial);
  // one element block per part (the mesh's connectivity moves into them)
  block_ = std::make_unique<ElementParts>(scene_, mesh_, lm_);
  if (!scene_.at("membranes").empty())
    membranes_ = std::make_unique<Membranes>(scene_.at("membranes"), mesh_, lm_);

  const int n = lm_.num_local();
  nf_.num_local = n;
  nf_.num_owned = lm_.num_owned;
  nf_.u.assign(3 * size_t(n), 0.0);
  nf_.v = nf_.u;
  nf_.v_prev = nf_.u;
  nf_.f = nf_.u;
  nf_.mass.assign(n, 0.0);

  // the initial rotation's axis point: given, or the tire's centre, or the origin
  const std::array<double, 3> axis_point = scene_.at("mesh").at("generator") == "tire"
                                               ? tire_params(scene_.at("mesh")).center
                                               : std::array<double, 3>{0.0, 0.0, 0.0};
  apply_initial_velocity(scene_.at("initial_velocity"), lm_, nf_.v.data(), axis_point);
  T0_ = scene_.at("thermal").at("initial_temperature");
  check_node_overlaps(scene_.at("constraints"), scene_.at("rigid_bodies"), mesh_);
  constraints_ = build_constraints(scene_.at("constraints"), mesh_, lm_);
  for (auto& b : build_rigid_bodies(scene_.at("rigid_bodies"), mesh_, lm_))
    constraints_.push_back(std::move(b));
  loads_ = build_loads(scene_.at("loads"), mesh_, lm_);
  if (!loads_.empty()) f_ext_.assign(3 * size_t(n), 0.0);
  alpha_damp_ = scene_.at("damping").at("mass_proportional");
  assemble_mass();
  for (auto& [name, pj] : contact_pairs(scene_)) {
    ContactSetup cs =
        build_contact(scene_, pj, name.empty() ? "scene.contact" : "scene.contact." + name, mesh_,
                      lm_, *block_, nf_.mass.data(), *ex_, opt_.scene_dir);
    named_pairs_ = !name.empty();
    if (pairs_.empty()) {
      slave_faces_global_ = std::move(cs.slave_faces_global);
      T0_ = cs.T0;
      T_node_.assign(lm_.num_local(), T0_);
    }
    pairs_.push_back({name, std::move(cs.pair), {}, false, pj.at("master").get<std::string>()});
  }
  if (!pairs_.empty()) contact_ = pairs_.front().pair.get();
  const Json& win = scene_.at("output").at("average_window");
  const double w0 = win.at("start"), w1 = win.at("end");
  if (w1 > 0 || w0 > 0) {
    if (!(w1 > w0))
      throw InputError(fmt::format(
          "scene.output.average_window: end ({:.6g} s) must be after start ({:.6g} s)", w1, w0));
    if (!contact_)
      throw InputError(
          "scene.output.average_window: averages the contact fields and needs a contact block "
          "(scene.contact)");
    for (auto& p : pairs_) p.pair->set_window(w0, w1);
  }
  if (scene_.at("thermal").at("enabled").get<bool>()) {
    if (!contact_)
      throw InputError(
          "scene.thermal.enabled: the thermal model is heated by friction and needs a contact "
          "block (scene.contact)");
    if (pairs_.size() > 1)
      throw InputError(fmt::format(
          "scene.thermal.enabled: the thermal model heats one contact pair (scene.contact has "
          "{}); give the heated surfaces as one pair",
          pairs_.size()));
    const Json& th = scene_.at("thermal");
    const double T0 = th.at("initial_temperature"),
                 T_max = scene_.at("watchdog").at("max_temperature");
    if (!(T0 < T_max))
      throw InputError(fmt::format(
          "scene.thermal.initial_temperature: {:.6g} K is not below "
          "scene.watchdog.max_temperature = {:.6g} K (the run would stop at its first sync)",
          T0, T_max));
    if (th.at("model") == "columns") {
      // the thinnest and the thickest cell differ by grading^(cells - 1): past 1e12 the
      // column's matrix (conductances k / dz) is singular to double precision
      const double g = th.at("columns").at("grading"), n = th.at("columns").at("cells");
      const double spread = std::pow(g, n - 1);
      if (!(spread <= 1e12))
        throw InputError(fmt::format(
            "scene.thermal.columns: grading^(cells - 1) = {:.3g} is above 1e12 (cells {:.0f}, "
            "grading {:.6g}): the thinnest and thickest cells differ by more than the column's "
            "matrix resolves in double precision; use fewer cells or a smaller grading",
            spread, n, g));
    }
    thermal_ =
        std::make_unique<ThermalCoupling>(scene_.at("thermal"), mesh_, slave_faces_global_, lm_,
                                          *contact_, opt_.serial ? MPI_COMM_SELF : MPI_COMM_WORLD);
  }
}

// Lumped (row-sum) mass, with fixed mass scaling (time.mass_scaling_dt = target > 0): the
// density of elements whose step is below target / dt_safety is raised to reach it, then the
// nodes of the membranes whose cords' Gershgorin step (with the assembled mass, the elements'
// added share included) is below it get the mass that brings it there. The added mass is in
// the nodal mass (kinetic energy, damping, contact and constraints see it), in summary.json and
// in grip.log.
void Simulation::assemble_mass() {
  const double target = scene_.at("time").at("mass_scaling_dt");
  const double safety = scene_.at("time").at("dt_safety");
  const auto dts = block_->reference_stable_steps();
  double dt_min = dts.empty() ? 1e300 : *std::min_element(dts.begin(), dts.end());
  ex_->min(&dt_min, 1);
  dt_reference_ = target > 0 ? std::max(dt_min, target / safety) : dt_min;
  if (target > 0) {
    std::vector<double> factor(dts.size(), 1.0);
    for (size_t e = 0; e < dts.size(); ++e)
      factor[e] = std::max(1.0, std::pow(target / (safety * dts[e]), 2));
    double added = block_->scale_density(factor);
    ex_->sum(&added, 1);
    added_mass_ = added;
  }
  double added_membranes = 0, scaled_nodes = 0;
  // the energies' round-off: W ~ M eps^2 / 2 per volume at a strain of ~5e-7
  energy_floor_ = 0;
  for (int e = 0; e < block_->num_elements(); ++e)
    energy_floor_ += 1e-13 * block_->volume(e) * block_->wave_modulus(e);
  ex_->sum(&energy_floor_, 1);
  block_->add_lumped_mass(nf_.mass.data());
  block_->release_setup_data();
  if (membranes_) membranes_->add_lumped_mass(nf_.mass.data());
  ex_->sum_to_owned(nf_.mass.data(), 1);
  ex_->owned_to_ghosts(nf_.mass.data(), 1);
  if (membranes_) {
    // the cords' step with the assembled masses: rubber and membrane mass at the nodes
    std::vector<double> rows(3 * size_t(nf_.num_local), 0.0);
    membranes_->add_stiffness_row_sums(rows.data());
    ex_->sum_to_owned(rows.data(), 3);
    if (target > 0) {
      int nodes = 0;
      double a[2] = {membranes_->scale_mass(rows.data(), nf_.mass.data(), nf_.num_owned,
                                            target / safety, nodes),
                     double(nodes)};
      ex_->sum(a, 2);
      ex_->owned_to_ghosts(nf_.mass.data(), 1);
      added_membranes = a[0], scaled_nodes = a[1];
    }
    dt_membrane_ = membranes_->stable_step(rows.data(), nf_.mass.data(), nf_.num_owned);
    ex_->min(&dt_membrane_, 1);
  }
  if (target > 0) {
    const double added_elements = added_mass_;
    added_mass_ += added_membranes;
    double total = 0;
    for (int i = 0; i < nf_.num_owned; ++i) total += nf_.mass[i];
    ex_->sum(&total, 1);
    const double base = total - added_mass_;
    log_.line(fmt::format(
        "mass scaling to a step of {:.4g} s (time.mass_scaling_dt): {:.6g} kg added ({:.3g} % of "
        "the {:.6g} kg of the mesh): {:.6g} kg to the elements{}",
        target, added_mass_, base > 0 ? 100 * added_mass_ / base : 0.0, base, added_elements,
        membranes_
            ? fmt::format(", {:.6g} kg at {:.0f} membrane nodes", added_membranes, scaled_nodes)
            : std::string()));
  }
  const int n = nf_.num_local;
  nf_.inv_mass.resize(n);
  for (int i = 0; i < n; ++i) nf_.inv_mass[i] = nf_.mass[i] > 0 ? 1.0 / nf_.mass[i] : 0.0;
  for (auto& c : constraints_) c->setup(nf_, *ex_);
}

// f = f_ext - f_int - alpha m v + f_contact on the local nodes, assembled on the owners.
void Simulation::compute_forces(bool energies) {
  std::fill(nf_.f.begin(), nf_.f.end(), 0.0);
  t_elements_.start();
  elem_ = block_->internal_forces(nf_.u.data(), nf_.v.data(), nf_.f.data(), energies, ls_.dt_prev);
  if (membranes_)
    membrane_energy_ = membranes_->add_forces(lm_.x0.data(), nf_.u.data(), nf_.f.data(), energies);
  t_elements_.stop();
  if (!loads_.empty()) {
    std::fill(f_ext_.begin(), f_ext_.end(), 0.0);
    for (const auto& L : loads_) L->add_forces(ls_.t, lm_.x0.data(), nf_.u.data(), f_ext_.data());
    for (size_t k = 0; k < nf_.f.size(); ++k) nf_.f[k] += f_ext_[k];
  }
  if (alpha_damp_ > 0) {
    // owned nodes only: the exchange adds the ghosts' entries to their owners
    const int n = lm_.num_owned;
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) nf_.f[3 * i + d] -= alpha_damp_ * nf_.mass[i] * nf_.v[3 * i + d];
  }
  if (contact_) {
    t_contact_.start();
    for (auto& p : pairs_)
      p.tot = p.pair->apply(lm_.x0.data(), nf_.u.data(), nf_.v.data(), ls_.dt_prev, ls_.t,
                            T_node_.data(), nf_.f.data(),
                            [this](double* a, int nc) { ex_->sum_to_owned(a, nc); });
    for (auto& p : pairs_) p.touched = p.touched || p.tot.normal_force > 0;
    ctot_ = pairs_.front().tot;
    for (size_t k = 1; k < pairs_.size(); ++k) {
      const ContactTotals& o = pairs_[k].tot;
      ctot_.normal_force += o.normal_force;
      for (int d = 0; d < 3; ++d) ctot_.friction_force[d] += o.friction_force[d];
      ctot_.contact_area += o.contact_area;
      ctot_.max_pressure = std::max(ctot_.max_pressure, o.max_pressure);
      ctot_.frictional_power += o.frictional_power;
      ctot_.damping_power += o.damping_power;
      ctot_.road_power += o.road_power;
      ctot_.contact_energy += o.contact_energy;
      ctot_.nodes_in_contact += o.nodes_in_contact;
      ctot_.wlf_clamped += o.wlf_clamped;
      ctot_.table_clamped += o.table_clamped;
      if (o.max_penetration > ctot_.max_penetration) {
        ctot_.max_penetration = o.max_penetration;
        ctot_.max_penetration_node = o.max_penetration_node;
      }
    }
    t_contact_.stop();
  }
  t_exchange_.start();
  ex_->sum_to_owned(nf_.f.data(), 3);
  // the owners' f_ext, for the power of the loads (the ghosts' shares are on other ranks)
  if (!loads_.empty() && ex_->size() > 1) ex_->sum_to_owned(f_ext_.data(), 3);
  t_exchange_.stop();
}

// The stable step of the elements (and of the penalty springs), over all ranks.
double Simulation::stable_step(double* inverted) {
  // with it, in the same reduction: the lowest global id of an inverted element (1e300: none),
  // so that every rank stops at an inversion that one rank found
  double dts[2] = {std::min(elem_.dt_min, dt_membrane_), *inverted};
  ex_->min(dts, 2);
  *inverted = dts[1];
  // each pair's penalty springs on top of the step so far (conservative for a node in two)
  for (const auto& p : pairs_) {
    dts[0] = p.pair->stable_step(dts[0]);
    ex_->min(dts, 1);
  }
  return dts[0];
}

long long Simulation::smallest_step_element(double* best) {
  // the lowest global id among the elements with the smallest step (the same on any number of
  // ranks)
  *best = elem_.dt_min;
  ex_->min(best, 1);
  double id = elem_.dt_element >= 0 && elem_.dt_min == *best
                  ? -double(lm_.elem_gid[elem_.dt_element])
                  : -1e300;
  ex_->max(&id, 1);
  return static_cast<long long>(-id);
}

Watchdogs::StepSetter Simulation::step_setter() {
  // Only the elements' steps change during a run (the membranes' and the contact springs' are
  // fixed at set-up), so a collapsing step is an element's.
  Watchdogs::StepSetter by;
  by.element = smallest_step_element(&by.element_dt);
  // its centre and J, from the rank that has it
  double data[4] = {-1e300, -1e300, -1e300, -1e300};
  if (elem_.dt_element >= 0 && lm_.elem_gid[elem_.dt_element] == by.element)
    block_->centre(elem_.dt_element, lm_.x0.data(), nf_.u.data(), data, &data[3]);
  ex_->max(data, 4);
  for (int i = 0; i < 3; ++i) by.centre[i] = data[i];
  by.J = data[3];
  return by;
}

// The dissipation up to t(n) heats the surface over the interval just ended; the new
// temperatures enter mu from the next step on. Then the temperature watchdog.
void Simulation::thermal_sync() {
  t_thermal_.start();
  try {
    thermal_->sync(ls_.t, *contact_, T_node_.data());
  } catch (const NumericalFailure& e) {
    t_thermal_.stop();
    fail(fmt::format("{} (the sync at step {}, t = {:.6e} s)", e.what(), ls_.step, ls_.t));
  }
  t_thermal_.stop();
  while (ls_.next_sync <= ls_.t + 1e-9 * thermal_->interval())
    ls_.next_sync += thermal_->interval();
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
  const std::string stop = watch_.temperature(tw[0], tw[1], ls_.step, ls_.t);
  if (!stop.empty()) fail(stop);
}

// v(n+1/2) of the owned nodes, then the constraints'; the powers of the external forces and of
// the Rayleigh damping with v(n-1/2) and v(n+1/2).
void Simulation::update_velocities(const StepTimes& st, PowerPair& external, PowerPair& viscous,
                                   double& check) {
  const int n_own = lm_.num_owned;
  // v(n-1/2) kept and v(n+1/2) formed in one pass; the finiteness check sums |v| in three
  // independent chains (one per component: a single chain is a serial dependency of 3n adds)
  double* v = nf_.v.data();
  double* vp = nf_.v_prev.data();
  const double* f = nf_.f.data();
  const double* im = nf_.inv_mass.data();
  double c0 = 0, c1 = 0, c2 = 0;
  for (int i = 0; i < n_own; ++i) {
    const double s = st.dt_avg * im[i];
    double* vi = v + 3 * i;
    double* pi = vp + 3 * i;
    const double* fi = f + 3 * i;
    pi[0] = vi[0];
    pi[1] = vi[1];
    pi[2] = vi[2];
    vi[0] += s * fi[0];
    vi[1] += s * fi[1];
    vi[2] += s * fi[2];
    c0 += std::abs(vi[0]);
    c1 += std::abs(vi[1]);
    c2 += std::abs(vi[2]);
  }
  check = c0 + c1 + c2;
  const bool root = ex_->rank() == 0;
  for (auto& c : constraints_) c->impose(st, nf_, *ex_, root, external);
  if (!loads_.empty()) {
    // f_ext assembled on the owners (compute_forces): its power with the owned velocities,
    // which are the only ones this step has updated (ghosts still hold v(n-1/2))
    for (int i = 0; i < n_own; ++i)
      for (int d = 0; d < 3; ++d) {
        const double fe = f_ext_[3 * i + d];
        if (fe == 0.0) continue;
        external.prev += fe * nf_.v_prev[3 * i + d];
        external.next += fe * nf_.v[3 * i + d];
      }
  }
  if (alpha_damp_ > 0) {
    // the damping force's power at both half steps, one accumulator per component (as above)
    const double* m = nf_.mass.data();
    double p[3] = {0, 0, 0}, q[3] = {0, 0, 0};
    for (int i = 0; i < n_own; ++i) {
      const double am = alpha_damp_ * m[i];
      for (int d = 0; d < 3; ++d) {
        const double fd = am * vp[3 * i + d];
        p[d] += fd * vp[3 * i + d];
        q[d] += fd * v[3 * i + d];
      }
    }
    viscous.prev += p[0] + p[1] + p[2];
    viscous.next += q[0] + q[1] + q[2];
  }
}

// Penetration and friction-clamp watchdogs (cmax: max pressure, penetration over ranks).
void Simulation::check_contact(const double cmax[2], double wlf_clamps, double table_clamps) {
  res_.max_penetration = std::max(res_.max_penetration, cmax[1]);
  // a body that starts inside the master, by less than the watchdog stops (an overclosure: the
  // penalty pushes it out in the first steps, with energy the scene did not mean to give it)
  if (ls_.step == 0 && cmax[1] > 1e-6 && !watch_.penetration_exceeded(cmax[1]))
    warn(fmt::format(
        "scene.contact: slave nodes start inside the master, by up to {:.3g} of their face "
        "length (an initial overclosure: the penalty springs push the body out in the first "
        "steps); place the surfaces to touch",
        cmax[1]));
  if (watch_.penetration_exceeded(cmax[1])) {
    // the node: the lowest global id among the ranks that hold the largest value
    double id = ctot_.max_penetration == cmax[1] && ctot_.max_penetration_node >= 0
                    ? -double(lm_.node_gid[ctot_.max_penetration_node])
                    : -1e300;
    ex_->max(&id, 1);
    fail(watch_.penetration(cmax[1], static_cast<long long>(-id), ls_.step, ls_.t));
  }
  const std::string stop = watch_.clamps(wlf_clamps, table_clamps, ls_.step, ls_.t);
  if (!stop.empty()) fail(stop);
}

// One history row at t(n): energies and balance, contact and thermal totals, the constraints'
// columns. sums: the step's reductions (see run()); cmax: max pressure, penetration.
void Simulation::record_history(const StepTimes& st, const EnergyLedger::AtStep& w,
                                const double* sums, const double* cmax, bool last) {
  const int n_own = lm_.num_owned;
  const double w_prev = st.dt_prev + st.dt_next > 0 ? st.dt_prev / (st.dt_prev + st.dt_next) : 0.0;
  // v(n) interpolated between the half steps; kinetic energy of owned nodes + plate masses
  double e[3] = {0, elem_.strain_energy + membrane_energy_, elem_.hourglass_energy};
  for (int i = 0; i < n_own; ++i)
    for (int d = 0; d < 3; ++d) {
      const double vn = nf_.v_prev[3 * i + d] + w_prev * (nf_.v[3 * i + d] - nf_.v_prev[3 * i + d]);
      e[0] += 0.5 * nf_.mass[i] * vn * vn;
    }
  ex_->sum(e, 3);
  for (const auto& c : constraints_) c->add_kinetic_energy(w_prev, e[0]);
  const double KE = e[0], IE = e[1] + e[2];
  const double Ec = sums[11];
  const double err = ledger_.error(ls_.step, KE, IE, Ec, w);
  // the balance is judged once the energies are above their round-off (see energy_floor_)
  const bool judged = ls_.step >= kEnergyCheckStart &&
                      std::max({KE, IE, std::abs(w.external_work)}) > energy_floor_;
  if (judged) {
    res_.max_energy_error = std::max(res_.max_energy_error, err);
    if (IE > 0) res_.max_hourglass_share = std::max(res_.max_hourglass_share, e[2] / IE);
  }
  // columns of physics the scene lacks (contact, thermal) are zero, the temperatures T0
  const double Ft = std::sqrt(sums[7] * sums[7] + sums[8] * sums[8] + sums[9] * sums[9]);
  const double mu_eff = sums[6] > 0 ? Ft / sums[6] : 0.0;
  // surface temperatures: area-weighted mean over the nodes in contact, max over the
  // slave surface (without the thermal model they stay thermal.initial_temperature)
  double T_c = T0_, T_max = T0_, Q_body = 0, Q_road = 0;
  if (contact_ && thermal_) {
    double ts[2] = {0, 0}, tmax = -1e300;
    for (const auto& p : pairs_) {
      const ContactPair& cp = *p.pair;
      const auto& sn = cp.slave_nodes();
      const auto& A = cp.area();
      const auto& status = cp.status();
      for (int s = 0; s < cp.num_slave(); ++s) {
        if (!cp.owned(s)) continue;
        const double T = T_node_[sn[s]];
        tmax = std::max(tmax, T);
        if (status[s] != 0) {
          ts[0] += A[s] * T;
          ts[1] += A[s];
        }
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
  std::vector<double> part_energy;
  if (block_->named()) {
    part_energy = block_->part_energy();
    ex_->sum(part_energy.data(), static_cast<int>(part_energy.size()));
  }
  std::vector<double> row = {ls_.t,
                             KE,
                             IE,
                             w.external_work,
                             ledger_.frictional(),
                             w.viscous,
                             Ec,
                             err,
                             sums[6],
                             sums[7],
                             sums[8],
                             sums[9],
                             mu_eff,
                             sums[10],
                             cmax[0],
                             T_c,
                             T_max,
                             Q_body,
                             Q_road,
                             e[2],
                             e[1],
                             st.dt_next,
                             double(ls_.step)};
  row.insert(row.end(), part_energy.begin(), part_energy.end());
  if (block_->viscoelastic()) row.push_back(ledger_.viscoelastic());
  if (membranes_) {
    std::vector<double> me = membranes_->energy();
    ex_->sum(me.data(), static_cast<int>(me.size()));
    row.insert(row.end(), me.begin(), me.end());
  }
  if (named_pairs_) {
    // per pair: normal force, friction force x y z, mu_eff, contact area, max pressure,
    // frictional dissipation (the pair's nodes' accumulated energy)
    const size_t np = pairs_.size();
    std::vector<double> v(7 * np), vmax(np);
    for (size_t k = 0; k < np; ++k) {
      const ContactTotals& o = pairs_[k].tot;
      v[7 * k] = o.normal_force;
      for (int d = 0; d < 3; ++d) v[7 * k + 1 + d] = o.friction_force[d];
      v[7 * k + 4] = o.contact_area;
      const ContactPair& cp = *pairs_[k].pair;
      for (int sl = 0; sl < cp.num_slave(); ++sl)
        if (cp.owned(sl)) v[7 * k + 5] += cp.dissipated()[sl];
      vmax[k] = o.max_pressure;
    }
    ex_->sum(v.data(), static_cast<int>(v.size()));
    ex_->max(vmax.data(), static_cast<int>(np));
    for (size_t k = 0; k < np; ++k) {
      const double* a = &v[7 * k];
      const double Ft = std::sqrt(a[1] * a[1] + a[2] * a[2] + a[3] * a[3]);
      row.insert(row.end(),
                 {a[0], a[1], a[2], a[3], a[0] > 0 ? Ft / a[0] : 0.0, a[4], vmax[k], a[5]});
    }
  }
  for (const auto& c : constraints_) c->values(*ex_, row);
  if (thermal_) row.push_back(thermal_->totals().losses);
  emit_history(row, w_prev, last);
  // the balance stops the run when its error stays over the limit for kEnergyRowsOver judged
  // rows in a row: a blow-up grows and stays; a first contact of a moving master with a body
  // at rest, where every energy is about the penalty's one-step error, passes in a row or two
  const std::string stop = judged ? watch_.energy(err, ls_.step, kEnergyCheckStart, ls_.t) : "";
  ls_.energy_rows_over = stop.empty() ? 0 : ls_.energy_rows_over + 1;
  if (ls_.energy_rows_over >= kEnergyRowsOver || (last && ls_.energy_rows_over > 0))
    fail(ls_.energy_rows_over > 1 ? fmt::format("{} (over the limit at the last {} history rows)",
                                                stop, ls_.energy_rows_over)
                                  : stop);
}

// The history row of this step, and the probes' values, into the outputs (see emit_history's
// declaration). Default: as they are, the next row due at the next multiple of the interval
// past t. exact_times: the rows at the multiples this step reached, interpolated with the
// previous step's row; the energy error recomputed from the interpolated energies.
void Simulation::emit_history(std::vector<double>& row, double w_prev, bool last) {
  const double* pv =
      probes_ ? probes_->sample(nf_, w_prev, contact_ ? T_node_.data() : nullptr, *ex_).data()
              : nullptr;
  if (!exact_) {
    res_.history.push_back(row);
    if (pv) keep_probe_means(pv);
    if (history_) history_->write_row(row);
    if (probe_file_) probe_file_->write(ls_.t, pv);
    while (ls_.next_hist <= ls_.t + 1e-9 * h_int_) ls_.next_hist += h_int_;
    return;
  }
  const size_t H = row.size();
  exact_buf_.assign(row.begin(), row.end());
  if (pv) exact_buf_.insert(exact_buf_.end(), pv, pv + Probes::kValues * size_t(probes_->size()));
  exact_rows_.clear();
  if (!exact_->add(ls_.step, ls_.t, exact_buf_.data(), exact_buf_.size(), ls_.next_hist,
                   exact_rows_) &&
      !warned_exact_) {
    warn(fmt::format(
        "scene.output.exact_times: the step to t = {:.6g} s passed a multiple of {:.6g} s "
        "without a history row of the step before it (a step more than twice the one before, "
        "or a restart from a checkpoint without that row): its row is at its own time",
        ls_.t, h_int_));
    warned_exact_ = true;
  }
  if (last && (exact_rows_.empty() || std::abs(exact_rows_.back().t - ls_.t) > 1e-9 * h_int_))
    exact_rows_.push_back({ls_.t, exact_buf_});
  for (auto& r : exact_rows_) {
    // columns: time, kinetic, internal, external work, frictional, viscous, contact, error
    double* v = r.v.data();
    v[7] = ledger_.error_of(v[1], v[2], v[3], v[4], v[5], v[6]);
    std::vector<double> h(v, v + H);
    if (history_) history_->write_row(h);
    res_.history.push_back(std::move(h));
    if (probe_file_) probe_file_->write(r.t, v + H);
    if (probes_) keep_probe_means(v + H);
  }
}

// The probes' means of one history row into the result (RunResult::probe_history).
void Simulation::keep_probe_means(const double* values) {
  res_.probe_history.emplace_back(Probes::kValues * probes_->names().size());
  probes_->means(values, res_.probe_history.back().data());
}

void Simulation::setup_output_choices() {
  const Json& out = scene_.at("output");
  field_selection_ = FieldSelection(out.at("fields").get<std::vector<std::string>>());
  probes_.reset();
  if (!out.at("probes").empty()) {
    probes_ = std::make_unique<Probes>(out.at("probes"), mesh_, lm_,
                                       scene_.at("thermal").at("initial_temperature"));
    probes_->attach(contact_pointers());
    res_.probes = probes_->summary();
    res_.probe_names = probes_->names();
  }
  if (out.at("exact_times").get<bool>()) {
    double h = out.at("history_interval");
    if (h <= 0) h = scene_.at("time").at("end").get<double>() / 1000;
    // the step number is the later step's; every other column is interpolated
    exact_ = std::make_unique<ExactTimes>(h, std::vector<int>{res_.column("step")});
  }
}

// The live line (a terminal: rewritten every 0.5 s) and the progress lines (grip.log always,
// stdout with progress_lines): one at every tenth of time.end reached, after progress_seconds
// (30 s) of wall time without one, and at the last step. Rank 0 alone; no communication.
void Simulation::progress(bool last, double t_end, double dt_next) {
  if (ex_->rank() != 0) return;
  const bool lines = opt_.progress_lines || log_.is_open();
  if (!opt_.progress && !lines) return;
  const auto now = std::chrono::steady_clock::now();
  const double el = std::chrono::duration<double>(now - wall0_).count();
  const double err = res_.history.empty() ? 0.0 : res_.history.back()[7];
  if (opt_.progress &&
      (last || std::chrono::duration<double>(now - last_progress_).count() > 0.5)) {
    last_progress_ = now;
    const double eta = ls_.t > 0 ? el * (t_end - ls_.t) / ls_.t : 0.0;
    fmt::print(stderr,
               "\rstep {:>8}  t {:.4e} s  dt {:.3e} s  ETA {:>6.1f} s  energy error {:.2e}   {}",
               ls_.step, ls_.t, dt_next, eta, err, last ? "\n" : "");
  }
  if (!lines) return;
  const int decile = static_cast<int>(std::floor(10 * ls_.t / t_end * (1 + 1e-12)));
  if (!last && decile <= last_decile_ &&
      std::chrono::duration<double>(now - last_line_).count() < opt_.progress_seconds)
    return;
  // ETA from the pace since this run started (a restart: since its checkpoint)
  const double t0 =
      res_.restarted_from.is_null() ? 0.0 : res_.restarted_from.at("time").get<double>();
  const double eta = ls_.t > t0 ? el * (t_end - ls_.t) / (ls_.t - t0) : 0.0;
  const std::string line = fmt::format(
      "step {} t {:.4e} s of {:.4e} s ({:.0f} %), dt {:.3e} s, wall {:.1f} s, ETA {:.1f} s, "
      "energy error {:.2e}",
      ls_.step, ls_.t, t_end, 100 * ls_.t / t_end, dt_next, el, eta, err);
  if (opt_.progress_lines) {
    fmt::print(stdout, "{}\n", line);
    std::fflush(stdout);
  }
  log_.line(line);
  last_line_ = now;
  last_decile_ = std::max(last_decile_, decile);
}

// A warning: on stderr (rank 0) and in grip.log.
void Simulation::warn(const std::string& text) {
  res_.warnings.push_back(text);
  if ((ex_ && ex_->rank() != 0) || opt_.quiet) return;
  fmt::print(stderr, "warning: {}\n", text);
  log_.line("warning: " + text);
}

void Simulation::close_log(const std::string& status, const std::string& message) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  log_.line(fmt::format("finished: status {}, {} steps, t = {:.6g} s, wall time {:.2f} s{}{}",
                        status, ls_.step, ls_.t, wall, message.empty() ? "" : ": ", message));
}

// u(n+1) = u(n) + dt v(n+1/2) on the owned nodes, the constraints' own positions; ghosts.
void Simulation::advance_positions(double dt) {
  t_update_.start();
  for (int i = 0; i < 3 * lm_.num_owned; ++i) nf_.u[i] += dt * nf_.v[i];
  for (auto& c : constraints_) c->advance(dt);
  t_update_.stop();
  t_exchange_.start();
  ex_->owned_to_ghosts({nf_.u.data(), nf_.v.data()}, 3);  // one exchange for both
  t_exchange_.stop();
  ls_.t += dt;
  ls_.dt_prev = dt;
}

void Simulation::history_columns() {
  res_.columns = history_base_columns();
  if (block_->named())
    for (const auto& p : block_->parts()) res_.columns.push_back("internal_energy_" + p.name);
  if (block_->viscoelastic()) res_.columns.push_back("viscoelastic_dissipation");
  if (membranes_)
    for (const auto& m : membranes_->entries()) res_.columns.push_back("membrane_energy_" + m.name);
  if (named_pairs_)
    for (const auto& p : pairs_)
      for (const char* c :
           {"normal_force", "friction_force_x", "friction_force_y", "friction_force_z", "mu_eff",
            "contact_area", "max_contact_pressure", "frictional_dissipation"})
        res_.columns.push_back(std::string(c) + "_" + p.name);
  for (const auto& c : constraints_) c->columns(res_.columns);
  if (thermal_) res_.columns.push_back("heat_losses");
}

void Simulation::open_outputs(double t_ckpt) {
  if (!opt_.write_files || ex_->rank() != 0) return;
  const bool restart = !opt_.restart_dir.empty();
  const bool in_place = restart && same_directory(opt_.restart_dir, out_dir_);
  // on restart, the rows before the checkpoint come from the restart directory's history
  std::vector<std::string> old_rows;
  // exact_times: the rows at the multiples before the checkpoint's next one (a row between the
  // checkpoint's step and its predecessor is written again by this run)
  const double copy_before =
      exact_ ? std::min(t_ckpt * (1 - 1e-12), ls_.next_hist - 0.5 * h_int_) : t_ckpt * (1 - 1e-12);
  if (restart) {
    std::ifstream h(opt_.restart_dir + "/history.csv");
    std::string line;
    std::getline(h, line);  // header
    while (std::getline(h, line)) {
      if (line.empty()) continue;
      if (std::stod(line.substr(0, line.find(','))) < copy_before) old_rows.push_back(line);
    }
  }
  std::filesystem::create_directories(out_dir_);
  // Everything in the directory is now this run's: a checkpoint left by an earlier run would
  // let a later --restart splice that run onto this one's history. Only a restart continuing
  // in place keeps the checkpoint it started from (it belongs to the same run, and it is the
  // one to fall back on if this run stops before writing its own).
  if (!in_place) {
    std::error_code ec;
    std::filesystem::remove_all(out_dir_ + "/checkpoint", ec);
    if (ec)
      throw std::runtime_error(
          fmt::format("{}/checkpoint: cannot remove the checkpoint of an "
                      "earlier run: {}",
                      out_dir_, ec.message()));
  }
  history_ = std::make_unique<HistoryWriter>(out_dir_ + "/history.csv", res_.columns);
  for (const auto& l : old_rows) history_->write_raw_row(l);
  if (probes_)
    probe_file_ =
        std::make_unique<ProbeWriter>(out_dir_ + "/probes.csv", *probes_,
                                      restart ? opt_.restart_dir + "/probes.csv" : "", copy_before);
  // on restart fields.h5 starts with the frames before the checkpoint, so that fields.xdmf
  // shows the whole run; without a readable earlier fields.h5, this run's frames only
  const std::string earlier = opt_.restart_dir + "/fields.h5";
  if (restart && std::filesystem::exists(earlier)) {
    try {
      fields_ = std::make_unique<FieldsWriter>(out_dir_, mesh_.x0, mesh_.hex,
                                               FieldsWriter::Earlier{earlier, t_ckpt});
      log_.line(fmt::format("fields.h5: {} frame(s) before t = {:.6g} s from {}",
                            fields_->carried(), t_ckpt, earlier));
    } catch (const std::runtime_error& e) {
      warn(fmt::format("the frames before the checkpoint are not in fields.h5: {}", e.what()));
    }
  } else if (restart) {
    warn(fmt::format("the frames before the checkpoint are not in fields.h5: no {}", earlier));
  }
  if (!fields_) fields_ = std::make_unique<FieldsWriter>(out_dir_, mesh_.x0, mesh_.hex);
  // a run killed from here on leaves a summary that says it never finished
  Json running = {{"status", "running"}, {"ranks", ex_->size()}, {"scene", scene_}};
  if (!res_.restarted_from.is_null()) running["restarted_from"] = res_.restarted_from;
  write_summary(out_dir_, running);
}

void Simulation::fail(const std::string& what) {
  finish_result();
  throw NumericalFailure(what);
}

// The warnings of the scene: keys its choices ignore (given by the caller), a run that ends
// within a few steps, a prescribed spin that does not start at the initial velocity's, a body
// that is not in metres.
void Simulation::scene_warnings() {
  for (const auto& w : opt_.warnings) warn(w);
  const Json& tm = scene_.at("time");
  const double t_end = tm.at("end"), dt_fixed = tm.at("dt");
  const double dt = dt_fixed > 0 ? dt_fixed : tm.at("dt_safety").get<double>() * dt_reference_;
  if (dt > 0 && t_end / dt < 10)
    warn(
        fmt::format("scene.time.end = {:.4g} s is about {:.0f} step(s) of {:.3g} s: the run "
                    "ends before a wave crosses an element a few times",
                    t_end, std::ceil(t_end / dt), dt));
  if (opt_.restart_dir.empty())  // a restart continues the checkpoint's spin
    for (const auto& w :
         spin_start_warnings(scene_.at("rigid_bodies"), scene_.at("initial_velocity")))
      warn(w);
  if (thermal_ && scene_.at("thermal").at("coupling_interval").get<double>() > 0.5 * t_end)
    warn(fmt::format(
        "scene.thermal.coupling_interval = {:.4g} s is more than half of time.end = {:.4g} s: "
        "the friction sees at most one temperature update",
        scene_.at("thermal").at("coupling_interval").get<double>(), t_end));
  if (thermal_ && scene_.at("thermal").at("model") == "columns") {
    // the column resolves the heated layer when the cell at the depth heat diffuses in the
    // run, d = sqrt(kappa time.end), is thinner than d; otherwise the surface temperature,
    // reconstructed from the top cells, is not resolved (a first cell of 77 um against
    // d = 24 um gave 1.5 times the exact rise)
    const Json& th = scene_.at("thermal");
    const Json& col = th.at("columns");
    const double kappa = th.at("conductivity").get<double>() /
                         (th.at("density").get<double>() * th.at("specific_heat").get<double>());
    const double d = std::sqrt(kappa * t_end);
    const std::vector<double> cells =
        thermal::column_cell_sizes(col.at("depth"), col.at("cells"), col.at("grading"));
    size_t j = 0;  // the cell that holds the depth d (or the last)
    for (double top = 0; j + 1 < cells.size() && top + cells[j] < d; ++j) top += cells[j];
    const double dz = cells[j];
    if (dz > d)
      warn(fmt::format(
          "scene.thermal.columns: the cell at the depth heat diffuses in the run, sqrt(kappa "
          "time.end) = {:.3g} m, is {:.3g} m thick: the column does not resolve the heated "
          "layer and the surface temperature is not accurate (more cells, or a grading that makes "
          "the cells near that depth thinner than it)",
          d, dz));
  }
  if (body_size_ > 10.0)
    warn(
        fmt::format("scene.mesh: the body is {:.4g} m across; grip's lengths are in metres "
                    "(a size given in mm?)",
                    body_size_));
}

// At the end of a run: contact pairs that never touched (a slave surface that faces away from
// the master, a master placed away from the body), one reduction over the ranks. Not for a run
// stopped by a signal (the same on every rank): its pairs may touch after it stopped.
void Simulation::contact_warnings() {
  if (pairs_.empty() || res_.stop_signal != 0) return;
  std::vector<double> touched(pairs_.size());
  for (size_t k = 0; k < pairs_.size(); ++k) touched[k] = pairs_[k].touched ? 1.0 : 0.0;
  ex_->max(touched.data(), static_cast<int>(touched.size()));
  for (size_t k = 0; k < pairs_.size(); ++k) {
    if (touched[k] != 0.0) continue;
    const std::string path =
        pairs_[k].name.empty() ? "scene.contact" : "scene.contact." + pairs_[k].name;
    warn(
        fmt::format("{0}: no slave node touched the master in this run (check {0}.slave and "
                    "the position of scene.rigid_surfaces.{1})",
                    path, pairs_[k].master));
  }
}

// At the end of a run: friction lookups that left the law's domain, with the domain.
void Simulation::clamp_warnings() {
  // the counts are over all pairs: one line per kind, naming each pair of that kind
  std::string tables, wlf;
  for (const auto& p : pairs_) {
    const std::string path = p.name.empty() ? "scene.contact" : "scene.contact." + p.name;
    const FrictionLaw& law = p.pair->law();
    if (law.model == FrictionLaw::Model::Table)
      tables += fmt::format(
          "{}{}.friction.rate_temperature.file (slip rate {:.3g} ... {:.3g} m/s, "
          "T {:.2f} ... {:.2f} K)",
          tables.empty() ? "" : "; ", path, std::pow(10.0, law.table_log10v.front()),
          std::pow(10.0, law.table_log10v.back()), law.table_T.front(), law.table_T.back());
    if (law.model == FrictionLaw::Model::WlfSavkoor)
      wlf += fmt::format("{}{}.friction.rate_temperature (-C2 = {:.2f} K)", wlf.empty() ? "" : "; ",
                         path, -law.C2);
  }
  if (res_.table_clamps > 0)
    warn(
        fmt::format("{}: {:.0f} contact-node lookups fell outside the table and took its edge "
                    "values",
                    tables, res_.table_clamps));
  if (res_.wlf_clamps > 0)
    warn(
        fmt::format("{}: {:.0f} contact-node evaluations had T - T_ref below -0.99 C2 (within "
                    "1 % of C2 of the WLF pole, or past it) and were clamped to -0.99 C2",
                    wlf, res_.wlf_clamps));
}

RunResult Simulation::check() {
  wall0_ = last_progress_ = std::chrono::steady_clock::now();
  assemble();
  res_.ranks = ex_->size();
  history_columns();
  setup_output_choices();
  scene_warnings();
  return res_;
}

// Everything before the first step: grip.log, the assembly, the output clocks and columns,
// the warnings, the checkpoint of a restart, the output files. Returns the checkpoint's time.
double Simulation::start_run(bool restart) {
  wall0_ = last_progress_ = last_line_ = std::chrono::steady_clock::now();
  res_.ranks = 1;
  {
    // grip.log from the start, so that a run stopped while assembling has one too
    const auto [rank, size] = NodeExchange::rank_and_size(opt_.serial);
    if (opt_.write_files && rank == 0) {
      log_.open(out_dir_, restart && same_directory(opt_.restart_dir, out_dir_));
      log_.line(fmt::format("grip {}: {} on {} rank{}, output in {}", GRIP_VERSION,
                            restart ? "restart from " + opt_.restart_dir : std::string("new run"),
                            size, size > 1 ? "s" : "", out_dir_));
      log_.line("resolved scene:");
      log_.block(Json{{"scene", scene_}}.dump(2));
    }
  }
  assemble();
  const double t_end = scene_.at("time").at("end");
  const Json& out = scene_.at("output");
  h_int_ = out.at("history_interval");
  f_int_ = out.at("field_interval");
  if (h_int_ <= 0) h_int_ = t_end / 1000;
  if (f_int_ <= 0) f_int_ = t_end / 10;
  res_.ranks = ex_->size();
  history_columns();
  setup_output_choices();
  scene_warnings();
  const double t_ckpt = restart ? read_checkpoint() : 0.0;
  if (restart) {
    const double t_end = scene_.at("time").at("end").get<double>();
    if (t_end < t_ckpt * (1 - 1e-12))
      throw InputError(fmt::format(
          "scene.time.end: {:.6g} s is before the time of the checkpoint in {} ({:.6g} s): a "
          "restart continues to a later time.end",
          t_end, opt_.restart_dir, t_ckpt));
    res_.restarted_from = {{"time", t_ckpt}, {"step", ls_.step}, {"directory", opt_.restart_dir}};
    const std::string line = fmt::format("restarted from {} at t = {:.6g} s, step {}",
                                         checkpoint_path(opt_.restart_dir), t_ckpt, ls_.step);
    log_.line(line);
    if (ex_->rank() == 0 && (opt_.progress || opt_.progress_lines)) {
      fmt::print(stdout, "grip: {}\n", line);
      std::fflush(stdout);
    }
  }
  open_outputs(t_ckpt);
  // the global mesh has served (partition, output mesh); its sets and surfaces stay for messages
  mesh_.x0 = {};
  mesh_.hex = {};
  mesh_.element_tags = {};
  return t_ckpt;
}

RunResult Simulation::run() {
  start_run(!opt_.restart_dir.empty());
  const Json& tm = scene_.at("time");
  const double t_end = tm.at("end"), safety = tm.at("dt_safety"), dt_fixed = tm.at("dt");
  const long long max_steps = tm.at("max_steps");
  const double h_int = h_int_, f_int = f_int_;
  const double ckpt_int = scene_.at("output").at("checkpoint_interval");
  const bool ckpt_end = scene_.at("output").at("checkpoint_at_end");
  const int start_step = ls_.step;
  double next_ckpt = ckpt_int > 0 ? ls_.t + ckpt_int : 1e300;
  // SIGTERM / SIGINT: each rank's handler records the signal; the step's maximum over ranks
  // (cmax below) carries it, so all ranks see it after the same step and the next step is the
  // last: a checkpoint at its top (when checkpoints are on), its history row and frame, no
  // update. A run stops at most two steps after the signal reached any one rank.
  int stopping = 0;

  t_steps_.start();
  for (;; ++ls_.step) {
    const bool final = ls_.t >= t_end * (1 - 1e-12);
    const bool stop = stopping != 0 && !final;  // a signal in the last step lets it finish
    bool checkpointed = false;
    // checkpoints at the interval, on a signal and (output.checkpoint_at_end) at the end, so
    // that a finished run can be continued with a later time.end or branched with --restart
    if (ckpt_int > 0 && ls_.step > start_step &&
        (stop || (final && ckpt_end) || (!final && ls_.t >= next_ckpt - 1e-9 * ckpt_int))) {
      write_checkpoint();  // the state at the top of this step: what the loop starts from
      checkpointed = true;
      while (next_ckpt <= ls_.t + 1e-9 * ckpt_int) next_ckpt += ckpt_int;
    }
    const bool hist = final || stop || ls_.t >= ls_.next_hist - 1e-9 * h_int ||
                      (exact_ && exact_->before_due(ls_.t, ls_.dt_prev, ls_.next_hist));
    const bool frame = final || stop || ls_.t >= ls_.next_field - 1e-9 * f_int;
    // forces at t(n)
    compute_forces(hist);
    if (thermal_ && (final || ls_.t >= ls_.next_sync - 1e-9 * thermal_->interval())) thermal_sync();
    // the step dt(n+1/2), and an inverted element of any rank
    double inverted = elem_.inverted >= 0 ? double(lm_.elem_gid[elem_.inverted]) : 1e300;
    const double dt_stable = stable_step(&inverted);
    if (inverted < 1e300) {
      double J = elem_.inverted >= 0 && double(lm_.elem_gid[elem_.inverted]) == inverted
                     ? elem_.inverted_J
                     : 1e300;
      ex_->min(&J, 1);
      fail(watch_.inversion(static_cast<long long>(inverted), J, ls_.step, ls_.t));
    }
    // a collapsing stable step (the first step's dt_initial / safety is its stable step)
    if (dt_fixed <= 0 && ls_.step > 0 &&
        watch_.time_step_collapsed(dt_stable, res_.dt_initial / safety))
      fail(watch_.time_step(dt_stable, res_.dt_initial / safety, step_setter(), ls_.step, ls_.t));
    double dt = dt_fixed > 0 ? dt_fixed : safety * dt_stable;
    if (dt_fixed > 0 && dt_fixed > dt_stable && !ls_.warned_dt) {
      warn(fmt::format("scene.time.dt = {:.4g} s is above the stable step {:.4g} s", dt_fixed,
                       dt_stable));
      ls_.warned_dt = true;
    }
    if (!final) {
      if (ls_.t + dt > t_end || t_end - (ls_.t + dt) < 1e-3 * dt) dt = t_end - ls_.t;
      ls_.dt_min = std::min(ls_.dt_min, dt);
      ls_.dt_max = std::max(ls_.dt_max, dt);
      if (ls_.step == 0) {
        res_.dt_initial = dt;
        double best;
        res_.dt_element = smallest_step_element(&best);  // the element that sets it
      }
    }
    // the last step is a virtual one of the previous size: v(n) and reactions, no update
    StepTimes st;
    st.t = ls_.t;
    st.dt_prev = ls_.dt_prev;
    st.dt_next = final ? ls_.dt_prev : dt;
    st.dt_avg = 0.5 * (st.dt_prev + st.dt_next);
    // the contact state of t(n) into the averaging window, for the step to t(n+1) (none after
    // the last: only the dissipation of the step that ended at it)
    if (contact_ && contact_->has_window())
      for (auto& p : pairs_) p.pair->accumulate(ls_.t, ls_.dt_prev, final ? 0.0 : st.dt_next);
    // velocities v(n+1/2)
    t_update_.start();
    PowerPair external, viscous;
    double check = 0;
    update_velocities(st, external, viscous, check);
    t_update_.stop();
    // energies at t(n): the road's prescribed motion does work at the rate road_power; normal
    // contact damping is viscous; slip dissipation of the last step is added as it happened
    const double road = contact_ ? ctot_.road_power : 0.0;
    const double cdamp = contact_ ? ctot_.damping_power : 0.0;
    double sums[15] = {external.prev + road,
                       external.next + road,
                       viscous.prev + elem_.viscous_power + cdamp,
                       viscous.next + elem_.viscous_power + cdamp,
                       check,
                       0.0};
    if (contact_) {
      sums[5] = ctot_.frictional_power * st.dt_prev;
      sums[6] = ctot_.normal_force;
      sums[7] = ctot_.friction_force[0];
      sums[8] = ctot_.friction_force[1];
      sums[9] = ctot_.friction_force[2];
      sums[10] = ctot_.contact_area;
      sums[11] = ctot_.contact_energy;
      sums[12] = ctot_.wlf_clamped;
      sums[13] = ctot_.table_clamped;
    }
    sums[14] = elem_.viscoelastic_dissipation;
    // the third entry: the stop signal of this rank (see `stopping`), at no extra message
    double cmax[3] = {contact_ ? ctot_.max_pressure : 0.0, contact_ ? ctot_.max_penetration : 0.0,
                      double(stop_signal())};
    ex_->sum_and_max(sums, 15, cmax, 3);  // one reduction for both
    if (contact_) {
      res_.wlf_clamps += sums[12];
      res_.table_clamps += sums[13];
      check_contact(cmax, sums[12], sums[13]);
    }
    if (!std::isfinite(sums[4])) fail(watch_.velocity(sums[4], ls_.step, ls_.t, st.dt_next));
    const EnergyLedger::AtStep w = ledger_.advance(st.dt_prev, st.dt_next, sums[0], sums[1],
                                                   sums[2], sums[3], sums[5], sums[14]);
    // output when due
    if (hist) record_history(st, w, sums, cmax, final || stop);
    if (frame) {
      t_output_.start();
      if (opt_.write_files)
        write_frame(
            fields_.get(), ls_.t,
            {*block_, nf_, lm_, *ex_, contact_pointers(), thermal_ ? T_node_.data() : nullptr, T0_,
             &field_selection_, thermal_ != nullptr});
      t_output_.stop();
      while (ls_.next_field <= ls_.t + 1e-9 * f_int) ls_.next_field += f_int;
    }
    progress(final || stop, t_end, st.dt_next);
    if (final) break;
    if (stop) {
      res_.stop_signal = stopping;
      res_.stop_message = fmt::format(
          "{}: stopped at t = {:.6g} s of {:.6g} s (step {}); {}", signal_name(stopping), ls_.t,
          t_end, ls_.step,
          checkpointed ? "checkpoint " + checkpoint_path(out_dir_) + " (--restart " + out_dir_ + ")"
                       : std::string("no checkpoint (scene.output.checkpoint_interval = 0)"));
      break;
    }
    if (cmax[2] > 0) stopping = static_cast<int>(cmax[2]);
    if (max_steps > 0 && ls_.step >= max_steps)  // max_steps steps done, the next not begun
      fail(fmt::format("scene.time.max_steps = {} reached at t = {:.6g} s of {:.6g} s", max_steps,
                       ls_.t, t_end));
    // positions u(n+1)
    advance_positions(dt);
  }
  t_steps_.stop();
  contact_warnings();
  clamp_warnings();
  finish_result();
  rank_timers();
  res_.dt_min = ls_.dt_min;
  res_.dt_max = ls_.dt_max;
  return res_;
}

void Simulation::finish_result() {
  res_.steps = ls_.step;
  res_.added_mass = added_mass_;
  res_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  res_.timers = {{"elements_s", t_elements_.totalElapsedTime()},
                 {"exchange_s", t_exchange_.totalElapsedTime()},
                 {"update_s", t_update_.totalElapsedTime()},
                 {"output_s", t_output_.totalElapsedTime()},
                 {"contact_s", t_contact_.totalElapsedTime()},
                 {"steps_s", t_steps_.totalElapsedTime()}};
  if (contact_) {
    double area_s = 0;
    for (const auto& p : pairs_) area_s += p.pair->area_seconds();
    res_.timers["contact_areas_s"] = area_s;  // inside contact_s
  }
  if (thermal_) {
    res_.timers["thermal_s"] = t_thermal_.totalElapsedTime();
    res_.thermal = thermal_->stats();
  }
}

// Every rank's timers (summary.json "rank_timers", on more than one rank): where the ranks
// wait for each other. One sum over a rank-by-timer table; every rank reaches it after the loop.
void Simulation::rank_timers() {
  const int n = ex_->size();
  if (n < 2) return;
  std::vector<std::string> names;
  for (const auto& [k, v] : res_.timers.items()) names.push_back(k);
  const int nt = static_cast<int>(names.size());
  std::vector<double> table(static_cast<size_t>(nt) * n, 0.0);
  for (int k = 0; k < nt; ++k) table[size_t(k) * n + ex_->rank()] = res_.timers[names[k]];
  ex_->sum(table.data(), nt * n);
  for (int k = 0; k < nt; ++k)
    res_.rank_timers[names[k]] =
        std::vector<double>(table.begin() + k * n, table.begin() + (k + 1) * n);
}

namespace {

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
  if (!r.restarted_from.is_null()) s["restarted_from"] = r.restarted_from;
  if (r.stop_signal) s["signal"] = signal_name(r.stop_signal);
  s["max_energy_error"] = r.max_energy_error;
  s["added_mass_kg"] = r.added_mass;
  s["timers"] = r.timers;
  if (!r.rank_timers.empty()) s["rank_timers"] = r.rank_timers;
  if (!r.thermal.empty()) s["thermal"] = r.thermal;
  // the run's own error indicators, beside its run time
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
  s["warnings"] = r.warnings;
  s["clamped_lookups"] = {{"wlf", r.wlf_clamps}, {"table", r.table_clamps}};
  if (!r.probes.empty()) s["probes"] = r.probes;
  s["scene"] = scene;
  return s;
}

}  // namespace

RunResult check_scene(const Json& resolved_in, const RunOptions& options) {
  RunOptions o = options;
  o.write_files = false;
  Simulation sim(anchor_paths(resolved_in, options.scene_dir), o);
  return sim.check();
}

RunResult run_scene(const Json& resolved_in, const RunOptions& options) {
  // summary.json stores the scene with its file paths absolute: a scene any directory can run
  const Json resolved = anchor_paths(resolved_in, options.scene_dir);
  Simulation sim(resolved, options);
  auto summary = [&](const std::string& status, const std::string& message) {
    if (!options.write_files || !sim.is_root()) return;
    Json s = summary_of(sim.result(), resolved, status);
    if (!message.empty()) s["message"] = message;
    write_summary(sim.output_dir(), s);
    sim.close_log(status, message);
  };
  try {
    RunResult r = sim.run();
    if (r.stop_signal)
      summary("interrupted", r.stop_message);
    else
      summary("ok", "");
    return r;
  } catch (const InputError& e) {
    summary("input_error", e.what());
    throw;
  } catch (const NumericalFailure& e) {
    summary("numerical_failure", e.what());
    throw;
  } catch (const std::exception& e) {
    // the caller writes the summary (status error); the log gets its closing line here
    if (options.write_files && sim.is_root()) sim.close_log("error", e.what());
    throw;
  }
}

}  // namespace grip
