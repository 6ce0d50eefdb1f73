#include "mesh/mesh.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "fmt/format.h"

namespace grip {

const int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

void add_surface_node_sets(Mesh& mesh) {
  // `all`: every node (a body of the whole mesh), unless the mesh names a set so
  if (!mesh.node_sets.count("all")) {
    std::vector<int> every(mesh.num_nodes());
    for (int i = 0; i < mesh.num_nodes(); ++i) every[i] = i;
    mesh.node_sets["all"] = std::move(every);
  }
  for (const auto& [name, surface] : mesh.surfaces) {
    if (mesh.node_sets.count(name)) continue;
    std::vector<int> nodes;
    for (const auto& f : surface.faces) nodes.insert(nodes.end(), f.begin(), f.end());
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    mesh.node_sets[name] = std::move(nodes);
  }
}

std::string Mesh::element_name(int e) const {
  if (e >= 0 && static_cast<size_t>(e) < element_tags.size())
    return fmt::format("element {} of the mesh file (grip's {})", element_tags[e], e);
  return fmt::format("element {}", e);
}

void check_mesh(const Mesh& mesh, const std::string& source) {
  // The Jacobian determinant at each corner is the triple product of its three edges; all eight
  // positive is the usual validity test of a trilinear hex.
  static const int corner_edges[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                         {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  const double* X = mesh.x0.data();
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const auto& h = mesh.hex[e];
    for (int c = 0; c < 8; ++c) {
      double a[3][3];
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) a[k][d] = X[3 * h[corner_edges[c][k]] + d] - X[3 * h[c] + d];
      const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                         a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                         a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
      if (!(det > 0.0))
        throw InputError(
            fmt::format("{}: {} is inverted or degenerate at its corner {} "
                        "(check the node order: 0-3 bottom counter-clockwise)",
                        source, mesh.element_name(e), c));
    }
  }
}

namespace {

// Levels of n cells over [0, L], geometric with ratio last/first cell = grading.
std::vector<double> z_levels(double Lz, int nz, double grading) {
  std::vector<double> z(nz + 1, 0.0);
  const double q = nz > 1 ? std::pow(grading, 1.0 / (nz - 1)) : 1.0;
  double h = 1.0, sum = 0.0;
  std::vector<double> hs(nz);
  for (int k = 0; k < nz; ++k, h *= q) sum += (hs[k] = h);
  for (int k = 0; k < nz; ++k) z[k + 1] = z[k] + Lz * hs[k] / sum;
  z[nz] = Lz;
  return z;
}

// Structured block with x in [-w(z)/2, w(z)/2], y likewise, where the width interpolates
// linearly from the bottom size to the top size.
Mesh make_block(const std::array<double, 3>& size, const std::array<double, 2>& top,
                const std::array<int, 3>& cells, const std::array<double, 3>& grading) {
  const int nx = cells[0], ny = cells[1], nz = cells[2];
  Mesh m;
  const auto z = z_levels(size[2], nz, grading[2]);
  const auto fx = z_levels(1.0, nx, grading[0]), fy = z_levels(1.0, ny, grading[1]);
  auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  m.x0.resize(3 * (nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k) {
    const double s = z[k] / size[2];
    const double wx = (1 - s) * size[0] + s * top[0], wy = (1 - s) * size[1] + s * top[1];
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        double* p = &m.x0[3 * id(i, j, k)];
        p[0] = wx * (fx[i] - 0.5);
        p[1] = wy * (fy[j] - 0.5);
        p[2] = z[k];
      }
  }
  m.hex.reserve(nx * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hex.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                         id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                         id(i, j + 1, k + 1)});
  auto elem = [&](int i, int j, int k) { return i + nx * (j + ny * k); };
  auto add_faces = [&](const std::string& name, int local_face, auto&& cell_range) {
    QuadSurface& s = m.surfaces[name];
    cell_range([&](int e) {
      std::array<int, 4> f;
      for (int a = 0; a < 4; ++a) f[a] = m.hex[e][kHexFaces[local_face][a]];
      s.faces.push_back(f);
      s.elements.push_back(e);
    });
  };
  add_faces("bottom", 0, [&](auto&& add) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) add(elem(i, j, 0));
  });
  add_faces("top", 1, [&](auto&& add) {
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) add(elem(i, j, nz - 1));
  });
  add_faces("ymin", 2, [&](auto&& add) {
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) add(elem(i, 0, k));
  });
  add_faces("xmax", 3, [&](auto&& add) {
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) add(elem(nx - 1, j, k));
  });
  add_faces("ymax", 4, [&](auto&& add) {
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < nx; ++i) add(elem(i, ny - 1, k));
  });
  add_faces("xmin", 5, [&](auto&& add) {
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) add(elem(0, j, k));
  });
  QuadSurface& sides = m.surfaces["sides"];
  for (const char* n : {"xmin", "xmax", "ymin", "ymax"}) {
    const QuadSurface& s = m.surfaces[n];
    sides.faces.insert(sides.faces.end(), s.faces.begin(), s.faces.end());
    sides.elements.insert(sides.elements.end(), s.elements.begin(), s.elements.end());
  }
  add_surface_node_sets(m);
  return m;
}

void check_block_args(const std::array<double, 3>& size, const std::array<int, 3>& cells) {
  for (int d = 0; d < 3; ++d) {
    if (!(size[d] > 0)) throw InputError("mesh size must be > 0 in every direction");
    if (cells[d] < 1) throw InputError("mesh cells must be >= 1 in every direction");
  }
}

}  // namespace

Mesh make_box(const std::array<double, 3>& size, const std::array<int, 3>& cells,
              double z_grading) {
  return make_box(size, cells, {1.0, 1.0, z_grading});
}

Mesh make_box(const std::array<double, 3>& size, const std::array<int, 3>& cells,
              const std::array<double, 3>& grading) {
  check_block_args(size, cells);
  return make_block(size, {size[0], size[1]}, cells, grading);
}

Mesh make_tapered_block(const std::array<double, 3>& size, const std::array<double, 2>& top_size,
                        const std::array<int, 3>& cells, double z_grading) {
  return make_tapered_block(size, top_size, cells, {1.0, 1.0, z_grading});
}

Mesh make_tapered_block(const std::array<double, 3>& size, const std::array<double, 2>& top_size,
                        const std::array<int, 3>& cells, const std::array<double, 3>& grading) {
  check_block_args(size, cells);
  return make_block(size, top_size, cells, grading);
}

}  // namespace grip
