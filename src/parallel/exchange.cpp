#include "parallel/exchange.hpp"

#include <mpi.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_Export.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <algorithm>
#include <map>
#include <numeric>

namespace grip {

using LO = int;
using GO = long long;
using Map = Tpetra::Map<LO, GO>;
using MV = Tpetra::MultiVector<double, LO, GO>;

namespace {
// Gathers to rank 0 (output, checkpoints) by MPI_Gatherv of each rank's owned rows: rank 0
// keeps the global ids of the rows it receives, rank by rank (N ids, not a Tpetra map of N
// global ids with its hash table and an Import: 9 MB on 2 ranks for 35 k nodes, measured).
struct RootGather {
  std::vector<int> counts, displs;  // rows per rank and their offsets (rank 0)
  std::vector<int> gid;             // global id of each received row (rank 0)
  int rows = 0;                     // this rank's rows: its first `rows` local entries
};
}  // namespace

struct NodeExchange::Impl {
  Teuchos::RCP<const Teuchos::Comm<int>> comm;
  // owned/overlap: the interface nodes only (owned-shared, and owned-shared + ghosts)
  Teuchos::RCP<const Map> owned, overlap;
  Teuchos::RCP<Tpetra::Import<LO, GO>> import_ghosts;
  Teuchos::RCP<Tpetra::Export<LO, GO>> export_owned;
  std::map<int, Teuchos::RCP<MV>> owned_mv, overlap_mv;  // by component count
  int num_owned = 0, num_local = 0, num_elems = 0;
  std::vector<int> iface;  // local ids: owned-shared first (n_iface_owned of them), then ghosts
  int n_iface_owned = 0;
  std::vector<double> reduce_buffer;
  RootGather root_nodes, root_elems;
  MPI_Comm raw_comm = MPI_COMM_SELF;

  MV& owned_vec(int nc) {
    auto& p = owned_mv[nc];
    if (p.is_null()) p = Teuchos::rcp(new MV(owned, nc));
    return *p;
  }
  MV& overlap_vec(int nc) {
    auto& p = overlap_mv[nc];
    if (p.is_null()) p = Teuchos::rcp(new MV(overlap, nc));
    return *p;
  }
};

namespace {
// [n][nc] row-major local entries `ids` <-> Tpetra's column-major view (entry k of the view is
// local node ids[k])
void copy_in(MV& mv, const double* data, const int* ids, int n, int nc) {
  auto v = mv.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < nc; ++c) v(k, c) = data[size_t(nc) * (ids ? ids[k] : k) + c];
}
void copy_out(MV& mv, double* data, const int* ids, int n, int nc) {
  auto v = mv.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < nc; ++c) data[size_t(nc) * (ids ? ids[k] : k) + c] = v(k, c);
}
}  // namespace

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
  const auto inv = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  // Only interface nodes take part in the ghost exchange: an owned node no other rank uses
  // keeps its value, so the per-step copies are over the partition boundary, not the mesh.
  m.iface = mesh.interface;
  for (int i : m.iface) m.n_iface_owned += i < mesh.num_owned;
  std::vector<GO> iface_gid;
  for (int i : m.iface) iface_gid.push_back(mesh.node_gid[i]);
  m.owned = Teuchos::rcp(
      new Map(inv, Teuchos::ArrayView<const GO>(iface_gid.data(), m.n_iface_owned), 0, m.comm));
  m.overlap = Teuchos::rcp(new Map(inv, Teuchos::ArrayView<const GO>(iface_gid), 0, m.comm));
  m.import_ghosts = Teuchos::rcp(new Tpetra::Import<LO, GO>(m.owned, m.overlap));
  m.export_owned = Teuchos::rcp(new Tpetra::Export<LO, GO>(m.overlap, m.owned));
  m.raw_comm =
      *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(m.comm, true)->getRawMpiComm();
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
  auto& m = *impl_;
  MV& ov = m.overlap_vec(nc);
  MV& ow = m.owned_vec(nc);
  const int n = static_cast<int>(m.iface.size());
  copy_in(ov, data, m.iface.data(), n, nc);
  ow.putScalar(0.0);
  ow.doExport(ov, *m.export_owned, Tpetra::ADD);
  copy_out(ow, data, m.iface.data(), m.n_iface_owned, nc);
}

void NodeExchange::owned_to_ghosts(double* data, int nc) {
  owned_to_ghosts({data}, nc);
}

void NodeExchange::owned_to_ghosts(std::initializer_list<double*> arrays, int nc) {
  if (size_ == 1) return;
  auto& m = *impl_;
  const int na = static_cast<int>(arrays.size());
  MV& ov = m.overlap_vec(na * nc);
  MV& ow = m.owned_vec(na * nc);
  const int n = static_cast<int>(m.iface.size()), no = m.n_iface_owned;
  {
    auto v = ow.getLocalViewHost(Tpetra::Access::OverwriteAll);
    int col = 0;
    for (const double* a : arrays) {
      for (int k = 0; k < no; ++k)
        for (int c = 0; c < nc; ++c) v(k, col + c) = a[size_t(nc) * m.iface[k] + c];
      col += nc;
    }
  }
  ov.doImport(ow, *m.import_ghosts, Tpetra::INSERT);
  // the ghosts are the overlap map's rows no .. n-1 (rows 0 .. no-1 are the owned shared nodes;
  // a rank with both is one in the middle of 3 or more)
  auto v = ov.getLocalViewHost(Tpetra::Access::ReadOnly);
  int col = 0;
  for (double* a : arrays) {
    for (int k = no; k < n; ++k)
      for (int c = 0; c < nc; ++c) a[size_t(nc) * m.iface[k] + c] = v(k, col + c);
    col += nc;
  }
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
