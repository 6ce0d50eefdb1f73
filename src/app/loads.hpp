#pragma once
// Loads of a scene (scene.loads): follower pressure on a surface of the mesh.
#include <array>
#include <memory>
#include <vector>

#include "app/step_objects.hpp"
#include "common/amplitude.hpp"
#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/partition.hpp"

namespace grip {

/// Follower pressure p amp(t) on the faces of a surface (the faces of this rank's elements),
/// integrated on the current bilinear face with 2 x 2 Gauss points:
/// f_a = -p int N_a (x_xi x x_eta) dxi deta (exact for the bilinear integrand).
class PressureLoad : public Load {
 public:
  PressureLoad(std::string name, double value, Amplitude amp,
               std::vector<std::array<int, 4>> faces);
  void add_forces(double t, const double* x0, const double* u, double* f_ext) const override;

 private:
  double value_ = 0;
  Amplitude amp_;
  std::vector<std::array<int, 4>> faces_;
};

/// Builds scene.loads in the file's order; InputError for an unknown surface.
std::vector<std::unique_ptr<Load>> build_loads(const Json& loads, const Mesh& mesh,
                                               const LocalMesh& lm);

}  // namespace grip
