// thermal — the surface heat equation on the slave nodes (docs/thermal.md): a 1-D
// finite-volume conduction column per node (`columns`) or one lumped layer (`layer`), lateral
// conduction by the surface FE Laplacian of the slave quads, convection to air, integrated with
// SUNDIALS CVODE (BDF; KLU, band or preconditioned SPGMR) behind an RAII wrapper, and the heat
// partition between rubber and road. Depends on the core (src/) only; the coupling to the
// mechanics lives in src/app. Built only when thermal.enabled is true.
#pragma once

#include "thermal/cvode_integrator.hpp"
#include "thermal/heat_partition.hpp"
#include "thermal/surface_heat.hpp"
#include "thermal/surface_laplacian.hpp"
