#pragma once
// The contact block of a scene (scene.contact + its master in scene.rigid_surfaces) built into
// a ContactPair: the slave faces of the named surfaces (each face once), the penalty stiffness
// of each face from its element, the friction law and the area method.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "app/parts.hpp"
#include "contact/contact_pair.hpp"
#include "input/json_tree.hpp"
#include "mesh/mesh.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

namespace grip {

struct ContactSetup {
  std::unique_ptr<ContactPair> pair;
  std::vector<std::array<int, 4>> slave_faces_global;  ///< global node ids, for the thermal model
  double T0 = 0;  ///< thermal.initial_temperature: the temperature in mu without the model
};

/// mass: the assembled lumped nodal mass over local nodes; scene_dir: for a friction table.
ContactSetup build_contact(const Json& scene, const Mesh& mesh, const LocalMesh& lm,
                           const ElementParts& parts, const double* mass, NodeExchange& ex,
                           const std::string& scene_dir);

}  // namespace grip
