#include "opspace/plugin/register.hpp"
#include "posture.hpp"

OPSPACE_REGISTER_POTENTIAL(opspace::potentials::Posture, "posture", "1.0.0",
                           "Joint-space PD toward a target posture (null-space secondary task)")
