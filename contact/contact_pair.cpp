// Node-to-rigid-surface penalty contact with elastic-stick Coulomb friction (Wriggers,
// Computational Contact Mechanics, 2nd ed., sections 5.2 and 10.4) and the nodal contact areas
// `nodal` (Abaqus' VFRIC area, PCAM paper Figure 2b) and `pcam` (PCAM paper Figure 2c).
#include "contact/contact_pair.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

namespace grip {

namespace {

// Vector area of a quad from its diagonals (exact for a planar quad; for a warped one it is
// the area vector of the bilinear surface).
inline void quad_area(const double* x, const double* u, const std::array<int, 4>& q,
                      const std::vector<int>& node, double* a) {
  auto X = [&](int s, int k) { return x[3 * node[q[s]] + k] + u[3 * node[q[s]] + k]; };
  double d1[3], d2[3];
  for (int k = 0; k < 3; ++k) {
    d1[k] = X(2, k) - X(0, k);
    d2[k] = X(3, k) - X(1, k);
  }
  a[0] = 0.5 * (d1[1] * d2[2] - d1[2] * d2[1]);
  a[1] = 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]);
  a[2] = 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]);
}

}  // namespace

ContactPair::ContactPair(std::vector<std::array<int, 4>> faces, std::vector<double> face_stiffness,
                         const double* x0, const double* mass, int num_local, int num_owned,
                         RigidSurface master, ContactParams params, const Assemble& assemble)
    : num_local_(num_local), num_owned_(num_owned), master_(master), prm_(std::move(params)) {
  // slave nodes: the distinct nodes of the faces, in local order
  std::vector<int> index(num_local, -1);
  for (const auto& f : faces)
    for (int a : f) index[a] = 0;
  for (int i = 0; i < num_local; ++i)
    if (index[i] == 0) {
      index[i] = static_cast<int>(node_.size());
      node_.push_back(i);
    }
  faces_.reserve(faces.size());
  for (const auto& f : faces)
    faces_.push_back({index[f[0]], index[f[1]], index[f[2]], index[f[3]]});
  const int ns = num_slave();
  // penalty stiffness, reference area and characteristic length, as shares of the faces,
  // assembled over ranks: k_s = penalty_scale sum_f M A_f^2 / V_e / 4
  scratch_.assign(4 * size_t(num_local), 0.0);  // up to 4 area components per node (areas())
  const std::vector<double> zero(3 * size_t(num_local), 0.0);
  for (size_t f = 0; f < faces_.size(); ++f) {
    double a[3];
    quad_area(x0, zero.data(), faces_[f], node_, a);
    const double A = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int s : faces_[f]) {
      double* p = &scratch_[3 * size_t(node_[s])];
      p[0] += prm_.penalty_scale * face_stiffness[f] / 4;
      p[1] += A / 4;
      p[2] += std::sqrt(A) / 4;  // sum of sqrt(A)/4 over faces, divided by the count below
    }
  }
  std::vector<double> count(num_local, 0.0);
  for (const auto& q : faces_)
    for (int s : q) count[node_[s]] += 1.0;
  assemble(scratch_.data(), 3);
  assemble(count.data(), 1);
  k_.resize(ns);
  m_.resize(ns);
  gamma_.resize(ns);
  len_.resize(ns);
  A0_.resize(ns);
  for (int s = 0; s < ns; ++s) {
    const int i = node_[s];
    k_[s] = scratch_[3 * i];
    A0_[s] = scratch_[3 * i + 1];
    // Abaqus: elastic slip = 0.5% of the characteristic face length (mean sqrt(A) of its faces)
    len_[s] = 4.0 * scratch_[3 * i + 2] / std::max(count[i], 1.0);
    gamma_[s] = prm_.elastic_slip * len_[s];
    m_[s] = mass[i];
  }
  se_.assign(3 * size_t(ns), 0.0);
  ft_.assign(3 * size_t(ns), 0.0);
  stick_.assign(ns, 0.0);
  energy_.assign(ns, 0.0);
  gap_.assign(ns, 0.0);
  nm_.assign(3 * size_t(ns), 0.0);
  vm_.assign(3 * size_t(ns), 0.0);
  N_.assign(ns, 0.0);
  A_pcam_.assign(ns, 0.0);
  A_nodal_.assign(ns, 0.0);
  A_rf_.assign(ns, 0.0);
  share_.assign(ns, 0.0);
  rf_energy_.assign(ns, 0.0);
  energy_per_area_.assign(ns, 0.0);
  p_pcam_.assign(ns, 0.0);
  p_nodal_.assign(ns, 0.0);
  mu_.assign(ns, 0.0);
  slip_rate_.assign(ns, 0.0);
  status_.assign(ns, 0);
  in_contact_.assign(ns, 0);
}

