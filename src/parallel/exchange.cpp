#include "parallel/exchange.hpp"

#include <mpi.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <algorithm>
#include <cmath>

namespace grip {

using LO = int;
using GO = long long;
using Map = Tpetra::Map<LO, GO>;

namespace {
// Gathers to rank 0 (output, checkpoints) by MPI_Gatherv of each rank's owned rows: rank 0
// keeps the global ids of the rows it receives, rank by rank (N ids, not a Tpetra map of N
// global ids with its hash table and an Import: 9 MB on 2 ranks for 35 k nodes, measured).
struct RootGather {
  std::vector<int> counts, displs;  // rows per rank and their offsets (rank 0)
  std::vector<int> gid;             // global id of each received row (rank 0)
  int rows = 0;                     // this rank's rows: its first `rows` local entries
};

// One neighbour rank of the ghost exchange: the local nodes whose values go to it and come
// from it, each list in increasing global id, so that both sides agree on the order.
struct Neighbour {
  int rank = 0;
  std::vector<int> owned;          // this rank's owned nodes the neighbour holds as ghosts
  std::vector<int> ghosts;         // this rank's ghosts the neighbour owns
  std::vector<double> send, recv;  // message buffers, kept between calls
};
}  // namespace

struct NodeExchange::Impl {
  Teuchos::RCP<const Teuchos::Comm<int>> comm;
  int num_owned = 0, num_local = 0, num_elems = 0;
  std::vector<Neighbour> nbr;         // in increasing rank
  std::vector<MPI_Request> requests;  // receives, then sends: 2 per neighbour
  std::vector<double> reduce_buffer;
  RootGather root_nodes, root_elems;
  MPI_Comm raw_comm = MPI_COMM_SELF;
  // sum_and_max's reduction and its block type (rebuilt when the block size changes)
  MPI_Op sum_max_op = MPI_OP_NULL;
  MPI_Datatype sum_max_type = MPI_DATATYPE_NULL;
  int sum_max_type_size = 0;

  ~Impl() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized) return;
    if (sum_max_type_size > 0) MPI_Type_free(&sum_max_type);
    if (sum_max_op != MPI_OP_NULL) MPI_Op_free(&sum_max_op);
  }

  // One message each way per neighbour: to_ghosts sends the owned rows the neighbour holds as
  // ghosts (else the ghost rows it owns), node by node the components of the first array, then
  // of the second, ...; the neighbour's message is handed to unpack(neighbour, message), the
  // neighbours in increasing rank (a fixed order of the sums on the owners). No allocation once
  // the buffers have grown to the largest message.
  template <class Unpack>
  void transfer(bool to_ghosts, std::initializer_list<double*> arrays, int nc, Unpack unpack) {
    const int nb = static_cast<int>(nbr.size());
    const size_t width = arrays.size() * size_t(nc);
    for (int k = 0; k < nb; ++k) {
      Neighbour& n = nbr[k];
      n.recv.resize((to_ghosts ? n.ghosts : n.owned).size() * width);
      MPI_Irecv(n.recv.data(), static_cast<int>(n.recv.size()), MPI_DOUBLE, n.rank, 0, raw_comm,
                &requests[k]);
    }
    for (int k = 0; k < nb; ++k) {
      Neighbour& n = nbr[k];
      const std::vector<int>& out = to_ghosts ? n.owned : n.ghosts;
      n.send.resize(out.size() * width);
      double* b = n.send.data();
      for (int i : out)
        for (const double* a : arrays)
          for (int c = 0; c < nc; ++c) *b++ = a[size_t(nc) * i + c];
      MPI_Isend(n.send.data(), static_cast<int>(n.send.size()), MPI_DOUBLE, n.rank, 0, raw_comm,
                &requests[nb + k]);
    }
    MPI_Waitall(nb, requests.data(), MPI_STATUSES_IGNORE);
    for (int k = 0; k < nb; ++k) unpack(nbr[k], nbr[k].recv.data());
    MPI_Waitall(nb, requests.data() + nb, MPI_STATUSES_IGNORE);
  }
};

namespace {
Teuchos::RCP<const Teuchos::Comm<int>> make_comm(bool serial) {
  if (serial) return Teuchos::rcp(new Teuchos::SerialComm<int>());
  return Tpetra::getDefaultComm();
}
}  // namespace

std::pair<int, int> NodeExchange::rank_and_size(bool serial) {
  auto c = make_comm(serial);
  return {c->getRank(), c->getSize()};
}

