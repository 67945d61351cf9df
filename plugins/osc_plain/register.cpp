#include "opspace/plugin/register.hpp"
#include "osc_plain.hpp"

OPSPACE_REGISTER_STRATEGY(opspace::strategies::OscPlain, "osc_plain", "1.0.0",
                          "Operational space control, no singularity handling (control case); "
                          "control point: wrist centre")
