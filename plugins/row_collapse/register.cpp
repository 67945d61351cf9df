#include "opspace/plugin/register.hpp"
#include "row_collapse.hpp"

OPSPACE_REGISTER_STRATEGY(opspace::strategies::RowCollapse, "row_collapse", "1.0.0",
                          "The paper: degenerate rows removed in the rotated frame of eq. 12-13, "
                          "OSC on the rest, null-space potentials, restart on exit; "
                          "control point: wrist centre (PUMA-specific analytic directions)")