NodeExchange::NodeExchange(const LocalMesh& mesh, bool serial) : impl_(new Impl) {
  auto& m = *impl_;
  m.comm = make_comm(serial);
  rank_ = m.comm->getRank();
  size_ = m.comm->getSize();
  m.num_owned = mesh.num_owned;
  m.num_local = mesh.num_local();
  m.num_elems = static_cast<int>(mesh.elem_gid.size());
  if (size_ == 1) return;
  m.raw_comm =
      *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(m.comm, true)->getRawMpiComm();
  // Who needs what, from Tpetra: the map of the owned interface nodes (owned nodes that are
  // ghosts elsewhere) names each ghost's owner, and the Import from it to the interface nodes
  // (owned + ghosts) lists which owned rows go to which rank. The values then move by one
  // MPI message per neighbour and direction (pack, Isend/Irecv, unpack): only the partition
  // boundary is copied, with no per-call setup.
  const auto inv = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  const std::vector<int>& iface = mesh.interface;  // owned interface nodes first, then ghosts
  int n_owned_iface = 0;
  for (int i : iface) n_owned_iface += i < mesh.num_owned;
  std::vector<GO> gid;
  for (int i : iface) gid.push_back(mesh.node_gid[i]);
  auto owned = Teuchos::rcp(
      new Map(inv, Teuchos::ArrayView<const GO>(gid.data(), n_owned_iface), 0, m.comm));
  auto overlap = Teuchos::rcp(new Map(inv, Teuchos::ArrayView<const GO>(gid), 0, m.comm));
  Tpetra::Import<LO, GO> import(owned, overlap);
  std::vector<std::pair<int, int>> to_send, to_recv;  // (rank, local node)
  const auto exp_lid = import.getExportLIDs();
  const auto exp_pid = import.getExportPIDs();
  for (size_t k = 0; k < size_t(exp_lid.size()); ++k)
    to_send.emplace_back(exp_pid[k], iface[exp_lid[k]]);
  const int n_ghost = static_cast<int>(iface.size()) - n_owned_iface;
  std::vector<GO> ghost_gid(gid.begin() + n_owned_iface, gid.end());
  std::vector<int> ghost_pid(n_ghost);
  owned->getRemoteIndexList(Teuchos::ArrayView<const GO>(ghost_gid),
                            Teuchos::ArrayView<int>(ghost_pid));
  for (int k = 0; k < n_ghost; ++k) to_recv.emplace_back(ghost_pid[k], iface[n_owned_iface + k]);
  auto by_rank_then_gid = [&](const std::pair<int, int>& a, const std::pair<int, int>& b) {
    return a.first != b.first ? a.first < b.first
                              : mesh.node_gid[a.second] < mesh.node_gid[b.second];
  };
  std::sort(to_send.begin(), to_send.end(), by_rank_then_gid);
  std::sort(to_recv.begin(), to_recv.end(), by_rank_then_gid);
  auto neighbour = [&](int rank) -> Neighbour& {
    auto it = std::lower_bound(m.nbr.begin(), m.nbr.end(), rank,
                               [](const Neighbour& n, int r) { return n.rank < r; });
    if (it == m.nbr.end() || it->rank != rank) {
      it = m.nbr.insert(it, Neighbour{});
      it->rank = rank;
    }
    return *it;
  };
  for (const auto& [r, i] : to_send) neighbour(r).owned.push_back(i);
  for (const auto& [r, i] : to_recv) neighbour(r).ghosts.push_back(i);
  m.requests.resize(2 * m.nbr.size());

  auto setup_root = [&](RootGather& g, const std::vector<long long>& gids, int rows) {
    g.rows = rows;
    if (rank_ == 0) g.counts.resize(size_);
    MPI_Gather(&rows, 1, MPI_INT, g.counts.data(), 1, MPI_INT, 0, m.raw_comm);
    int total = 0;
    if (rank_ == 0) {
      g.displs.resize(size_);
      for (int p = 0; p < size_; ++p) g.displs[p] = total, total += g.counts[p];
      g.gid.resize(total);
    }
    std::vector<int> mine(gids.begin(), gids.begin() + rows);
    MPI_Gatherv(mine.data(), rows, MPI_INT, g.gid.data(), g.counts.data(), g.displs.data(), MPI_INT,
                0, m.raw_comm);
  };
  setup_root(m.root_nodes, mesh.node_gid, mesh.num_owned);
  setup_root(m.root_elems, mesh.elem_gid, m.num_elems);
}

NodeExchange::~NodeExchange() = default;

void NodeExchange::sum_to_owned(double* data, int nc) {
  if (size_ == 1) return;
  // the ghosts' contributions go to their owners and are added there
  impl_->transfer(false, {data}, nc, [&](const Neighbour& n, const double* msg) {
    for (int i : n.owned)
      for (int c = 0; c < nc; ++c) data[size_t(nc) * i + c] += *msg++;
  });
}

void NodeExchange::owned_to_ghosts(double* data, int nc) {
  owned_to_ghosts({data}, nc);
}

