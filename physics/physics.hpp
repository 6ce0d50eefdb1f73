// physics — what the body does: hex8 elements (reduced with Flanagan-Belytschko hourglass
// control, full 2x2x2, F-bar, assumed-strain stabilised 1-point), quad membranes with cord layers,
// hyperelastic materials as small value types with pure functions
// of F, bulk viscosity, the stable time step, amplitudes, prescribed motions and pressure loads.
// Depends only on the core data of src/ (mesh, errors). Hot loops run over flat arrays.
#pragma once

#include "common/amplitude.hpp"
#include "physics/element_block.hpp"
#include "physics/materials.hpp"
#include "physics/membrane.hpp"
#include "physics/tensor3.hpp"
