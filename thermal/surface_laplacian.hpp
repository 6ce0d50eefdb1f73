#pragma once
// Lateral conduction on the slave surface: the bilinear-quad finite-element Laplacian of the
// surface in its reference configuration, divided by the lumped nodal area,
//
//   (L T)_n = (1 / A_n) sum_m K_nm T_m,   K_nm = sum_quads int grad_s N_n . grad_s N_m dA,
//   A_n = sum_quads int N_n dA   (row sum of the consistent "mass"),
//
// with the surface gradient of the 3-D quad from its metric G = J^T J (J = dx/dxi, 3x2) and
// 2x2 Gauss points [Hughes, The Finite Element Method, 3.5]. Rows are this rank's owned nodes,
// columns local nodes (owned, then ghosts). K is symmetric with zero row sums, so
// sum_n A_n (L T)_n = 0: lateral conduction conserves energy exactly when weighted by A_n.
#include <vector>

namespace grip::thermal {

struct SurfaceLaplacian {
  int n_owned = 0;
  std::vector<int> row_ptr;   ///< n_owned + 1
  std::vector<int> col;       ///< local node of each entry, sorted per row, diagonal included
  std::vector<double> value;  ///< K_nm / A_n, 1/m^2
  std::vector<double> area;   ///< A_n, m^2, owned nodes
};

/// x: 3 coordinates per local node; quads: 4 local nodes per quad (counter-clockwise or
/// clockwise, the Laplacian does not depend on the orientation); every quad that touches an
/// owned node must be present. Throws InputError for a degenerate quad or an owned node that
/// no quad touches.
SurfaceLaplacian build_surface_laplacian(int n_local, int n_owned, const std::vector<double>& x,
                                         const std::vector<int>& quads);

/// Reverse Cuthill-McKee order of the owned-node graph of L (ghost columns ignored):
/// position[n] = new index of node n. Reduces the node bandwidth for the band solver.
std::vector<int> reverse_cuthill_mckee(const SurfaceLaplacian& L);

/// max |position[n] - position[m]| over the entries of L between owned nodes.
int node_bandwidth(const SurfaceLaplacian& L, const std::vector<int>& position);

}  // namespace grip::thermal
