#include "app/thermal_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <unordered_map>
#include <unordered_set>

#include "common/error.hpp"
#include "contact/contact_pair.hpp"
#include "fmt/format.h"
#include "thermal/heat_partition.hpp"

namespace grip {

namespace {

thermal::ThermalSettings settings_from(const Json& th) {
  thermal::ThermalSettings s;
  s.model = th.at("model").get<std::string>();
  s.k = th.at("conductivity");
  s.rho = th.at("density");
  s.c = th.at("specific_heat");
  s.T0 = th.at("initial_temperature");
  s.T_air = th.at("air_temperature");
  s.h_conv = th.at("convection");
  s.T_road = th.at("road_temperature");
  s.h_road = th.at("road_conductance");
  s.cells = th.at("columns").at("cells");
  s.depth = th.at("columns").at("depth");
  s.grading = th.at("columns").at("grading");
  s.layer_thickness = th.at("layer").at("thickness");
  s.bulk_conductance = th.at("layer").at("bulk_conductance");
  s.rtol = th.at("cvode").at("rtol");
  s.atol = th.at("cvode").at("atol");
  s.linear_solver = th.at("cvode").at("linear_solver").get<std::string>();
  s.lateral_jacobian = th.at("cvode").at("lateral_jacobian");
  return s;
}

}  // namespace

ThermalCoupling::ThermalCoupling(const Json& th, const Mesh& mesh,
                                 const std::vector<std::array<int, 4>>& slave_faces,
                                 const LocalMesh& lm, const ContactPair& contact, MPI_Comm comm)
    : comm_(comm) {
  const thermal::ThermalSettings set = settings_from(th);
  interval_ = th.at("coupling_interval");
  const Json& part = th.at("partition");
  beta_ = thermal::partition_beta(part.at("type").get<std::string>(), part.at("beta"), set.k,
                                  set.rho, set.c, part.at("road_effusivity"));
  int rank = 0, size = 1;
  MPI_Comm_rank(comm_, &rank);
  MPI_Comm_size(comm_, &size);

  // owned thermal nodes: the owned slave nodes, in slave order
  std::vector<long long> owned_gid;
  const auto& snode = contact.slave_nodes();
  for (int s = 0; s < contact.num_slave(); ++s)
    if (contact.owned(s)) {
      slave_of_.push_back(s);
      mesh_node_.push_back(snode[s]);
      owned_gid.push_back(lm.node_gid[snode[s]]);
    }
  n_owned_ = static_cast<int>(slave_of_.size());
  std::unordered_map<long long, int> tid;  // global node -> thermal index (owned, then ghosts)
  for (int k = 0; k < n_owned_; ++k) tid.emplace(owned_gid[k], k);

  // owners of every slave node: gather the owned slave nodes of all ranks
  std::vector<int> counts(size), offs(size + 1, 0);
  int mine = n_owned_;
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  for (int r = 0; r < size; ++r) offs[r + 1] = offs[r] + counts[r];
  std::vector<long long> all_gid(offs[size]);
  MPI_Allgatherv(owned_gid.data(), mine, MPI_LONG_LONG, all_gid.data(), counts.data(), offs.data(),
                 MPI_LONG_LONG, comm_);
  std::unordered_map<long long, int> owner;
  for (int r = 0; r < size; ++r)
    for (int i = offs[r]; i < offs[r + 1]; ++i) owner.emplace(all_gid[i], r);

  // quads touching an owned node; their other nodes become ghosts
  thermal::SurfaceTopology topo;
  std::vector<long long> ghosts;
  std::unordered_set<long long> ghost_set;
  for (const auto& f : slave_faces) {
    bool touches = false;
    for (int a = 0; a < 4; ++a) touches = touches || tid.count(f[a]);
    if (!touches) continue;
    for (int a = 0; a < 4; ++a)
      if (!tid.count(f[a]) && ghost_set.insert(f[a]).second) ghosts.push_back(f[a]);
  }
  std::sort(ghosts.begin(), ghosts.end());
  for (size_t g = 0; g < ghosts.size(); ++g) tid.emplace(ghosts[g], n_owned_ + int(g));
  for (const auto& f : slave_faces) {
    bool touches = false;
    for (int a = 0; a < 4; ++a) {
      const auto it = tid.find(f[a]);
      touches = touches || (it != tid.end() && it->second < n_owned_);
    }
    if (!touches) continue;
    for (int a = 0; a < 4; ++a) topo.quads.push_back(tid.at(f[a]));
  }
  topo.n_owned = n_owned_;
  topo.n_local = n_owned_ + static_cast<int>(ghosts.size());
  topo.x.resize(3 * size_t(topo.n_local));
  for (int k = 0; k < n_owned_; ++k)
    for (int d = 0; d < 3; ++d) topo.x[3 * k + d] = mesh.x0[3 * owned_gid[k] + d];
  for (size_t g = 0; g < ghosts.size(); ++g)
    for (int d = 0; d < 3; ++d) topo.x[3 * (n_owned_ + g) + d] = mesh.x0[3 * ghosts[g] + d];

  // ghost exchange lists: ask each owner for its nodes
  std::vector<std::vector<long long>> ask(size);
  std::vector<std::vector<int>> slot(size);
  for (size_t g = 0; g < ghosts.size(); ++g) {
    const int r = owner.at(ghosts[g]);
    ask[r].push_back(ghosts[g]);
    slot[r].push_back(n_owned_ + int(g));
  }
  recv_cnt_.assign(size, 0);
  recv_off_.assign(size + 1, 0);
  send_cnt_.assign(size, 0);
  send_off_.assign(size + 1, 0);
  for (int r = 0; r < size; ++r) recv_cnt_[r] = static_cast<int>(ask[r].size());
  MPI_Alltoall(recv_cnt_.data(), 1, MPI_INT, send_cnt_.data(), 1, MPI_INT, comm_);
  std::vector<long long> ask_flat, want;
  for (int r = 0; r < size; ++r) {
    recv_off_[r + 1] = recv_off_[r] + recv_cnt_[r];
    send_off_[r + 1] = send_off_[r] + send_cnt_[r];
    ask_flat.insert(ask_flat.end(), ask[r].begin(), ask[r].end());
    recv_idx_.insert(recv_idx_.end(), slot[r].begin(), slot[r].end());
  }
  want.resize(send_off_[size]);
  MPI_Alltoallv(ask_flat.data(), recv_cnt_.data(), recv_off_.data(), MPI_LONG_LONG, want.data(),
                send_cnt_.data(), send_off_.data(), MPI_LONG_LONG, comm_);
  send_idx_.resize(want.size());
  for (size_t i = 0; i < want.size(); ++i) send_idx_[i] = tid.at(want[i]);
  sc_.resize(size);
  so_.resize(size);
  rc_.resize(size);
  ro_.resize(size);

  thermal::GhostUpdate gu;
  if (size > 1) gu = [this](double* v, int nc) { ghost_update(v, nc); };
  heat_ = std::make_unique<thermal::SurfaceHeat>(set, topo, comm_, gu);
  last_E_.assign(n_owned_, 0.0);
  last_EA_.assign(n_owned_, 0.0);
  W_.assign(heat_->lumped_area(), heat_->lumped_area() + n_owned_);
  q_.assign(n_owned_, 0.0);
  contact_flag_.assign(n_owned_, 0);
}

ThermalCoupling::~ThermalCoupling() = default;

void ThermalCoupling::ghost_update(double* values, int nc) {
  const int size = static_cast<int>(send_cnt_.size());
  send_buf_.resize(send_idx_.size() * size_t(nc));
  recv_buf_.resize(recv_idx_.size() * size_t(nc));
  for (size_t i = 0; i < send_idx_.size(); ++i)
    for (int c = 0; c < nc; ++c) send_buf_[i * nc + c] = values[size_t(send_idx_[i]) * nc + c];
  for (int r = 0; r < size; ++r) {
    sc_[r] = send_cnt_[r] * nc;
    so_[r] = send_off_[r] * nc;
    rc_[r] = recv_cnt_[r] * nc;
    ro_[r] = recv_off_[r] * nc;
  }
  MPI_Alltoallv(send_buf_.data(), sc_.data(), so_.data(), MPI_DOUBLE, recv_buf_.data(), rc_.data(),
                ro_.data(), MPI_DOUBLE, comm_);
  for (size_t i = 0; i < recv_idx_.size(); ++i)
    for (int c = 0; c < nc; ++c) values[size_t(recv_idx_[i]) * nc + c] = recv_buf_[i * nc + c];
}

void ThermalCoupling::sync(double t, const ContactPair& contact, double* T_node) {
  const double dt = t - t_last_;
  if (!(dt > 0)) return;
  const auto w0 = std::chrono::steady_clock::now();
  const auto& E = contact.dissipated();
  const auto& EA = contact.dissipated_per_area();
  const auto& st = contact.status();
  const double* A_lumped = heat_->lumped_area();
  double dE_sum = 0;
  for (int k = 0; k < n_owned_; ++k) {
    const int s = slave_of_[k];
    const double dE = E[s] - last_E_[k];
    const double dEA = EA[s] - last_EA_[k];  // sum of the steps' dE / A_contact
    last_E_[k] = E[s];
    last_EA_[k] = EA[s];
    dE_sum += dE;
    // The column stands for the node's contact area of the interval, W = dE / sum(dE / A):
    // its flux is beta sum(dE / A) / dt, the response to the heat over the area in contact,
    // and W q dt = beta dE enters the body exactly. A node that did not dissipate keeps its
    // area. The floor keeps a just-touching node from taking the heat of a point.
    if (dE > 0 && dEA > 0) W_[k] = std::max(dE / dEA, kAreaFloor * A_lumped[k]);
    q_[k] = dE > 0 ? beta_ * dE / (dt * W_[k]) : 0.0;
    contact_flag_[k] = st[s] != 0;
  }
  heat_->set_node_area(W_.data());
  heat_->set_forcing(q_.data(), contact_flag_.data());
  heat_->advance_to(t);
  const double* Ts = heat_->surface_temperature();
  for (int k = 0; k < n_owned_; ++k) T_node[mesh_node_[k]] = Ts[k];
  t_last_ = t;
  ++syncs_;
  const thermal::ThermalEnergy en = heat_->energy();
  double v[4] = {dE_sum, en.stored - en.stored_initial, en.convection + en.bulk, en.input};
  MPI_Allreduce(MPI_IN_PLACE, v, 4, MPI_DOUBLE, MPI_SUM, comm_);
  totals_.dissipation += v[0];
  // coupling lag: relative change of the total frictional power from one interval to the next
  const double P = v[0] / dt;
  // (from the interval after the first with power: the start of sliding is not a lag)
  if (syncs_ > 1 && P_last_ > 0) {
    const double lag = std::abs(P - P_last_) / std::max(P, P_last_);
    max_lag_ = std::max(max_lag_, lag);
    sum_lag_ += lag;
    ++n_lag_;
  }
  P_last_ = P;
  totals_.heat_into_body = v[1];
  totals_.losses = v[2];
  totals_.input = v[3];
  totals_.heat_to_road = (1.0 - beta_) * totals_.dissipation;
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
}

void ThermalCoupling::export_nodes(double* local, int num_local) const {
  const int nc = node_components();
  std::fill(local, local + static_cast<std::size_t>(nc) * num_local, 0.0);
  for (int k = 0; k < n_owned_; ++k) {
    double* o = local + static_cast<std::size_t>(nc) * mesh_node_[k];
    o[0] = last_E_[k], o[1] = last_EA_[k], o[2] = W_[k];
    heat_->save_node_state(k, o + 3);
  }
}

std::vector<double> ThermalCoupling::scalars() const {
  return {heat_->time(),
          t_last_,
          double(syncs_),
          P_last_,
          max_lag_,
          sum_lag_,
          double(n_lag_),
          totals_.dissipation,
          totals_.heat_into_body,
          totals_.heat_to_road,
          totals_.losses,
          totals_.input,
          wall_};
}

void ThermalCoupling::import_state(const double* local, const std::vector<double>& b,
                                   const std::array<double, 5>& banks, double* T_node) {
  if (b.size() != 13) throw std::runtime_error("checkpoint: thermal scalars: expected 13 values");
  const int nc = node_components();
  for (int k = 0; k < n_owned_; ++k) {
    const double* in = local + static_cast<std::size_t>(nc) * mesh_node_[k];
    last_E_[k] = in[0], last_EA_[k] = in[1], W_[k] = in[2];
    heat_->load_node_state(k, in + 3);
  }
  t_last_ = b[1];
  syncs_ = static_cast<long>(b[2]);
  P_last_ = b[3];
  max_lag_ = b[4];
  sum_lag_ = b[5];
  n_lag_ = static_cast<long>(b[6]);
  totals_ = {b[7], b[8], b[9], b[10], b[11]};
  wall_ = b[12];
  heat_->finish_load(b[0], banks);
  const double* Ts = heat_->surface_temperature();
  for (int k = 0; k < n_owned_; ++k) T_node[mesh_node_[k]] = Ts[k];
}

Json ThermalCoupling::stats() const {
  const thermal::CvodeStats s = heat_->stats();
  const ThermalTotals& T = totals_;
  const double closure =
      T.dissipation > 0
          ? (T.dissipation - T.heat_into_body - T.heat_to_road - T.losses) / T.dissipation
          : 0.0;
  return Json{{"linear_solver", thermal::to_string(s.solver)},
              {"beta", beta_},
              {"syncs", syncs_},
              {"cvode_steps", s.steps},
              {"rhs_evals", s.rhs_evals},
              {"jac_evals", s.jac_evals},
              {"lin_setups", s.lin_setups},
              {"lin_iters", s.lin_iters},
              {"prec_evals", s.prec_evals},
              {"err_test_fails", s.err_test_fails},
              {"nonlin_iters", s.nonlin_iters},
              {"nonlin_conv_fails", s.nonlin_conv_fails},
              {"last_order", s.last_order},
              {"last_step_s", s.last_step},
              {"est_local_error", s.est_local_error},
              {"wall_time_s", wall_},
              {"dissipation_J", T.dissipation},
              {"heat_into_body_J", T.heat_into_body},
              {"heat_to_road_J", T.heat_to_road},
              {"losses_J", T.losses},
              {"closure_error", closure},
              {"coupling_lag", n_lag_ > 0 ? Json(sum_lag_ / n_lag_) : Json()},
              {"coupling_lag_max", n_lag_ > 0 ? Json(max_lag_) : Json()}};
}

}  // namespace grip
