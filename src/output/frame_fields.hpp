#pragma once
// The fields a frame of fields.h5 can carry, in the order a frame writes them: the names that
// scene.output.fields chooses from (its default is all of them).
#include <string>
#include <vector>

namespace grip {

/// Node fields, then element fields. `part` is written only for scenes with named parts.
inline const std::vector<std::string>& frame_field_names() {
  static const std::vector<std::string> names = {
      // node fields
      "displacement", "velocity", "contact_status", "contact_pressure", "contact_area",
      "contact_pressure_nodal", "contact_area_nodal", "friction_coefficient", "slip_rate",
      "surface_temperature", "frictional_energy", "frictional_energy_density", "road_facing_area",
      "mean_contact_pressure", "mean_slip_rate", "frictional_energy_per_metre",
      // element fields
      "stress", "stress_xx", "stress_yy", "stress_zz", "stress_xy", "stress_yz", "stress_xz",
      "strain_energy_density", "part"};
  return names;
}

}  // namespace grip
