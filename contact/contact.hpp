// contact — rigid analytical master surfaces (plane, cylinder), slave topology of mesh
// surfaces, node-to-surface penalty with elastic-stick friction, the pressure-dependent friction
// law of the PCAM paper's eq. 1 and the nodal contact areas `nodal` and `pcam`.
// Built only when a scene has a `contact` block. Depends on the core (src/) only.
#pragma once

#include "contact/contact_pair.hpp"
#include "contact/friction_law.hpp"
#include "contact/rigid_surface.hpp"
