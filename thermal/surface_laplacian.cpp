// Surface FE Laplacian of the slave quads: see surface_laplacian.hpp.
#include "thermal/surface_laplacian.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <string>

#include "common/error.hpp"

namespace grip::thermal {

SurfaceLaplacian build_surface_laplacian(int n_local, int n_owned, const std::vector<double>& x,
                                         const std::vector<int>& quads) {
  if (static_cast<int>(x.size()) != 3 * n_local)
    throw InputError("thermal: surface coordinates must hold 3 values per local node");
  if (quads.size() % 4 != 0) throw InputError("thermal: surface quads must hold 4 nodes each");
  const int n_quads = static_cast<int>(quads.size() / 4);

  // Element matrices first (triplets on owned rows), then one sort into CSR: construction
  // only, not the hot loop.
  struct Entry {
    int row, col;
    double k;
  };
  std::vector<Entry> entries;
  entries.reserve(16 * n_quads);
  SurfaceLaplacian L;
  L.n_owned = n_owned;
  L.area.assign(n_owned, 0.0);
  const double xi_a[4] = {-1, 1, 1, -1}, eta_a[4] = {-1, -1, 1, 1};
  const double g = 1.0 / std::sqrt(3.0);
  for (int e = 0; e < n_quads; ++e) {
    const int* nodes = &quads[4 * e];
    for (int a = 0; a < 4; ++a)
      if (nodes[a] < 0 || nodes[a] >= n_local)
        throw InputError("thermal: surface quad " + std::to_string(e) + " has a node outside " +
                         "the local nodes");
    double Ke[4][4] = {}, Ae[4] = {};
    for (int gp = 0; gp < 4; ++gp) {
      const double xi = xi_a[gp] * g, eta = eta_a[gp] * g;  // 2x2 Gauss, weights 1
      double dN[4][2], N[4];
      for (int a = 0; a < 4; ++a) {
        N[a] = 0.25 * (1 + xi_a[a] * xi) * (1 + eta_a[a] * eta);
        dN[a][0] = 0.25 * xi_a[a] * (1 + eta_a[a] * eta);
        dN[a][1] = 0.25 * eta_a[a] * (1 + xi_a[a] * xi);
      }
      double t1[3] = {0, 0, 0}, t2[3] = {0, 0, 0};  // dx/dxi, dx/deta
      for (int a = 0; a < 4; ++a)
        for (int d = 0; d < 3; ++d) {
          t1[d] += x[3 * nodes[a] + d] * dN[a][0];
          t2[d] += x[3 * nodes[a] + d] * dN[a][1];
        }
      const double g11 = t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2];
      const double g12 = t1[0] * t2[0] + t1[1] * t2[1] + t1[2] * t2[2];
      const double g22 = t2[0] * t2[0] + t2[1] * t2[1] + t2[2] * t2[2];
      const double detG = g11 * g22 - g12 * g12;
      if (!(detG > 1e-30 * (g11 * g22 + 1e-300)))
        throw InputError("thermal: surface quad " + std::to_string(e) + " is degenerate");
      const double dA = std::sqrt(detG);
      const double i11 = g22 / detG, i12 = -g12 / detG, i22 = g11 / detG;  // G^-1
      for (int a = 0; a < 4; ++a) {
        Ae[a] += N[a] * dA;
        for (int b = 0; b < 4; ++b)
          Ke[a][b] += (dN[a][0] * (i11 * dN[b][0] + i12 * dN[b][1]) +
                       dN[a][1] * (i12 * dN[b][0] + i22 * dN[b][1])) *
                      dA;
      }
    }
    for (int a = 0; a < 4; ++a) {
      if (nodes[a] >= n_owned) continue;
      L.area[nodes[a]] += Ae[a];
      for (int b = 0; b < 4; ++b) entries.push_back({nodes[a], nodes[b], Ke[a][b]});
    }
  }
  for (int n = 0; n < n_owned; ++n) {
    if (!(L.area[n] > 0))
      throw InputError("thermal: surface node " + std::to_string(n) + " belongs to no quad");
    entries.push_back({n, n, 0.0});  // the diagonal is always in the pattern
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.row != b.row ? a.row < b.row : a.col < b.col;
  });
  L.row_ptr.assign(n_owned + 1, 0);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& en = entries[i];
    if (i > 0 && entries[i - 1].row == en.row && entries[i - 1].col == en.col) {
      L.value.back() += en.k;
      continue;
    }
    L.col.push_back(en.col);
    L.value.push_back(en.k);
    ++L.row_ptr[en.row + 1];
  }
  for (int n = 0; n < n_owned; ++n) L.row_ptr[n + 1] += L.row_ptr[n];
  for (int n = 0; n < n_owned; ++n)
    for (int p = L.row_ptr[n]; p < L.row_ptr[n + 1]; ++p) L.value[p] /= L.area[n];
  return L;
}

std::vector<int> reverse_cuthill_mckee(const SurfaceLaplacian& L) {
  const int n = L.n_owned;
  auto degree = [&](int v) { return L.row_ptr[v + 1] - L.row_ptr[v]; };
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  std::vector<int> nb;
  while (static_cast<int>(order.size()) < n) {
    int start = -1;  // an unvisited node of minimum degree (a peripheral-node heuristic)
    for (int v = 0; v < n; ++v)
      if (!seen[v] && (start < 0 || degree(v) < degree(start))) start = v;
    std::deque<int> queue{start};
    seen[start] = 1;
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      order.push_back(v);
      nb.clear();
      for (int p = L.row_ptr[v]; p < L.row_ptr[v + 1]; ++p) {
        const int m = L.col[p];
        if (m < n && !seen[m]) {
          seen[m] = 1;
          nb.push_back(m);
        }
      }
      std::sort(nb.begin(), nb.end(), [&](int a, int b) { return degree(a) < degree(b); });
      for (int m : nb) queue.push_back(m);
    }
  }
  std::vector<int> position(n);
  for (int i = 0; i < n; ++i) position[order[n - 1 - i]] = i;
  return position;
}

int node_bandwidth(const SurfaceLaplacian& L, const std::vector<int>& position) {
  int b = 0;
  for (int v = 0; v < L.n_owned; ++v)
    for (int p = L.row_ptr[v]; p < L.row_ptr[v + 1]; ++p)
      if (L.col[p] < L.n_owned) b = std::max(b, std::abs(position[v] - position[L.col[p]]));
  return b;
}

}  // namespace grip::thermal
