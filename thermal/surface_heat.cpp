// SurfaceHeat: columns and layer models, their right-hand side, analytic Jacobian and the
// column block-Jacobi preconditioner (see surface_heat.hpp for the equations and contract).
#include "thermal/surface_heat.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/error.hpp"

namespace grip::thermal {

namespace {

void require(bool ok, const std::string& key, const std::string& expected, double got) {
  if (!ok) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%g", got);
    throw InputError("thermal." + key + ": expected " + expected + " (got " + buf + ")");
  }
}

void validate(const ThermalSettings& s) {
  if (s.model != "columns" && s.model != "layer")
    throw InputError("thermal.model: expected columns or layer (got " + s.model + ")");
  require(s.k > 0, "conductivity", "> 0", s.k);
  require(s.rho > 0, "density", "> 0", s.rho);
  require(s.c > 0, "specific_heat", "> 0", s.c);
  require(s.h_conv >= 0, "convection", ">= 0", s.h_conv);
  require(s.cells >= 1, "columns.cells", ">= 1", s.cells);
  require(s.depth > 0, "columns.depth", "> 0", s.depth);
  require(s.grading >= 1, "columns.grading", ">= 1", s.grading);
  require(s.layer_thickness > 0, "layer.thickness", "> 0", s.layer_thickness);
  require(s.bulk_conductance >= 0, "layer.bulk_conductance", ">= 0", s.bulk_conductance);
  require(s.rtol > 0, "cvode.rtol", "> 0", s.rtol);
  require(s.atol > 0, "cvode.atol", "> 0", s.atol);
  parse_linear_solver(s.linear_solver);
}

}  // namespace

std::vector<double> column_cell_sizes(double depth, int cells, double grading) {
  std::vector<double> dz(cells);
  const double g = grading;
  dz[0] = g == 1.0 ? depth / cells : depth * (g - 1) / (std::pow(g, cells) - 1);
  for (int j = 1; j < cells; ++j) dz[j] = g * dz[j - 1];
  return dz;
}