double ContactPair::stable_step(double dt_e) const {
  const double xi = std::max(prm_.damping, prm_.stick_damping);
  const double red = std::sqrt(1 + xi * xi) - xi;
  double dt = dt_e;
  for (int s = 0; s < num_slave(); ++s) {
    if (!owned(s) || k_[s] <= 0 || m_[s] <= 0) continue;
    const double dtc = 2.0 * std::sqrt(m_[s] / k_[s]) * red;
    dt = std::min(dt, 1.0 / std::sqrt(1.0 / (dt_e * dt_e) + 1.0 / (dtc * dtc)));
  }
  return dt;
}

// nodal: A_s = sum_f |a_f| / 4 over all slave faces at s;
// road-facing: A_s = sum_f r_f max(0, -a_f . n_m(s)) / 4, the faces that look at the master
//        projected on it; r_f = 1 for a face whose outward normal is within 45 degrees of
//        -n_m, 0 beyond 60 degrees (smooth between), so that a side face tilted by bulging
//        does not count (output only: the frictional energy density);
// pcam:  A_s = sum_f w(phi_f) |a_f . n_m(s)| / 4 with w = exp(alpha (phi - 1)) (PCAM paper
//        eq. 3), n_m(s) the master normal at s's contact point and phi_f the mean contact
//        share of f's nodes. The paper counts a node as in contact or not (phi in
//        {0, 1/4, .., 1}); here the share c falls smoothly from 1 at g <= 0 to 0 at
//        g = pcam_gap x face length, so that the area is a continuous function of the
//        positions (docs/theory.md).
void ContactPair::areas(const double* x0, const double* u, bool pcam, const Assemble& assemble) {
  const bool geo = pcam && prm_.pcam_penetrated_floor;
  const int nc = pcam ? (geo ? 4 : 3) : 2;
  std::fill(scratch_.begin(), scratch_.begin() + size_t(nc) * num_local_, 0.0);
  for (const auto& q : faces_) {
    double a[3];
    quad_area(x0, u, q, node_, a);
    const double An = 0.25 * std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double w =
        pcam ? std::exp(prm_.pcam_alpha *
                        (0.25 * (share_[q[0]] + share_[q[1]] + share_[q[2]] + share_[q[3]]) - 1.0))
             : 0.0;
    for (int k = 0; k < 4; ++k) {
      const int s = q[k];
      const double* n = &nm_[3 * size_t(s)];
      const double an = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
      const double Ap = 0.25 * std::abs(an);
      // cos of the angle between the outward normal and -n_m, ramped from cos 60 to cos 45
      const double c = An > 0 ? -0.25 * an / An : 0.0;
      const double r = std::clamp((c - 0.5) / (0.7071067811865476 - 0.5), 0.0, 1.0);
      double* o = &scratch_[size_t(nc) * node_[s]];
      o[0] += An;
      o[1] += r * r * (3.0 - 2.0 * r) * Ap;
      if (pcam) o[2] += w * Ap;
      if (geo && gap_[s] < 0.0) {
        // penetrated part of s's quarter face: along each face edge from s the gap is linear,
        // below the road up to t = g_s / (g_s - g_nb) of the edge (1 if the neighbour is in
        // too); the quarter spans half of each edge: fraction min(1, 2 t_a) min(1, 2 t_b)
        const double gs = gap_[s];
        const auto reach = [gs](double gn) {
          return gn <= 0.0 ? 1.0 : std::min(1.0, 2.0 * gs / (gs - gn));
        };
        o[3] += reach(gap_[q[(k + 1) % 4]]) * reach(gap_[q[(k + 3) % 4]]) * Ap;
      }
    }
  }
  assemble(scratch_.data(), nc);
  for (int s = 0; s < num_slave(); ++s) {
    const double* o = &scratch_[size_t(nc) * node_[s]];
    A_nodal_[s] = o[0];
    A_rf_[s] = o[1];
    // A_min: a small fraction of the nodal area, so that p stays finite
    if (pcam) A_pcam_[s] = std::max(geo ? std::max(o[2], o[3]) : o[2], prm_.area_floor * o[0]);
  }
}

