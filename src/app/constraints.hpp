#pragma once
// Constraints of a scene (scene.constraints): prescribed displacement or velocity of node-set
// components, and rigid plates (a node set translating as one body under an applied force).
#include <memory>
#include <vector>

#include "app/step_objects.hpp"
#include "common/amplitude.hpp"
#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"

namespace grip {

/// A displacement or velocity prescribed on some components of a node set.
class PrescribedMotion : public Constraint {
 public:
  PrescribedMotion(std::string name, bool velocity, int mask, double value, Amplitude amp);
  /// an owned node and the components this entry prescribes on it
  void add_node(int i, int components) { nodes_.push_back(i), node_mask_.push_back(components); }
  void impose(const StepTimes& st, NodalFields& nf, NodeExchange& ex, bool root,
              PowerPair& power) override;
  void columns(std::vector<std::string>& names) const override;
  void values(NodeExchange& ex, std::vector<double>& row) const override;

 private:
  bool velocity_ = false;
  int mask_ = 0;
  double value_ = 0;
  Amplitude amp_;
  std::vector<int> nodes_, node_mask_;  // owned local nodes, components prescribed on each
  double reaction_[3] = {0, 0, 0};      // this rank's share
};

/// All nodes of a set translate as one body of their mass plus an added mass, under its nodes'
/// forces and an applied force (times an amplitude); components in `fixed` are held at zero.
class RigidPlate : public Constraint {
 public:
  RigidPlate(std::string name, std::vector<int> owned_nodes, const double force[3],
             const bool fixed[3], double added_mass, Amplitude amp);
  /// the body's mass: its nodes' assembled mass summed over ranks, plus the added mass
  void setup(const NodalFields& nf, NodeExchange& ex) override;
  void impose(const StepTimes& st, NodalFields& nf, NodeExchange& ex, bool root,
              PowerPair& power) override;
  void advance(double dt) override;
  void columns(std::vector<std::string>& names) const override;
  void values(NodeExchange& ex, std::vector<double>& row) const override;
  void add_kinetic_energy(double w_prev, double& KE) const override;
  void save(std::vector<double>& buf) const override;
  void load(const std::vector<double>& buf, size_t& pos) override;

 private:
  std::vector<int> nodes_;  // owned local nodes
  double force_[3] = {0, 0, 0};
  bool fixed_[3] = {false, false, false};
  double added_mass_ = 0, mass_ = 0;
  Amplitude amp_;
  double v_[3] = {0, 0, 0}, v_prev_[3] = {0, 0, 0}, u_[3] = {0, 0, 0};
  double reaction_[3] = {0, 0, 0};
};

/// Builds scene.constraints in history order (prescribed motions first, then plates, each in
/// the file's order). Each node component has at most one prescribed motion: where entries
/// overlap, the later entry in the file takes the component. A rigid plate's nodes may not be
/// constrained by another entry, except by a zero motion of a component the plate holds fixed
/// (check_node_overlaps refuses the rest before this is called).
/// The nodes that two entries claim in ways that cannot both hold (a node on two rigid plates,
/// a prescribed motion of a plate's node other than a zero motion of a component the plate
/// holds fixed, a rigid body's node held by a constraint): InputError naming the entry and the
/// node. Checked on the global mesh, so that every rank finds the same error.
void check_node_overlaps(const Json& constraints, const Json& bodies, const Mesh& mesh);

std::vector<std::unique_ptr<Constraint>> build_constraints(const Json& constraints,
                                                           const Mesh& mesh, const LocalMesh& lm);

/// The node set `name` of the local mesh; InputError naming `path` and the known sets.
const std::vector<int>& node_set(const Mesh& mesh, const LocalMesh& lm, const std::string& name,
                                 const std::string& path);

/// The amplitude of a scene entry; InputError if its end is not after its start.
Amplitude amplitude_from(const Json& j, const std::string& path);

}  // namespace grip