SurfaceHeat::SurfaceHeat(const ThermalSettings& settings, const SurfaceTopology& surface,
                         MPI_Comm comm, GhostUpdate ghost_update)
    : s_(settings), comm_(comm), ghost_update_(std::move(ghost_update)) {
  validate(s_);
  layer_ = s_.model == "layer";
  n_owned_ = surface.n_owned;
  n_local_ = surface.n_local;
  MPI_Comm_size(comm_, &ranks_);
  // a rank may own no surface node (its part of the mesh has none): it still takes part in
  // the collective CVODE calls with an empty local vector
  if (n_owned_ < (ranks_ > 1 ? 0 : 1) || n_local_ < n_owned_)
    throw InputError("thermal: the surface needs 0 <= n_owned <= n_local nodes (1 on one rank)");
  const bool ghosts = n_local_ > n_owned_;
  if (ghosts && !ghost_update_)
    throw InputError("thermal: a surface with ghost nodes needs a ghost update");
  solver_ = parse_linear_solver(s_.linear_solver);
  // KLU and band need serial vectors; spgmr and columns take parallel ones
  if ((ranks_ > 1 || ghosts) && solver_ != LinearSolver::columns) solver_ = LinearSolver::spgmr;

  L_ = build_surface_laplacian(n_local_, n_owned_, surface.x, surface.quads);
  pos_.resize(n_local_);
  for (int n = 0; n < n_local_; ++n) pos_[n] = n;
  if (solver_ == LinearSolver::band) {
    // RCM when it narrows the band (a structured grid's natural order is often as good)
    const std::vector<int> rcm = reverse_cuthill_mckee(L_);
    if (node_bandwidth(L_, rcm) < node_bandwidth(L_, pos_))
      std::copy(rcm.begin(), rcm.end(), pos_.begin());
  }

  // Column geometry: dz_0 = D (g - 1)/(g^N - 1), dz_{j+1} = g dz_j (uniform for g = 1).
  kappa_ = s_.k / (s_.rho * s_.c);
  nT_ = layer_ ? 1 : s_.cells;
  nloss_ = layer_ ? 2 : 1;
  nc_ = nT_ + nloss_;
  H_ = layer_ ? s_.bulk_conductance : 0.0;
  dz_ = layer_ ? std::vector<double>{s_.layer_thickness}
               : column_cell_sizes(s_.depth, nT_, s_.grading);
  cinv_.resize(nT_);
  for (int j = 0; j < nT_; ++j) cinv_[j] = 1.0 / (s_.rho * s_.c * dz_[j]);
  G_.resize(std::max(nT_ - 1, 0));
  for (int j = 0; j + 1 < nT_; ++j) G_[j] = s_.k / (0.5 * (dz_[j] + dz_[j + 1]));

  // Surface reconstruction T(z) = a + b z + c z^2 with b = -F/k and the cell means m0, m1 of
  // cells [0, d0] and [d0, d0 + d1]: m_i = a + b B_i + c M_i, B_i and M_i the means of z and
  // z^2 over cell i, so a = (1 + w) m0 - w m1 + (F/k)(B0 - w (B1 - B0)), w = M0/(M1 - M0).
  // Uniform cells: T_s = 7/6 m0 - 1/6 m1 + F dz/(3k).
  if (layer_) {
    s0_ = 1, s1_ = 0, sq_ = 0;
  } else if (nT_ == 1) {
    s0_ = 1, s1_ = 0, sq_ = dz_[0] / (2 * s_.k);
  } else {
    const double d0 = dz_[0], d1 = dz_[1];
    const double B0 = 0.5 * d0, B1 = d0 + 0.5 * d1;
    const double M0 = d0 * d0 / 3, M1 = (std::pow(d0 + d1, 3) - std::pow(d0, 3)) / (3 * d1);
    const double w = M0 / (M1 - M0);
    s0_ = 1 + w, s1_ = -w, sq_ = (B0 - w * (B1 - B0)) / s_.k;
  }

  q_.assign(n_owned_, 0.0);
  h_.assign(n_owned_, s_.h_conv);  // no node in contact until set_forcing says so
  Ta_.assign(n_owned_, s_.T_air);
  input_.assign(n_owned_, 0.0);
  E_initial_.assign(n_owned_, 0.0);
  A_lumped_ = L_.area;
  K_.resize(L_.value.size());
  for (int n = 0; n < n_owned_; ++n)
    for (int p = L_.row_ptr[n]; p < L_.row_ptr[n + 1]; ++p) K_[p] = L_.value[p] * L_.area[n];
  Ts_.assign(n_owned_, s_.T0);
  // On more than one rank the ghost update is a collective exchange: every rank calls it at
  // every evaluation, also a rank without ghosts (or without nodes), so that none waits.
  exchange_ = ghosts || (ranks_ > 1 && ghost_update_);
  if (exchange_) scratch_.assign(static_cast<std::size_t>(n_local_) * nc_, 0.0);
  cp_.assign(static_cast<std::size_t>(n_owned_) * nT_, 0.0);
  inv_den_.assign(static_cast<std::size_t>(n_owned_) * nT_, 0.0);
  loss_l_.assign(3 * static_cast<std::size_t>(n_owned_), 0.0);

  const int64_t N = static_cast<int64_t>(n_owned_) * nc_;
  if (solver_ == LinearSolver::klu || solver_ == LinearSolver::band) {
    // Pattern from the emitted entries: sort and merge per row, remember each entry's slot.
    std::vector<std::pair<int64_t, int64_t>> rc;
    for_each_jacobian_entry([&](int64_t r, int64_t c, double) { rc.emplace_back(r, c); });
    std::vector<std::pair<int64_t, int64_t>> sorted = rc;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    pattern_.row_ptr.assign(N + 1, 0);
    pattern_.col.resize(sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      ++pattern_.row_ptr[sorted[i].first + 1];
      pattern_.col[i] = sorted[i].second;
    }
    for (int64_t i = 0; i < N; ++i) pattern_.row_ptr[i + 1] += pattern_.row_ptr[i];
    slot_.resize(rc.size());
    for (std::size_t k = 0; k < rc.size(); ++k) {
      const auto b = pattern_.col.begin() + pattern_.row_ptr[rc[k].first];
      const auto e = pattern_.col.begin() + pattern_.row_ptr[rc[k].first + 1];
      slot_[k] = std::lower_bound(b, e, rc[k].second) - pattern_.col.begin();
    }
  }

  std::vector<double> y0(N, 0.0);
  for (int n = 0; n < n_owned_; ++n)
    for (int j = 0; j < nT_; ++j) y0[pos_[n] * nc_ + j] = s_.T0;
  CvodeOptions opt;
  opt.rtol = s_.rtol;
  // The loss accumulators (J/m^2) get the tolerance of the heat that atol K stands for in the
  // node's whole column (rho c D atol), not atol J/m^2: they are integrals of the temperatures,
  // whose error they only inherit, and with atol J/m^2 on values that start at 0 they set
  // CVODE's step instead of the temperatures (the closure input = stored + losses is a linear
  // invariant of the BDF formula whatever their tolerance).
  {
    const double column_depth = layer_ ? s_.layer_thickness : s_.depth;
    const double atol_loss = s_.atol * s_.rho * s_.c * column_depth;
    opt.atol.assign(N, s_.atol);
    for (int n = 0; n < n_owned_; ++n)
      for (int j = nT_; j < nc_; ++j) opt.atol[pos_[n] * nc_ + j] = atol_loss;
  }
  opt.solver = solver_;
  cvode_ = std::make_unique<CvodeIntegrator>(
      comm_, N, opt, *this,
      solver_ == LinearSolver::spgmr || solver_ == LinearSolver::columns ? nullptr : &pattern_, 0.0,
      y0.data());
  update_surface_temperature();
}

