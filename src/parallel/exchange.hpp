#pragma once
// NodeExchange: the ghost exchange between ranks. Set up with Tpetra (a map of the owned
// interface nodes names each ghost's owner, an Import lists which owned values each rank
// needs); each step's values then move by one MPI message per neighbour and direction:
// sum_to_owned adds the ghosts' entries (forces, masses) to their owners, owned_to_ghosts
// copies the owners' values (positions, velocities) to the ghosts. The gathers to rank 0
// (output) are MPI_Gatherv calls. Tpetra and MPI live only in exchange.cpp; callers pass flat
// [local node][ncomp] arrays. On one rank every call is a no-op (no copies).
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

#include "parallel/partition.hpp"

namespace grip {

class NodeExchange {
 public:
  /// serial: use a communicator of this process alone (a 1-rank reference inside an MPI job).
  NodeExchange(const LocalMesh& mesh, bool serial);
  /// Rank and size of the communicator NodeExchange(…, serial) will use.
  static std::pair<int, int> rank_and_size(bool serial);
  ~NodeExchange();
  NodeExchange(const NodeExchange&) = delete;
  NodeExchange& operator=(const NodeExchange&) = delete;

  /// Owned entries become the sum over all ranks' contributions; ghost entries are left as is.
  void sum_to_owned(double* data, int ncomp);
  /// Ghost entries get their owner's values.
  void owned_to_ghosts(double* data, int ncomp);
  /// The same for several arrays of ncomp components in one exchange (u and v each step).
  void owned_to_ghosts(std::initializer_list<double*> arrays, int ncomp);
  /// Rank 0 gets [global node][ncomp] in global order: on one rank `data` itself (local order
  /// is global order there), otherwise `buffer`, filled (other ranks get an empty buffer).
  const double* gather_nodes(const double* data, int ncomp, std::vector<double>& buffer);
  /// The same for [global element][ncomp] (elements are not shared: each rank owns its own).
  const double* gather_elements(const double* data, int ncomp, std::vector<double>& buffer);

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Reductions over all ranks (in place).
  void sum(double* values, int n) const;
  void max(double* values, int n) const;
  /// sum(sums, ns) and max(maxima, nm) in one reduction (one synchronisation of the ranks).
  void sum_and_max(double* sums, int ns, double* maxima, int nm) const;
  void min(double* values, int n) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rank_ = 0, size_ = 1;
};

}  // namespace grip
