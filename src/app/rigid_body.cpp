// Rigid bodies with a spin and the initial velocity of a rigid motion; theory: docs/theory.md,
// "Rigid bodies with a spin".
#include "app/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include "app/constraints.hpp"
#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

namespace {

const char* kXYZ[3] = {"x", "y", "z"};

void cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

double dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// the unit vector of j, or InputError naming path
void unit_vector(const Json& j, const std::string& path, double out[3]) {
  for (int d = 0; d < 3; ++d) out[d] = j.at(d).get<double>();
  const double n = std::sqrt(dot(out, out));
  if (!(n > 0))
    throw InputError(fmt::format("{}: must be a non-zero vector (got [0, 0, 0])", path));
  for (int d = 0; d < 3; ++d) out[d] /= n;
}

}  // namespace

RigidBody::RigidBody(Spec spec, const double* x0) : s_(std::move(spec)), x0_(x0) {
  name_ = s_.name;
}

void RigidBody::setup(const NodalFields& nf, NodeExchange& ex) {
  // mass, centre of mass, momentum of the nodes
  double sums[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int i : s_.nodes) {
    const double m = nf.mass[i];
    sums[0] += m;
    for (int d = 0; d < 3; ++d) {
      sums[1 + d] += m * x0_[3 * i + d];
      sums[4 + d] += m * nf.v[3 * i + d];
    }
  }
  ex.sum(sums, 7);
  const double M = sums[0];
  if (!(M > 0))
    throw InputError(
        fmt::format("scene.rigid_bodies.{}.nodes: the body's nodes have no mass", name_));
  mass_ = M + s_.added_mass;
  double cm[3];
  for (int d = 0; d < 3; ++d) cm[d] = sums[1 + d] / M;
  std::copy(s_.has_center ? s_.center : cm, (s_.has_center ? s_.center : cm) + 3, c0_);
  r0_.resize(3 * s_.nodes.size());
  // inertia about the axis, the spin's share of the nodes' momentum, the body's extent
  double rot[3] = {0, 0, 0};
  for (size_t k = 0; k < s_.nodes.size(); ++k) {
    const int i = s_.nodes[k];
    double* r = &r0_[3 * k];
    for (int d = 0; d < 3; ++d) r[d] = x0_[3 * i + d] - c0_[d];
    double t[3];
    cross(s_.axis, r, t);  // the velocity of a unit spin
    rot[0] += nf.mass[i] * dot(t, t);
    rot[1] += nf.mass[i] * dot(t, &nf.v[3 * i]);
    rot[2] = std::max(rot[2], std::sqrt(dot(r, r)));
  }
  ex.sum(rot, 2);
  ex.max(&rot[2], 1);
  inertia_ = rot[0] + s_.inertia;
  const bool free_translation = !s_.fixed[0] || !s_.fixed[1] || !s_.fixed[2];
  if (s_.has_center && free_translation) {
    double off[3] = {c0_[0] - cm[0], c0_[1] - cm[1], c0_[2] - cm[2]};
    cross(s_.axis, off, off);  // only the offset across the axis matters
    if (std::sqrt(dot(off, off)) > 1e-9 * std::max(rot[2], 1e-300))
      throw InputError(fmt::format(
          "scene.rigid_bodies.{}.center: a body with free translations turns about its "
          "nodes' centre of mass ({:.6g}, {:.6g}, {:.6g}); fix its translations or leave "
          "center out",
          name_, cm[0], cm[1], cm[2]));
  }
  if (s_.free_spin && !(inertia_ > 0))
    throw InputError(fmt::format(
        "scene.rigid_bodies.{}.spin.inertia: a free spin needs inertia > 0 (the nodes lie on "
        "the axis)",
        name_));
  // the state at t(-1/2): the nodes' initial velocity, projected
  for (int d = 0; d < 3; ++d) V_[d] = s_.fixed[d] ? 0.0 : sums[4 + d] / M;
  w_ = s_.free_spin ? (rot[0] > 0 ? rot[1] / rot[0] : 0.0)
                    : s_.angular_velocity * s_.spin_amplitude(0.0);
}

void RigidBody::place(int k, const double uc[3], double c, double s, double x[3]) const {
  const double* r = &r0_[3 * k];
  const double* a = s_.axis;
  const double ar = dot(a, r);
  double t[3];
  cross(a, r, t);
  for (int d = 0; d < 3; ++d) x[d] = c0_[d] + uc[d] + r[d] * c + t[d] * s + a[d] * ar * (1 - c);
}