SurfaceHeat::~SurfaceHeat() = default;

void SurfaceHeat::set_forcing(const double* q_into_body, const unsigned char* in_contact) {
  bool changed = false;
  for (int n = 0; n < n_owned_; ++n) {
    const double h = (in_contact != nullptr && in_contact[n]) ? s_.h_road : s_.h_conv;
    const double Ta = (in_contact != nullptr && in_contact[n]) ? s_.T_road : s_.T_air;
    changed = changed || q_[n] != q_into_body[n] || h_[n] != h || Ta_[n] != Ta;
    Ta_[n] = Ta;
    q_[n] = q_into_body[n];
    h_[n] = h;
  }
  // The right-hand side jumps at the sync time (y stays continuous, dy/dt does not). CVODE's
  // Nordsieck history still holds the old derivative, so its predictor misses by ~h times the
  // jump: continuing, the error test fails until the step is tiny. Measured on a rolling band
  // of 2e5 W/m^2 (bench_thermal, 10 x 10): 168 steps and 46 error-test failures per ms against
  // 130 and 10 with a restart; at rtol 1e-8 continuing fails outright (CV_ERR_FAILURE, h =
  // 1.5e-10 s). CVodeReInit restarts at order 1 from the new derivative and makes CVODE take a
  // new Jacobian (the contact flags change the top rows when h_c > 0). For small jumps
  // (20 W/m^2) continuing is cheaper (25 against 31 steps): the option stays.
  // The decision is collective: every rank's CVODE must restart, or none (set_forcing is
  // therefore called on all ranks of the communicator, as advance_to is).
  changed = changed || area_changed_;
  area_changed_ = false;
  if (ranks_ > 1) {
    int mine = changed, any = 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, comm_);
    changed = any != 0;
  }
  if (changed) cvode_->invalidate_factors();  // the contact flags and areas enter the blocks
  if (changed && s_.reinit_on_forcing_change) cvode_->reinit(cvode_->time(), cvode_->state());
}

void SurfaceHeat::set_node_area(const double* area) {
  for (int n = 0; n < n_owned_; ++n) {
    const double A_old = L_.area[n], A_new = area[n];
    if (A_new == A_old) continue;
    if (!(A_new > 0)) throw std::invalid_argument("SurfaceHeat::set_node_area: area must be > 0");
    // sum_n A_n x_n + bank stays what it was for every total x (stored, initial, input, losses)
    const double dA = A_old - A_new;
    bank_stored_ += dA * stored_heat(n);
    bank_initial_ += dA * E_initial_[n];
    bank_input_ += dA * input_[n];
    bank_conv_ += dA * convection_loss(n);
    bank_bulk_ += dA * bulk_loss(n);
    // the lateral row: K_nm / A_n (from K itself, so that a restart rebuilds it bit for bit)
    for (int p = L_.row_ptr[n]; p < L_.row_ptr[n + 1]; ++p) L_.value[p] = K_[p] / A_new;
    L_.area[n] = A_new;
    area_changed_ = true;
  }
}

void SurfaceHeat::advance_to(double t) {
  const double t_prev = cvode_->time();
  if (t < t_prev) throw std::invalid_argument("SurfaceHeat::advance_to: t is before time()");
  if (t == t_prev) return;
  cvode_->advance_to(t);
  for (int n = 0; n < n_owned_; ++n) input_[n] += q_[n] * (t - t_prev);  // q constant on it
  update_surface_temperature();
}

