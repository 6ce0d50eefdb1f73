// src/parallel — how the mesh is spread over MPI ranks. partition.hpp: elements split by
// recursive coordinate bisection of their centroids, nodes owned by the lowest rank that uses
// them, local numbering with owned nodes first and ghosts after. exchange.hpp: the exchange
// (set up with Tpetra, run by MPI messages) that sums forces onto owners and copies owned
// values to ghosts.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"

namespace grip {

/// The part of the mesh one rank works on.
struct LocalMesh {
  int rank = 0, num_ranks = 1;
  int num_owned = 0;                    ///< local nodes [0, num_owned) are owned
  std::vector<long long> node_gid;      ///< local node -> global node
  std::vector<double> x0;               ///< [local node][3]
  std::vector<std::array<int, 8>> hex;  ///< local elements, local node ids
  std::vector<long long> elem_gid;      ///< local element -> global element
  /// local nodes shared with another rank: the owned ones that are ghosts elsewhere, then all
  /// ghosts (the only entries the exchange moves)
  std::vector<int> interface;
  std::map<std::string, std::vector<int>> node_sets;  ///< local ids of the set's local nodes
  std::map<std::string, QuadSurface> surfaces;        ///< faces of local elements, local ids
  int global_nodes = 0, global_elements = 0;

  int num_local() const { return static_cast<int>(node_gid.size()); }
};

/// Element owner ranks by recursive coordinate bisection of element centroids (deterministic).
std::vector<int> partition_elements_rcb(const Mesh& mesh, int num_parts);

/// Extracts rank `rank`'s part of a mesh replicated on every rank.
LocalMesh distribute(const Mesh& mesh, int rank, int num_ranks);

}  // namespace grip
