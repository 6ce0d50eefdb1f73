#pragma once
// The parts of a scene: each an element set of the mesh with its own material and element
// formulation, computed by one ElementBlock (scene.materials + scene.parts; the single-part
// form scene.material + scene.element is one part of all elements). Nodes shared by parts get
// mass and force from each. Local element ids are those of the rank's LocalMesh.
#include <memory>
#include <string>
#include <vector>

#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"
#include "physics/element_block.hpp"

namespace grip {

class ElementParts {
 public:
  struct Part {
    std::string name;
    std::unique_ptr<ElementBlock> block;
    std::vector<int> elements;  ///< local element of each of the block's elements
  };

  /// Builds the parts of a resolved scene; InputError for an unknown element set or material,
  /// an element in no part or in two. lm.hex is moved into the blocks (and cleared).
  ElementParts(const Json& scene, const Mesh& mesh, LocalMesh& lm);

  /// true when the scene names its parts (scene.parts), false for the single-part form
  bool named() const { return named_; }
  const std::vector<Part>& parts() const { return parts_; }
  int num_elements() const { return num_elements_; }
  /// part index of each local element
  const std::vector<int>& part_of_element() const { return part_of_; }

  /// Every block's f_int added into f; the combined result, with the element indices
  /// (dt_element, inverted) as local elements of the rank. With energies, part_energy() holds
  /// each part's strain + hourglass energy (this rank's share).
  /// dt: the time since the previous call (viscoelastic parts advance their branches over it).
  ElementStepResult internal_forces(const double* u, const double* v, double* f, bool energies,
                                    double dt);
  /// true when a part's material has Prony terms
  bool viscoelastic() const;
  /// The viscoelastic state per local element, for the checkpoint: state_size() doubles per
  /// element (the largest points * Prony::stride() over the parts; shorter ones and elastic
  /// parts zero-padded). import_state puts it back.
  int state_size() const;
  void export_state(double* per_element) const;
  void import_state(const double* per_element);
  const std::vector<double>& part_energy() const { return part_energy_; }

  void add_lumped_mass(double* mass) const;
  void release_setup_data();
  /// per local element: stress (xx yy zz xy yz xz) and strain energy density
  void element_fields(const double* u, double* stress6, double* energy_density) const;
  /// per local element, at the reference state
  std::vector<double> reference_stable_steps() const;
  /// factor per local element; returns the added mass
  double scale_density(const std::vector<double>& factor);
  /// K + 4/3 G of the element's material at the reference state, and its reference volume
  double wave_modulus(int element) const { return parts_[part_of_[element]].block->wave_modulus(); }
  double volume(int element) const {
    return parts_[part_of_[element]].block->volumes()[index_in_part_[element]];
  }
  /// a local element's centre and centre volume ratio (ElementBlock::centre)
  void centre(int element, const double* x0, const double* u, double x[3], double* J) const {
    parts_[part_of_[element]].block->centre(index_in_part_[element], x0, u, x, J);
  }

 private:
  bool named_ = false;
  int num_elements_ = 0;
  std::vector<Part> parts_;
  std::vector<int> part_of_, index_in_part_;
  std::vector<double> part_energy_;
};

/// The material model of a scene entry (path: its key path, for messages).
Material build_material(const Json& m, const std::string& path);
/// The Prony series of a scene material entry's `viscoelastic` block (n = 0 without it);
/// InputError naming the key for a bad series.
Prony build_prony(const Json& m, const std::string& path);

}  // namespace grip
