#include "parallel/partition.hpp"

#include <algorithm>
#include <numeric>

namespace grip {

namespace {

void bisect(std::vector<int>& ids, int begin, int end, int part0, int nparts,
            const std::vector<double>& centroid, std::vector<int>& owner) {
  if (nparts == 1) {
    for (int i = begin; i < end; ++i) owner[ids[i]] = part0;
    return;
  }
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int i = begin; i < end; ++i)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], centroid[3 * ids[i] + d]);
      hi[d] = std::max(hi[d], centroid[3 * ids[i] + d]);
    }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (hi[d] - lo[d] > hi[axis] - lo[axis]) axis = d;
  const int left_parts = nparts / 2;
  const int mid = begin + static_cast<int>((long long)(end - begin) * left_parts / nparts);
  // ties broken by element id so that the split is the same on every rank
  std::nth_element(ids.begin() + begin, ids.begin() + mid, ids.begin() + end, [&](int a, int b) {
    const double ca = centroid[3 * a + axis], cb = centroid[3 * b + axis];
    return ca < cb || (ca == cb && a < b);
  });
  bisect(ids, begin, mid, part0, left_parts, centroid, owner);
  bisect(ids, mid, end, part0 + left_parts, nparts - left_parts, centroid, owner);
}

}  // namespace

std::vector<int> partition_elements_rcb(const Mesh& mesh, int num_parts) {
  const int ne = mesh.num_elements();
  std::vector<double> c(3 * size_t(ne), 0.0);
  for (int e = 0; e < ne; ++e)
    for (int a = 0; a < 8; ++a)
      for (int d = 0; d < 3; ++d) c[3 * e + d] += mesh.x0[3 * mesh.hex[e][a] + d] / 8;
  std::vector<int> ids(ne), owner(ne, 0);
  std::iota(ids.begin(), ids.end(), 0);
  if (num_parts > 1) bisect(ids, 0, ne, 0, num_parts, c, owner);
  return owner;
}

LocalMesh distribute(const Mesh& mesh, int rank, int num_ranks) {
  LocalMesh lm;
  lm.rank = rank;
  lm.num_ranks = num_ranks;
  lm.global_nodes = mesh.num_nodes();
  lm.global_elements = mesh.num_elements();
  const std::vector<int> eowner = partition_elements_rcb(mesh, num_ranks);
  const int nn = mesh.num_nodes();
  std::vector<int> nowner(nn, num_ranks);
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int a : mesh.hex[e]) nowner[a] = std::min(nowner[a], eowner[e]);
  // local nodes: owned ones (in global order), then ghosts (in global order)
  std::vector<char> used(nn, 0);
  for (int e = 0; e < mesh.num_elements(); ++e)
    if (eowner[e] == rank)
      for (int a : mesh.hex[e]) used[a] = 1;
  // nodes of no element (a mesh file's stray points) belong to rank 0, so that on one rank the
  // local numbering is the global one (the output writes every node)
  for (int g = 0; g < nn; ++g)
    if (nowner[g] == num_ranks) {
      nowner[g] = 0;
      if (rank == 0) used[g] = 1;
    }
  std::vector<int> local(nn, -1);
  for (int pass = 0; pass < 2; ++pass)
    for (int g = 0; g < nn; ++g)
      if (used[g] && ((nowner[g] == rank) == (pass == 0))) {
        local[g] = static_cast<int>(lm.node_gid.size());
        lm.node_gid.push_back(g);
        if (pass == 0) lm.num_owned++;
      }
  // interface: owned nodes that another rank's elements use, then the ghosts
  {
    std::vector<char> other(nn, 0);
    for (int e = 0; e < mesh.num_elements(); ++e)
      if (eowner[e] != rank)
        for (int a : mesh.hex[e]) other[a] = 1;
    for (int i = 0; i < lm.num_owned; ++i)
      if (other[lm.node_gid[i]]) lm.interface.push_back(i);
    for (int i = lm.num_owned; i < static_cast<int>(lm.node_gid.size()); ++i)
      lm.interface.push_back(i);
  }
  lm.x0.resize(3 * lm.node_gid.size());
  for (size_t i = 0; i < lm.node_gid.size(); ++i)
    for (int d = 0; d < 3; ++d) lm.x0[3 * i + d] = mesh.x0[3 * lm.node_gid[i] + d];
  std::vector<int> elocal(mesh.num_elements(), -1);
  for (int e = 0; e < mesh.num_elements(); ++e)
    if (eowner[e] == rank) {
      elocal[e] = static_cast<int>(lm.hex.size());
      std::array<int, 8> h;
      for (int a = 0; a < 8; ++a) h[a] = local[mesh.hex[e][a]];
      lm.hex.push_back(h);
      lm.elem_gid.push_back(e);
    }
  for (const auto& [name, nodes] : mesh.node_sets) {
    auto& out = lm.node_sets[name];
    for (int g : nodes)
      if (local[g] >= 0) out.push_back(local[g]);
  }
  for (const auto& [name, s] : mesh.surfaces) {
    QuadSurface& out = lm.surfaces[name];
    for (size_t f = 0; f < s.faces.size(); ++f)
      if (elocal[s.elements[f]] >= 0) {
        std::array<int, 4> q;
        for (int a = 0; a < 4; ++a) q[a] = local[s.faces[f][a]];
        out.faces.push_back(q);
        out.elements.push_back(elocal[s.elements[f]]);
      }
  }
  return lm;
}

}  // namespace grip