void SurfaceHeat::set_temperature(const double* T_node) {
  // a new start of the bookkeeping: cells set, loss accumulators and input zeroed
  std::vector<double> y(cvode_->size(), 0.0);
  for (int n = 0; n < n_owned_; ++n)
    for (int j = 0; j < nT_; ++j) y[pos_[n] * nc_ + j] = T_node[n];
  cvode_->invalidate_factors();
  cvode_->reinit(cvode_->time(), y.data());
  for (int n = 0; n < n_owned_; ++n) E_initial_[n] = stored_heat(n), input_[n] = 0;
  bank_stored_ = bank_initial_ = bank_input_ = bank_conv_ = bank_bulk_ = 0;
  update_surface_temperature();
}

void SurfaceHeat::save_node_state(int n, double* out) const {
  const double* y = cvode_->state() + static_cast<std::size_t>(pos_[n]) * nc_;
  std::copy(y, y + nc_, out);
  out += nc_;
  out[0] = q_[n], out[1] = h_[n], out[2] = Ta_[n], out[3] = input_[n], out[4] = E_initial_[n];
  out[5] = L_.area[n];
}

void SurfaceHeat::load_node_state(int n, const double* in) {
  // staged; finish_load hands the whole vector to CVodeReInit
  if (load_y_.size() != static_cast<std::size_t>(cvode_->size()))
    load_y_.assign(cvode_->state(), cvode_->state() + cvode_->size());
  double* y = load_y_.data() + static_cast<std::size_t>(pos_[n]) * nc_;
  std::copy(in, in + nc_, y);
  in += nc_;
  q_[n] = in[0], h_[n] = in[1], Ta_[n] = in[2], input_[n] = in[3], E_initial_[n] = in[4];
  const double area = in[5];
  if (!(area > 0)) throw std::runtime_error("checkpoint: a thermal column area is not > 0");
  // the lateral row rescaled to the stored column area, from K itself (bit for bit)
  if (area != L_.area[n])
    for (int p = L_.row_ptr[n]; p < L_.row_ptr[n + 1]; ++p) L_.value[p] = K_[p] / area;
  L_.area[n] = area;
}

std::array<double, 5> SurfaceHeat::banks() const {
  return {bank_stored_, bank_initial_, bank_input_, bank_conv_, bank_bulk_};
}

void SurfaceHeat::finish_load(double t, const std::array<double, 5>& b) {
  bank_stored_ = b[0], bank_initial_ = b[1], bank_input_ = b[2], bank_conv_ = b[3];
  bank_bulk_ = b[4];
  area_changed_ = false;
  if (load_y_.empty()) load_y_.assign(cvode_->state(), cvode_->state() + cvode_->size());
  cvode_->invalidate_factors();  // the loaded forcing enters the column blocks
  cvode_->reinit(t, load_y_.data());
  std::vector<double>().swap(load_y_);
  update_surface_temperature();
}

double SurfaceHeat::cell_temperature(int n, int j) const {
  return cvode_->state()[pos_[n] * nc_ + j];
}

double SurfaceHeat::stored_heat(int n) const {
  const double* T = cvode_->state() + pos_[n] * nc_;
  double E = 0;
  for (int j = 0; j < nT_; ++j) E += (T[j] - s_.T0) / cinv_[j];
  return E;
}

double SurfaceHeat::convection_loss(int n) const {
  return cvode_->state()[pos_[n] * nc_ + nT_];
}

double SurfaceHeat::bulk_loss(int n) const {
  return layer_ ? cvode_->state()[pos_[n] * nc_ + nT_ + 1] : 0.0;
}

ThermalEnergy SurfaceHeat::energy() const {
  ThermalEnergy e;
  for (int n = 0; n < n_owned_; ++n) {
    const double A = L_.area[n];
    e.stored += A * stored_heat(n);
    e.stored_initial += A * E_initial_[n];
    e.input += A * input_[n];
    e.convection += A * convection_loss(n);
    e.bulk += A * bulk_loss(n);
  }
  e.stored += bank_stored_;
  e.stored_initial += bank_initial_;
  e.input += bank_input_;
  e.convection += bank_conv_;
  e.bulk += bank_bulk_;
  return e;
}

