#include "opspace/plugin/register.hpp"
#include "elbow_escape.hpp"

OPSPACE_REGISTER_POTENTIAL(opspace::potentials::ElbowEscape, "elbow_escape", "2.0.0",
                           "Elbow lock (type 1): drives joint 3 so that the wrist centre moves "
                           "along x_B in the feasible needed sense (paper Section 7.1)")
