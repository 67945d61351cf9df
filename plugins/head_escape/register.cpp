#include "opspace/plugin/register.hpp"
#include "head_escape.hpp"

OPSPACE_REGISTER_POTENTIAL(opspace::potentials::HeadEscape, "head_escape", "2.0.0",
                           "Head lock (type 2): turns joint 1 so that y1 leaves the needed "
                           "linear motion, outward only (paper Section 7.2)")
