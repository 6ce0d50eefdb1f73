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
#include "input/schema.hpp"
#include "mesh/mesh.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

namespace grip {

struct ContactSetup {
  std::unique_ptr<ContactPair> pair;
  std::vector<std::array<int, 4>> slave_faces_global;  ///< global node ids, for the thermal model
  double T0 = 0;  ///< thermal.initial_temperature: the temperature in mu without the model
};

/// One contact pair: c is its resolved block (scene.contact, or one named pair of it) and
/// cpath its key path for messages; mass: the assembled lumped nodal mass over local nodes;
/// scene_dir: for a friction table.
ContactSetup build_contact(const Json& scene, const Json& c, const std::string& cpath,
                           const Mesh& mesh, const LocalMesh& lm, const ElementParts& parts,
                           const double* mass, NodeExchange& ex, const std::string& scene_dir);

/// The contact pairs of a resolved scene as (name, block): the single-pair form gives one pair
/// named "" (its history has the totals only), the named form its pairs in the file's order.
std::vector<std::pair<std::string, Json>> contact_pairs(const Json& scene);

/// Validates scene.contact in either form (one pair, or named pairs each with the keys of one
/// pair) against the pair's schema; returns the resolved block.
Json resolve_contact(const Json& contact, const SchemaNode& pair_schema);

}  // namespace grip
