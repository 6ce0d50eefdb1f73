#pragma once
// One frame of fields.h5 / fields.xdmf: the nodal and element fields of the output contract,
// gathered to rank 0 in global order and written there (docs/theory.md section 7).
#include "app/parts.hpp"
#include "app/step_objects.hpp"
#include "contact/contact_pair.hpp"
#include "output/fields_writer.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

namespace grip {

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
};

/// Collective: every rank calls it; rank 0 writes with `writer` (null on the other ranks).
void write_frame(FieldsWriter* writer, double t, const FrameSources& src);

}  // namespace grip
