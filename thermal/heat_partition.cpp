// Heat partition between rubber and road: see heat_partition.hpp.
#include "thermal/heat_partition.hpp"

#include <cmath>

#include "common/error.hpp"

namespace grip::thermal {

double effusivity(double k, double rho, double c) {
  return std::sqrt(k * rho * c);
}

double partition_beta(const std::string& type, double beta, double k, double rho, double c,
                      double road_effusivity) {
  if (type == "fixed") {
    if (!(beta >= 0 && beta <= 1))
      throw InputError("thermal.partition.beta: expected a value in [0, 1] (got " +
                       std::to_string(beta) + ")");
    return beta;
  }
  if (type == "effusivity") {
    if (!(road_effusivity > 0))
      throw InputError("thermal.partition.road_effusivity: expected > 0 (got " +
                       std::to_string(road_effusivity) + ")");
    const double e_r = effusivity(k, rho, c);
    return e_r / (e_r + road_effusivity);
  }
  throw InputError("thermal.partition.type: expected fixed or effusivity (got " + type + ")");
}

}  // namespace grip::thermal
