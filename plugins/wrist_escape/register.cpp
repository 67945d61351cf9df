#include "opspace/plugin/register.hpp"
#include "wrist_escape.hpp"

OPSPACE_REGISTER_POTENTIAL(opspace::potentials::WristEscape, "wrist_escape", "2.0.0",
                           "Wrist lock (type 2): turns joint 4 so that x4 leaves the needed "
                           "rotation axis (paper Section 7.2, Fig. 4)")
