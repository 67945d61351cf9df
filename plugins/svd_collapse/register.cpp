#include "opspace/plugin/register.hpp"
#include "svd_collapse.hpp"

OPSPACE_REGISTER_STRATEGY(opspace::strategies::SvdCollapse, "svd_collapse", "1.0.0",
                          "Row collapse for any arm: directions of small singular value of "
                          "diag(I/L, I) J_0 removed in the frame of its left singular vectors; "
                          "control point: wrist centre")
