#pragma once
// The cord layers of a scene (scene.membranes): each entry a MembraneBlock on a surface of the
// mesh, its quads those of the rank's local elements (a face lives on the rank of the element it
// belongs to, so its force is assembled as the element's is). Absent from scenes without
// membranes. Theory: docs/theory.md, "Membranes with cord layers".
#include <memory>
#include <string>
#include <vector>

#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"
#include "physics/membrane.hpp"

namespace grip {

class Membranes {
 public:
  struct Entry {
    std::string name;
    std::unique_ptr<MembraneBlock> block;
  };
  /// InputError naming the key for an unknown surface, a direction normal to it or bad layers.
  Membranes(const Json& membranes, const Mesh& mesh, const LocalMesh& lm);

  const std::vector<Entry>& entries() const { return entries_; }
  void add_lumped_mass(double* mass) const;
  /// the cords' stable step on this rank's owned nodes: rows are the stiffness row sums of
  /// add_stiffness_row_sums summed onto the owners, mass the assembled nodal mass
  double stable_step(const double* rows, const double* mass, int num_owned) const;
  void add_stiffness_row_sums(double* rows) const;
  /// Fixed mass scaling of the cords: every owned node whose Gershgorin step 2 sqrt(m_i / r_i)
  /// (r_i the largest of its three row sums) is below dt gets m_i = r_i dt^2 / 4, so that its
  /// step is dt. Returns the mass added on this rank; `nodes` counts the nodes raised.
  double scale_mass(const double* rows, double* mass, int num_owned, double dt, int& nodes) const;
  /// f -= f_int; with energies, energy() holds each entry's stored energy (this rank's share)
  double add_forces(const double* x0, const double* u, double* f, bool energies);
  const std::vector<double>& energy() const { return energy_; }

 private:
  std::vector<Entry> entries_;
  std::vector<double> energy_;
};

}  // namespace grip
