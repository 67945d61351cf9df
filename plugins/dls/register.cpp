#include "opspace/plugin/register.hpp"
#include "dls.hpp"

OPSPACE_REGISTER_STRATEGY(opspace::strategies::Dls, "dls", "1.0.0",
                          "Damped least-squares OSC (baseline): Lambda = (J A^-1 J^T + lambda^2 "
                          "H^-2)^-1, variable damping on sigma_min of the homogeneous J")