void SurfaceHeat::update_surface_temperature() {
  const double* y = cvode_->state();
  for (int n = 0; n < n_owned_; ++n) {
    const double* T = y + pos_[n] * nc_;
    const double T1 = nT_ > 1 ? T[1] : 0.0, h = h_[n];
    Ts_[n] = (s0_ * T[0] + s1_ * T1 + sq_ * (q_[n] + h * Ta_[n])) / (1 + sq_ * h);
  }
}

const double* SurfaceHeat::with_ghosts(const double* y) {
  if (!exchange_) return y;
  // with ghosts pos_ is the identity: the owned part of the node-major array is y itself
  std::copy(y, y + static_cast<std::size_t>(n_owned_) * nc_, scratch_.begin());
  ghost_update_(scratch_.data(), nc_);
  return scratch_.data();
}

// The right-hand side (Affine) or its linear part J y (the model is linear in T: J v is the
// right-hand side with q, T_air and the bulk temperature set to zero).
template <bool Affine>
void SurfaceHeat::apply(const double* y, double* ydot) {
  const double* src = with_ghosts(y);
  const double T_bulk = Affine ? s_.T0 : 0.0;
  const int nT = nT_, nc = nc_;
  const double* cinv = cinv_.data();
  const double* G = G_.data();
  const int* row_ptr = L_.row_ptr.data();
  const int* col = L_.col.data();
  const double* Lv = L_.value.data();
  const int* pos = pos_.data();
  for (int n = 0; n < n_owned_; ++n) {
    const int64_t base = static_cast<int64_t>(pos[n]) * nc;
    const double* T = y + base;
    double* f = ydot + base;
    const double q = Affine ? q_[n] : 0.0, h = h_[n];
    const double T_air = Affine ? Ta_[n] : 0.0;  // air, or the road where the node is in contact
    const double T1 = nT > 1 ? T[1] : 0.0;
    const double Ts = (s0_ * T[0] + s1_ * T1 + sq_ * (q + h * T_air)) / (1 + sq_ * h);
    double F_in = q + h * (T_air - Ts);
    for (int j = 0; j + 1 < nT; ++j) {
      const double F_out = G[j] * (T[j] - T[j + 1]);
      f[j] = cinv[j] * (F_in - F_out);
      F_in = F_out;
    }
    const double F_bulk = H_ * (T[nT - 1] - T_bulk);
    f[nT - 1] = cinv[nT - 1] * (F_in - F_bulk);
    for (int p = row_ptr[n]; p < row_ptr[n + 1]; ++p) {  // lateral: -kappa L T on every layer
      const double w = kappa_ * Lv[p];
      const double* Tm = src + static_cast<int64_t>(pos[col[p]]) * nc;
      for (int j = 0; j < nT; ++j) f[j] -= w * Tm[j];
    }
    f[nT] = h * (Ts - T_air);             // convection loss rate
    if (nloss_ == 2) f[nT + 1] = F_bulk;  // layer: bulk loss rate
  }
}

void SurfaceHeat::rhs(double, const double* y, double* ydot) {
  apply<true>(y, ydot);
}

void SurfaceHeat::jacobian_times(const double* v, double* Jv) {
  apply<false>(v, Jv);
}

// Every Jacobian entry as emit(row, col, value), in a fixed order; entries may repeat (they
// add). Zero values are emitted too, so that the pattern does not depend on the forcing.
template <class Emit>
void SurfaceHeat::for_each_jacobian_entry(Emit&& emit) const {
  const int nT = nT_;
  for (int n = 0; n < n_owned_; ++n) {
    const int64_t b = static_cast<int64_t>(pos_[n]) * nc_;
    const double h = h_[n], d = 1.0 / (1 + sq_ * h);
    // top flux F = q + h (T_air - T_s): dF/dT_0 = -h d s0, dF/dT_1 = -h d s1
    emit(b, b, cinv_[0] * (-h * d * s0_));
    if (nT > 1) emit(b, b + 1, cinv_[0] * (-h * d * s1_));
    for (int j = 0; j + 1 < nT; ++j) {
      emit(b + j, b + j, -cinv_[j] * G_[j]);
      emit(b + j, b + j + 1, cinv_[j] * G_[j]);
      emit(b + j + 1, b + j + 1, -cinv_[j + 1] * G_[j]);
      emit(b + j + 1, b + j, cinv_[j + 1] * G_[j]);
    }
    if (layer_) emit(b + nT - 1, b + nT - 1, -cinv_[nT - 1] * H_);
    for (int p = L_.row_ptr[n]; p < L_.row_ptr[n + 1]; ++p) {
      if (!s_.lateral_jacobian && L_.col[p] != n) continue;  // column-block Newton matrix
      const int64_t bm = static_cast<int64_t>(pos_[L_.col[p]]) * nc_;
      for (int j = 0; j < nT; ++j) emit(b + j, bm + j, -kappa_ * L_.value[p]);
    }
    emit(b + nT, b, h * d * s0_);
    if (nT > 1) emit(b + nT, b + 1, h * d * s1_);
    emit(b + nT, b + nT, 0.0);
    if (layer_) {
      emit(b + nT + 1, b + nT - 1, H_);
      emit(b + nT + 1, b + nT + 1, 0.0);
    }
  }
}