void ContactPair::compute_other_area(const double* x0, const double* u, const Assemble& assemble) {
  // the pcam pass also gives the nodal area: one pass serves both kinds of scene
  if (!prm_.pcam) areas(x0, u, true, assemble);
  for (int s = 0; s < num_slave(); ++s) {
    p_pcam_[s] = A_pcam_[s] > 0 ? N_[s] / A_pcam_[s] : 0.0;
    p_nodal_[s] = A_nodal_[s] > 0 ? N_[s] / A_nodal_[s] : 0.0;
  }
}

ContactTotals ContactPair::apply(const double* x0, const double* u, const double* v, double dt_prev,
                                 double t, const double* T_node, double* f,
                                 const Assemble& assemble) {
  ContactTotals tot;
  const int ns = num_slave();
  const RigidSurface::Motion motion = master_.at(t);
  // 1. gaps, master normals and velocities of every local slave node (ghosts too: the faces
  //    of this rank need the contact status of all their nodes)
  for (int s = 0; s < ns; ++s) {
    const int i = node_[s];
    const double x[3] = {x0[3 * i] + u[3 * i], x0[3 * i + 1] + u[3 * i + 1],
                         x0[3 * i + 2] + u[3 * i + 2]};
    double g = 1.0;
    const bool ok = master_.project(x, motion, g, &nm_[3 * size_t(s)], &vm_[3 * size_t(s)]);
    gap_[s] = ok ? g : 1.0;
    in_contact_[s] = ok && g < 0.0;
    // contact share: 1 - 3 r^2 + 2 r^3 with r = g / (pcam_gap len), clamped to [0, 1]
    const double r = ok ? std::clamp(g / (prm_.pcam_gap * len_[s]), 0.0, 1.0) : 1.0;
    share_[s] = 1.0 - r * r * (3.0 - 2.0 * r);
  }
  // 2. the area that feeds mu; the nodal area is also the floor of the pcam area
  const auto a0 = std::chrono::steady_clock::now();
  areas(x0, u, prm_.pcam, assemble);
  area_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - a0).count();
  const std::vector<double>& A = prm_.pcam ? A_pcam_ : A_nodal_;
  std::vector<double>& p = prm_.pcam ? p_pcam_ : p_nodal_;
  // 3. forces on owned nodes
  for (int s = 0; s < ns; ++s) {
    const int i = node_[s];
    double* se = &se_[3 * size_t(s)];
    if (!owned(s)) continue;
    if (!in_contact_[s]) {
      // A spring that lets go releases its elastic-stick energy: counted as dissipated at the
      // node. The account can be negative (the spring stiffened with N while it stuck: work
      // that no tangential force did); a negative one is not dissipation, so it stays with the
      // node in the contact energy and is set off against what the node's next release frees:
      // the node's frictional energy never decreases.
      if (stick_[s] > 0.0) {
        energy_[s] += stick_[s];
        rf_energy_[s] += stick_[s] * A_rf_[s];
        if (A[s] > 0) energy_per_area_[s] += stick_[s] / A[s];
        if (dt_prev > 0) tot.frictional_power += stick_[s] / dt_prev;
        stick_[s] = 0.0;
      }
      tot.contact_energy += stick_[s];
      ft_[3 * size_t(s)] = ft_[3 * size_t(s) + 1] = ft_[3 * size_t(s) + 2] = 0.0;
      N_[s] = 0;
      mu_[s] = 0;
      slip_rate_[s] = 0;
      p_pcam_[s] = p_nodal_[s] = 0;
      status_[s] = 0;
      se[0] = se[1] = se[2] = 0;
      continue;
    }
    const double* n = &nm_[3 * size_t(s)];
    const double* vm = &vm_[3 * size_t(s)];
    const double vr[3] = {v[3 * i] - vm[0], v[3 * i + 1] - vm[1], v[3 * i + 2] - vm[2]};
    const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
    const double c = prm_.damping * 2.0 * std::sqrt(k_[s] * m_[s]);
    const double Nel = -k_[s] * gap_[s];
    const double N = std::max(0.0, Nel - c * vn);
    if (N > 0 && c > 0) tot.damping_power += (N - Nel) * -vn;  // = c vn^2 when not clipped
    N_[s] = N;
    const double As = A[s];
    p[s] = As > 0 ? N / As : 0.0;
    // tangential slip increment of the last step, and the elastic slip rotated into the current
    // tangent plane (length kept)
    double ds[3];
    for (int k = 0; k < 3; ++k) ds[k] = dt_prev * (vr[k] - vn * n[k]);
    const double se_len = std::sqrt(se[0] * se[0] + se[1] * se[1] + se[2] * se[2]);
    const double sen = se[0] * n[0] + se[1] * n[1] + se[2] * n[2];
    for (int k = 0; k < 3; ++k) se[k] -= sen * n[k];
    const double se_len2 = std::sqrt(se[0] * se[0] + se[1] * se[1] + se[2] * se[2]);
    if (se_len2 > 0)
      for (int k = 0; k < 3; ++k) se[k] *= se_len / se_len2;
    const double dslen = std::sqrt(ds[0] * ds[0] + ds[1] * ds[1] + ds[2] * ds[2]);
    const double rate = dt_prev > 0 ? dslen / dt_prev : 0.0;
    slip_rate_[s] = rate;
    bool clamped = false;
    const double mu = prm_.law.mu(p[s], rate, T_node ? T_node[i] : prm_.law.T_ref, &clamped);
    if (clamped)
      (prm_.law.model == FrictionLaw::Model::Table ? tot.table_clamped : tot.wlf_clamped) += 1;
    mu_[s] = mu;
    // return mapping on the elastic slip: |s_e| <= gamma, T = mu N s_e / gamma
    double trial[3] = {se[0] + ds[0], se[1] + ds[1], se[2] + ds[2]};
    const double tl = std::sqrt(trial[0] * trial[0] + trial[1] * trial[1] + trial[2] * trial[2]);
    // the stick spring mu N / gam is kept below the normal penalty k_s (the elastic slip at the
    // bound grows past gamma where mu times the penetration exceeds it), so that the stable
    // step of the normal penalty covers it
    const double gam = k_[s] > 0 ? std::max(gamma_[s], mu * N / k_[s]) : gamma_[s];
    double slip = 0;
    if (tl > gam) {
      for (int k = 0; k < 3; ++k) trial[k] *= gam / tl;
      slip = tl - gam;
      status_[s] = 2;
    } else {
      status_[s] = 1;
    }
    // the elastic slip's rate (the stick spring's own motion: zero while sliding at the cap)
    double se_rate[3];
    for (int k = 0; k < 3; ++k) {
      se_rate[k] = dt_prev > 0 ? (trial[k] - se[k]) / dt_prev : 0.0;
      se[k] = trial[k];
    }
    const double kt = mu * N / gam;
    // stick damping (Abaqus/Explicit's tangential contact damping on the elastic slip rate):
    // c_t = 2 xi_t sqrt(k_t m), the total tangential force kept within mu N
    const double ct = prm_.stick_damping > 0 ? 2.0 * prm_.stick_damping * std::sqrt(kt * m_[s]) : 0;
    double fel[3], ftot[3];
    for (int k = 0; k < 3; ++k) {
      fel[k] = -kt * se[k];
      ftot[k] = fel[k] - ct * se_rate[k];
    }
    if (ct > 0) {
      const double fl = std::sqrt(ftot[0] * ftot[0] + ftot[1] * ftot[1] + ftot[2] * ftot[2]);
      if (fl > mu * N)
        for (int k = 0; k < 3; ++k) ftot[k] *= mu * N / fl;
      for (int k = 0; k < 3; ++k) tot.damping_power -= (ftot[k] - fel[k]) * se_rate[k];
    }
    double fc[3], work = 0;
    double* fto = &ft_[3 * size_t(s)];
    for (int k = 0; k < 3; ++k) {
      // work of the relative slip against the elastic tangential force, trapezoidal in the force
      work -= 0.5 * (fto[k] + fel[k]) * ds[k];
      fto[k] = fel[k];
      fc[k] = N * n[k] + ftot[k];
      tot.friction_force[k] += ftot[k];
      f[3 * i + k] += fc[k];
    }
    // The stick stiffness mu N / gamma follows N, so the elastic-stick energy is not a
    // potential: it is kept as the tangential work not dissipated by slip.
    const double dissipated = mu * N * slip;
    stick_[s] += work - dissipated;
    energy_[s] += dissipated;
    rf_energy_[s] += dissipated * A_rf_[s];
    if (As > 0) energy_per_area_[s] += dissipated / As;
    if (dt_prev > 0) tot.frictional_power += dissipated / dt_prev;
    tot.road_power +=
        fc[0] * vm[0] + fc[1] * vm[1] + fc[2] * vm[2];  // work of the master on the body
    tot.contact_energy += 0.5 * k_[s] * gap_[s] * gap_[s] + stick_[s];
    tot.normal_force += N;
    tot.contact_area += As;
    tot.max_pressure = std::max(tot.max_pressure, p[s]);
    tot.nodes_in_contact += 1;
    const double pen = -gap_[s] / len_[s];
    if (pen > tot.max_penetration) {
      tot.max_penetration = pen;
      tot.max_penetration_node = i;
    }
  }
  return tot;
}

