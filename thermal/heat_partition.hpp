#pragma once
// Share beta of the frictional power that enters the rubber. The caller passes
// q_n = beta P_n / A_n to SurfaceHeat; the rest, (1 - beta) P_n, goes to the road.
//
//   fixed:       beta as given,
//   effusivity:  beta = e_r / (e_r + e_road),  e = sqrt(k rho c)  (W s^0.5 / m^2 / K),
// the split of a flash heat source between two semi-infinite bodies in perfect contact, whose
// surface temperatures rise equally [Carslaw & Jaeger, Conduction of Heat in Solids, 2.3].
#include <string>

namespace grip::thermal {

/// Thermal effusivity sqrt(k rho c).
double effusivity(double k, double rho, double c);

/// type "fixed" returns beta; "effusivity" returns e_r / (e_r + road_effusivity) with
/// e_r = effusivity(k, rho, c). Throws InputError for another type or a non-positive value.
double partition_beta(const std::string& type, double beta, double k, double rho, double c,
                      double road_effusivity);

}  // namespace grip::thermal
