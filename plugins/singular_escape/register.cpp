#include "opspace/plugin/register.hpp"
#include "singular_escape.hpp"

OPSPACE_REGISTER_POTENTIAL(opspace::potentials::SingularEscape, "singular_escape", "1.0.0",
                           "Escape for any arm: climbs h = |J_h^T e| (e the needed motion) in "
                           "the lost joint directions of the SVD of diag(I/L, I) J_0")
