#include "opspace/plugin/register.hpp"
#include "joint_fallback.hpp"

OPSPACE_REGISTER_STRATEGY(opspace::strategies::JointFallback, "joint_fallback", "1.0.0",
                          "OSC away from singularities, joint-space computed torque toward the "
                          "closed-form IK of the desired pose inside the singular region")
