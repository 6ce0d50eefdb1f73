// src/output — what a run writes: history.csv (history.hpp), fields.h5 + fields.xdmf
// (fields_writer.hpp), summary.json (summary.hpp). Every file is written so that a run killed
// at any moment leaves readable output up to the last finished row or frame: data is written
// and flushed before anything names it, and names are replaced atomically (write + rename).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace grip {

/// Writes frames of nodal and element fields to <dir>/fields.h5 and the XDMF index
/// <dir>/fields.xdmf that ParaView opens. Only rank 0 constructs one (data is gathered first).
///
/// Layout of fields.h5:
///   /mesh/coordinates      [num_nodes][3] double, reference configuration
///   /mesh/connectivity     [num_elements][8] int32 (VTK/XDMF hexahedron order = grip's)
///   /frame_NNNNNN/<name>   [num_nodes][ncomp] or [num_elements][ncomp] double, attribute time
///                          on the group, attribute center ("Node" or "Cell") on each field
/// Each frame is written with the file opened, the frame written, and the file closed again, and
/// only then is fields.xdmf rewritten (to a temporary, renamed over the old one) to name it.
class FieldsWriter {
 public:
  FieldsWriter(const std::string& directory, const std::vector<double>& x0,
               const std::vector<std::array<int, 8>>& hex);

  /// The frames of an earlier fields.h5 to start from (a restart): those at times before
  /// `before` are copied into the new file, in their order, and the index names them.
  struct Earlier {
    std::string file;  ///< the earlier fields.h5 (may be the one this writer replaces)
    double before = 0;
  };
  /// As above, starting with the earlier frames (the mesh must have the same counts). Throws
  /// std::runtime_error if the earlier file cannot be read; carried() says how many came.
  FieldsWriter(const std::string& directory, const std::vector<double>& x0,
               const std::vector<std::array<int, 8>>& hex, const Earlier& earlier);

  /// A field of one frame: name, components per entity (1, 3, 6 or 9), values [n][ncomp];
  /// with a stride, values [n][stride] of which the first `components` of each row are
  /// written (components of a larger array, without a copy); with columns too, component c
  /// is column columns[c] of the row (a symmetric tensor stored as 6 written as 9).
  struct Field {
    std::string name;
    int components;
    const double* values;
    int stride = 0;                ///< values per entity in memory; 0: components
    const int* columns = nullptr;  ///< with a stride: the memory column of each component
  };

  /// Writes one frame at time t; node_fields have num_nodes rows, element_fields num_elements.
  void write_frame(double t, const std::vector<Field>& node_fields,
                   const std::vector<Field>& element_fields);

  int frames_written() const { return static_cast<int>(times_.size()); }
  /// Frames copied from the earlier file (0 without one).
  int carried() const { return carried_; }

 private:
  void write_xdmf() const;

  std::string dir_;
  int num_nodes_;
  int num_elements_;
  int carried_ = 0;
  std::vector<double> times_;
  // names and component counts of the fields of every frame, for the XDMF index
  std::vector<std::vector<std::pair<std::string, int>>> node_names_, element_names_;
};

}  // namespace grip