void RigidBody::impose(const StepTimes& st, NodalFields& nf, NodeExchange& ex, bool root,
                       PowerPair& power) {
  const double* a = s_.axis;
  // the nodes' force and its moment about the centre at t(n)
  double c[3];
  for (int d = 0; d < 3; ++d) c[d] = c0_[d] + uc_[d];
  double FM[6] = {0, 0, 0, 0, 0, 0};
  for (int i : s_.nodes) {
    const double* f = &nf.f[3 * i];
    double r[3], m[3];
    for (int d = 0; d < 3; ++d) r[d] = x0_[3 * i + d] + nf.u[3 * i + d] - c[d];
    cross(r, f, m);
    for (int d = 0; d < 3; ++d) FM[d] += f[d], FM[3 + d] += m[d];
  }
  ex.sum(FM, 6);
  // the body's velocity and spin at t(n+1/2)
  const double amp = s_.amplitude(st.t);
  for (int d = 0; d < 3; ++d) {
    V_prev_[d] = V_[d];
    // a damper -c V on the free translations, centred in time (c dt / 2m from both ends)
    const double h = 0.5 * st.dt_avg * s_.damping / mass_;
    V_[d] = s_.fixed[d]
                ? 0.0
                : (V_[d] * (1 - h) + st.dt_avg * (FM[d] + amp * s_.force[d]) / mass_) / (1 + h);
  }
  w_prev_ = w_;
  if (s_.free_spin)
    w_ += st.dt_avg * (dot(a, &FM[3]) + s_.torque * s_.spin_amplitude(st.t)) / inertia_;
  else
    w_ = s_.angular_velocity * s_.spin_amplitude(st.t + 0.5 * st.dt_next);
  // every node to its place at t(n+1); the reaction that takes it there
  double uc1[3];
  for (int d = 0; d < 3; ++d) uc1[d] = uc_[d] + st.dt_next * V_[d];
  const double theta1 = theta_ + st.dt_next * w_;
  const double cos1 = std::cos(theta1), sin1 = std::sin(theta1);
  std::fill(reaction_, reaction_ + 3, 0.0);
  std::fill(moment_, moment_ + 3, 0.0);
  for (size_t k = 0; k < s_.nodes.size(); ++k) {
    const int i = s_.nodes[k];
    double x1[3], r[3], g[3], m[3];
    place(static_cast<int>(k), uc1, cos1, sin1, x1);
    for (int d = 0; d < 3; ++d) {
      const double x = x0_[3 * i + d] + nf.u[3 * i + d];
      r[d] = x - c[d];
      double& vi = nf.v[3 * i + d];
      vi = (x1[d] - x) / st.dt_next;
      const double vp = nf.v_prev[3 * i + d];
      g[d] =
          st.dt_avg > 0 ? nf.mass[i] * (vi - vp) / st.dt_avg - nf.f[3 * i + d] : -nf.f[3 * i + d];
      power.prev += g[d] * vp;
      power.next += g[d] * vi;
      reaction_[d] += g[d];
    }
    cross(r, g, m);
    for (int d = 0; d < 3; ++d) moment_[d] += m[d];
  }
  // the added mass and inertia, which no node carries (known on every rank: counted once)
  for (int d = 0; d < 3; ++d)
    added_reaction_[d] = st.dt_avg > 0 ? s_.added_mass * (V_[d] - V_prev_[d]) / st.dt_avg : 0.0;
  added_moment_ = st.dt_avg > 0 ? s_.inertia * (w_ - w_prev_) / st.dt_avg : 0.0;
  if (root) {
    power.prev += dot(added_reaction_, V_prev_) + added_moment_ * w_prev_;
    power.next += dot(added_reaction_, V_) + added_moment_ * w_;
  }
}

void RigidBody::advance(double dt) {
  for (int d = 0; d < 3; ++d) uc_[d] += dt * V_[d];
  theta_ += dt * w_;
}

void RigidBody::columns(std::vector<std::string>& names) const {
  for (int d = 0; d < 3; ++d) names.push_back(fmt::format("reaction_{}_{}", name_, kXYZ[d]));
  for (int d = 0; d < 3; ++d) names.push_back(fmt::format("moment_{}_{}", name_, kXYZ[d]));
  for (int d = 0; d < 3; ++d) names.push_back(fmt::format("displacement_{}_{}", name_, kXYZ[d]));
  names.push_back(fmt::format("spin_rate_{}", name_));
  names.push_back(fmt::format("spin_angle_{}", name_));
}

void RigidBody::values(NodeExchange& ex, std::vector<double>& row) const {
  double RM[6] = {reaction_[0], reaction_[1], reaction_[2], moment_[0], moment_[1], moment_[2]};
  ex.sum(RM, 6);
  for (int d = 0; d < 3; ++d) RM[d] += added_reaction_[d], RM[3 + d] += added_moment_ * s_.axis[d];
  row.insert(row.end(), RM, RM + 6);
  row.insert(row.end(), uc_, uc_ + 3);
  row.push_back(0.5 * (w_prev_ + w_));
  row.push_back(theta_);
}

void RigidBody::add_kinetic_energy(double w_prev, double& KE) const {
  for (int d = 0; d < 3; ++d) {
    const double vn = V_prev_[d] + w_prev * (V_[d] - V_prev_[d]);
    KE += 0.5 * s_.added_mass * vn * vn;
  }
  const double wn = w_prev_ + w_prev * (w_ - w_prev_);
  KE += 0.5 * s_.inertia * wn * wn;
}