void ContactPair::set_window(double start, double end) {
  win_start_ = start, win_end_ = end;
  win_.assign(kWin * size_t(num_slave()), 0.0);
  for (int s = 0; s < num_slave(); ++s) win_[kWin * size_t(s) + 4] = -1.0;
}

void ContactPair::accumulate(double t, double dt_prev, double dt) {
  if (win_.empty() || t < win_start_ * (1 - 1e-12)) return;
  const bool inside = t < win_end_ * (1 - 1e-12);
  // the dissipation up to t(n) belongs to the window while the step that ended at t(n) began
  // in it: the step across the window's end and a window that ends with the run count whole
  const bool energy = inside || t - dt_prev < win_end_ * (1 - 1e-12);
  const double w = inside ? std::min(dt, win_end_ - t) : 0.0;
  const std::vector<double>& p = prm_.pcam ? p_pcam_ : p_nodal_;
  for (int s = 0; s < num_slave(); ++s) {
    double* a = &win_[kWin * size_t(s)];
    if (a[4] < 0) a[4] = energy_[s], a[6] = rf_energy_[s];  // the window's first step
    if (!energy) continue;
    a[5] = energy_[s] - a[4];
    a[7] = rf_energy_[s] - a[6];
    if (!inside) continue;
    const double* vm = &vm_[3 * size_t(s)];
    a[0] += w * p[s];
    a[1] += w * slip_rate_[s];
    a[2] += w;
    a[3] += w * std::sqrt(vm[0] * vm[0] + vm[1] * vm[1] + vm[2] * vm[2]);
  }
}

