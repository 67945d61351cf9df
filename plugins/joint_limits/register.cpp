#include "opspace/plugin/register.hpp"
#include "joint_limits.hpp"

OPSPACE_REGISTER_POTENTIAL(opspace::potentials::JointLimits, "joint_limits", "1.1.0",
                           "Repulsion from the joint ranges of the robot description, C1 band")