void SurfaceHeat::jacobian_values(double, const double*, double* values) {
  std::fill(values, values + pattern_.row_ptr.back(), 0.0);
  std::size_t k = 0;
  const int64_t* slot = slot_.data();
  for_each_jacobian_entry([&](int64_t, int64_t, double v) { values[slot[k++]] += v; });
}

// Block Jacobi on the columns: P = I - gamma J_nn with J_nn the column block of node n
// (vertical conduction, top flux, bulk conductance and the diagonal -kappa L_nn of the lateral
// operator), tridiagonal in T plus the loss rows below it; factored by the Thomas algorithm.
void SurfaceHeat::preconditioner_setup(double gamma) {
  gamma_ = gamma;
  const int nT = nT_;
  for (int n = 0; n < n_owned_; ++n) {
    double Lnn = 0;
    for (int p = L_.row_ptr[n]; p < L_.row_ptr[n + 1]; ++p)
      if (L_.col[p] == n) Lnn = L_.value[p];
    const double h = h_[n], d = 1.0 / (1 + sq_ * h), lat = -kappa_ * Lnn;
    double* cp = &cp_[static_cast<std::size_t>(n) * nT];
    double* inv_den = &inv_den_[static_cast<std::size_t>(n) * nT];
    double c_prev = 0;  // modified super-diagonal of the previous row
    for (int j = 0; j < nT; ++j) {
      double Jd = lat, Jsup = 0;
      if (j > 0) Jd -= cinv_[j] * G_[j - 1];
      if (j + 1 < nT) Jd -= cinv_[j] * G_[j], Jsup = cinv_[j] * G_[j];
      if (j == 0) Jd += cinv_[0] * (-h * d * s0_), Jsup += cinv_[0] * (-h * d * s1_);
      if (j == nT - 1) Jd -= cinv_[j] * H_;
      const double sub = j > 0 ? -gamma * cinv_[j] * G_[j - 1] : 0.0;
      const double den = (1 - gamma * Jd) - sub * c_prev;
      inv_den[j] = 1.0 / den;
      cp[j] = -gamma * Jsup * inv_den[j];
      c_prev = cp[j];
    }
    loss_l_[3 * n] = -gamma * h * d * s0_;
    loss_l_[3 * n + 1] = -gamma * h * d * s1_;
    loss_l_[3 * n + 2] = -gamma * H_;
  }
}

void SurfaceHeat::preconditioner_solve(const double* r, double* z) {
  const int nT = nT_;
  for (int n = 0; n < n_owned_; ++n) {
    const int64_t b = static_cast<int64_t>(pos_[n]) * nc_;
    const double* cp = &cp_[static_cast<std::size_t>(n) * nT];
    const double* inv_den = &inv_den_[static_cast<std::size_t>(n) * nT];
    double prev = 0;
    for (int j = 0; j < nT; ++j) {
      const double sub = j > 0 ? -gamma_ * cinv_[j] * G_[j - 1] : 0.0;
      prev = (r[b + j] - sub * prev) * inv_den[j];
      z[b + j] = prev;
    }
    for (int j = nT - 2; j >= 0; --j) z[b + j] -= cp[j] * z[b + j + 1];
    const double z1 = nT > 1 ? z[b + 1] : 0.0;
    z[b + nT] = r[b + nT] - (loss_l_[3 * n] * z[b] + loss_l_[3 * n + 1] * z1);
    if (nloss_ == 2) z[b + nT + 1] = r[b + nT + 1] - loss_l_[3 * n + 2] * z[b + nT - 1];
  }
}

}  // namespace grip::thermal
