#pragma once
// One frame of fields.h5 / fields.xdmf: the nodal and element fields of the output contract,
// gathered to rank 0 in global order and written there (docs/theory.md section 7).
#include "app/parts.hpp"
#include "app/step_objects.hpp"
#include "contact/contact_pair.hpp"
#include "output/fields_writer.hpp"
#include "output/frame_fields.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

namespace grip {

/// Which of frame_field_names() (output/frame_fields.hpp) a frame carries, by index.
class FieldSelection {
 public:
  FieldSelection() = default;  ///< all
  /// names: known names (scene.output.fields, validated against frame_field_names())
  explicit FieldSelection(const std::vector<std::string>& names);
  bool has(const char* name) const;

 private:
  std::vector<char> on_;  ///< per frame_field_names() entry; empty: all
};

/// What a frame is made of. contacts: the contact pairs (none without a contact block); a node
/// in several pairs shows the pair where it carries the largest normal force, and its
/// frictional energy summed over them. T_node: the surface temperatures of the local nodes with
/// the thermal model, else null (T0 on the slave nodes).
struct FrameSources {
  const ElementParts& block;
  const NodalFields& nf;
  const LocalMesh& lm;
  NodeExchange& ex;
  std::vector<ContactPair*> contacts;
  const double* T_node;
  double T0;
  /// the fields the frame carries (scene.output.fields); null: all of frame_field_names()
  const FieldSelection* fields = nullptr;
  /// the thermal model runs (the same on every rank: T_node is null on a rank without nodes)
  bool temperature = false;
};

/// Collective: every rank calls it; rank 0 writes with `writer` (null on the other ranks).
void write_frame(FieldsWriter* writer, double t, const FrameSources& src);

}  // namespace grip