double ContactPair::window_energy_per_metre(int s) const {
  if (win_.empty()) return 0.0;
  // the road-facing area of the window's own dissipation (the whole run's keeps changing after
  // the window closes)
  const double* a = &win_[kWin * size_t(s)];
  const double d = a[3], A = a[5] > 0 && a[7] > 0 ? a[7] / a[5] : road_facing_area(s);
  return d > 0 && A > 0 ? window_energy(s) / (A * d) : 0.0;
}

void ContactPair::export_state(double* out) const {
  std::fill(out, out + size_t(kStateComponents) * num_local_, 0.0);
  for (int s = 0; s < num_slave(); ++s) {
    double* o = out + size_t(kStateComponents) * node_[s];
    for (int k = 0; k < 3; ++k) o[k] = se_[3 * size_t(s) + k], o[3 + k] = ft_[3 * size_t(s) + k];
    o[6] = stick_[s], o[7] = energy_[s], o[8] = rf_energy_[s], o[9] = energy_per_area_[s];
    if (!win_.empty()) {
      const double* a = &win_[kWin * size_t(s)];
      for (int k = 0; k < 4; ++k) o[10 + k] = a[k];
      // the energy at the start, shifted by 1 so that 0 means "not started" (and no window)
      o[14] = a[4] + 1.0;
      o[15] = a[5];
      o[16] = a[6];
      o[17] = a[7];
    }
  }
}

void ContactPair::import_state(const double* in) {
  for (int s = 0; s < num_slave(); ++s) {
    const double* o = in + size_t(kStateComponents) * node_[s];
    for (int k = 0; k < 3; ++k) se_[3 * size_t(s) + k] = o[k], ft_[3 * size_t(s) + k] = o[3 + k];
    stick_[s] = o[6], energy_[s] = o[7], rf_energy_[s] = o[8], energy_per_area_[s] = o[9];
    if (!win_.empty()) {
      double* a = &win_[kWin * size_t(s)];
      for (int k = 0; k < 4; ++k) a[k] = o[10 + k];
      a[4] = o[14] - 1.0;
      a[5] = o[15];
      a[6] = o[16];
      a[7] = o[17];
    }
  }
}

}  // namespace grip