void NodeExchange::owned_to_ghosts(std::initializer_list<double*> arrays, int nc) {
  if (size_ == 1) return;
  impl_->transfer(true, arrays, nc, [&](const Neighbour& n, const double* msg) {
    for (int i : n.ghosts)
      for (double* a : arrays)
        for (int c = 0; c < nc; ++c) a[size_t(nc) * i + c] = *msg++;
  });
}

namespace {
// Rank 0 gets out[gid][nc] from every rank's first g.rows rows of data (in global order).
void gather_rows(const RootGather& g, MPI_Comm comm, int rank, int size, const double* data, int nc,
                 std::vector<double>& out) {
  std::vector<int> counts, displs;
  std::vector<double> recv;
  if (rank == 0) {
    counts.resize(size);
    displs.resize(size);
    for (int p = 0; p < size; ++p) counts[p] = nc * g.counts[p], displs[p] = nc * g.displs[p];
    recv.resize(size_t(nc) * g.gid.size());
  }
  MPI_Gatherv(data, nc * g.rows, MPI_DOUBLE, recv.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, comm);
  out.assign(size_t(nc) * g.gid.size(), 0.0);
  for (size_t k = 0; k < g.gid.size(); ++k)
    for (int c = 0; c < nc; ++c) out[size_t(nc) * g.gid[k] + c] = recv[size_t(nc) * k + c];
}
}  // namespace

const double* NodeExchange::gather_nodes(const double* data, int nc, std::vector<double>& out) {
  if (size_ == 1) return data;
  gather_rows(impl_->root_nodes, impl_->raw_comm, rank_, size_, data, nc, out);
  return out.data();
}

const double* NodeExchange::gather_elements(const double* data, int nc, std::vector<double>& out) {
  if (size_ == 1) return data;
  gather_rows(impl_->root_elems, impl_->raw_comm, rank_, size_, data, nc, out);
  return out.data();
}

namespace {
// The reduction of sum_and_max: each element is one contiguous block [ns, ns sums, maxima], the
// block size from the datatype (a block is never split between calls).
void sum_then_max(void* in, void* inout, int* len, MPI_Datatype* type) {
  int bytes = 0;
  MPI_Type_size(*type, &bytes);
  const int n = bytes / static_cast<int>(sizeof(double));
  for (int e = 0; e < *len; ++e) {
    const double* a = static_cast<const double*>(in) + size_t(e) * n;
    double* b = static_cast<double*>(inout) + size_t(e) * n;
    const int ns = static_cast<int>(a[0]);
    for (int i = 1; i <= ns; ++i) b[i] += a[i];
    // a NaN on any rank stays NaN (the callers' finiteness checks see it on every rank)
    for (int i = ns + 1; i < n; ++i)
      if (std::isnan(a[i]) || a[i] > b[i]) b[i] = a[i];
  }
}
}  // namespace

void NodeExchange::sum_and_max(double* sums, int ns, double* maxima, int nm) const {
  if (size_ == 1) return;
  auto& m = *impl_;
  const int n = 1 + ns + nm;
  auto& buf = m.reduce_buffer;
  buf.resize(2 * size_t(n));
  double* in = buf.data();
  double* out = buf.data() + n;
  in[0] = ns;
  std::copy(sums, sums + ns, in + 1);
  std::copy(maxima, maxima + nm, in + 1 + ns);
  if (m.sum_max_type_size != n) {
    if (m.sum_max_type_size > 0) MPI_Type_free(&m.sum_max_type);
    MPI_Type_contiguous(n, MPI_DOUBLE, &m.sum_max_type);
    MPI_Type_commit(&m.sum_max_type);
    m.sum_max_type_size = n;
  }
  if (m.sum_max_op == MPI_OP_NULL) MPI_Op_create(&sum_then_max, 1, &m.sum_max_op);
  MPI_Allreduce(in, out, 1, m.sum_max_type, m.sum_max_op, m.raw_comm);
  std::copy(out + 1, out + 1 + ns, sums);
  std::copy(out + 1 + ns, out + n, maxima);
}

void NodeExchange::sum(double* v, int n) const {
  if (size_ == 1) return;
  auto& in = impl_->reduce_buffer;  // reused: reductions run every step
  in.assign(v, v + n);
  Teuchos::reduceAll(*impl_->comm, Teuchos::REDUCE_SUM, n, in.data(), v);
}
void NodeExchange::max(double* v, int n) const {
  if (size_ == 1) return;
  auto& in = impl_->reduce_buffer;
  in.assign(v, v + n);
  Teuchos::reduceAll(*impl_->comm, Teuchos::REDUCE_MAX, n, in.data(), v);
}
void NodeExchange::min(double* v, int n) const {
  if (size_ == 1) return;
  auto& in = impl_->reduce_buffer;
  in.assign(v, v + n);
  Teuchos::reduceAll(*impl_->comm, Teuchos::REDUCE_MIN, n, in.data(), v);
}

}  // namespace grip