void RigidBody::save(std::vector<double>& buf) const {
  for (const double* a : {uc_, V_, V_prev_, added_reaction_}) buf.insert(buf.end(), a, a + 3);
  buf.insert(buf.end(), {theta_, w_, w_prev_, added_moment_});
}

void RigidBody::load(const std::vector<double>& buf, size_t& pos) {
  if (pos + 16 > buf.size()) throw std::runtime_error("checkpoint: rigid body state truncated");
  for (double* a : {uc_, V_, V_prev_, added_reaction_}) {
    std::copy(buf.begin() + pos, buf.begin() + pos + 3, a);
    pos += 3;
  }
  theta_ = buf[pos], w_ = buf[pos + 1], w_prev_ = buf[pos + 2], added_moment_ = buf[pos + 3];
  pos += 4;
}

std::vector<std::unique_ptr<Constraint>> build_rigid_bodies(const Json& bodies, const Mesh& mesh,
                                                            const LocalMesh& lm) {
  std::vector<std::unique_ptr<Constraint>> out;
  // a body's nodes are its own: check_node_overlaps refuses a node another entry holds
  for (const auto& [name, b] : bodies.items()) {
    const std::string path = "scene.rigid_bodies." + name;
    RigidBody::Spec s;
    s.name = name;
    for (int i : node_set(mesh, lm, b.at("nodes"), path + ".nodes"))
      if (i < lm.num_owned) s.nodes.push_back(i);
    unit_vector(b.at("axis"), path + ".axis", s.axis);
    if (b.contains("center")) {
      s.has_center = true;
      for (int d = 0; d < 3; ++d) s.center[d] = b.at("center").at(d).get<double>();
    }
    for (int d = 0; d < 3; ++d) s.force[d] = b.at("force").at(d).get<double>();
    for (const auto& comp : b.at("fixed")) {
      const std::string c = comp;
      s.fixed[c == "x" ? 0 : c == "y" ? 1 : 2] = true;
    }
    s.added_mass = b.at("mass");
    s.damping = b.at("damping");
    s.amplitude = amplitude_from(b.at("amplitude"), path + ".amplitude");
    const Json& sp = b.at("spin");
    s.free_spin = sp.at("type") == "free";
    s.angular_velocity = sp.at("angular_velocity");
    s.inertia = sp.at("inertia");
    s.torque = sp.at("torque");
    s.spin_amplitude = amplitude_from(sp.at("amplitude"), path + ".spin.amplitude");
    out.push_back(std::make_unique<RigidBody>(std::move(s), lm.x0.data()));
  }
  return out;
}

std::vector<std::string> spin_start_warnings(const Json& bodies, const Json& iv) {
  std::vector<std::string> out;
  for (const auto& [name, b] : bodies.items()) {
    const Json& sp = b.at("spin");
    if (sp.at("type") != "prescribed") continue;
    const std::string path = "scene.rigid_bodies." + name + ".spin";
    const double w_p = sp.at("angular_velocity").get<double>() *
                       amplitude_from(sp.at("amplitude"), path + ".amplitude")(0.0);
    double w_i = 0;
    if (iv.at("type") != "none") {
      double a[3], ab[3];
      unit_vector(iv.at("axis"), "scene.initial_velocity.axis", a);
      unit_vector(b.at("axis"), "scene.rigid_bodies." + name + ".axis", ab);
      w_i = iv.at("angular_velocity").get<double>() * dot(a, ab);
    }
    const double scale = std::max(std::abs(w_p), std::abs(w_i));
    if (scale > 0 && std::abs(w_p - w_i) > 0.01 * scale)
      out.push_back(fmt::format(
          "{}: the prescribed spin at t = 0 is {:.6g} rad/s (angular_velocity times the "
          "amplitude at 0) but scene.initial_velocity turns the body's nodes at {:.6g} rad/s "
          "about its axis: the spin jumps in the first step",
          path, w_p, w_i));
  }
  return out;
}

void apply_initial_velocity(const Json& iv, const LocalMesh& lm, double* v,
                            const std::array<double, 3>& default_point) {
  if (iv.at("type") == "none") return;
  double a[3], p[3], V[3];
  unit_vector(iv.at("axis"), "scene.initial_velocity.axis", a);
  for (int d = 0; d < 3; ++d) {
    p[d] = iv.contains("point") ? iv.at("point").at(d).get<double>() : default_point[d];
    V[d] = iv.at("velocity").at(d).get<double>();
  }
  const double w = iv.at("angular_velocity");
  for (int i = 0; i < lm.num_local(); ++i) {
    double r[3], t[3];
    for (int d = 0; d < 3; ++d) r[d] = lm.x0[3 * i + d] - p[d];
    cross(a, r, t);
    for (int d = 0; d < 3; ++d) v[3 * i + d] = V[d] + w * t[d];
  }
}

}  // namespace grip
