// What the host hands to strategies and potentials each cycle: the desired motion and gains
// (math) and the PUMA singularity set (puma).
#pragma once

#include "opspace/math/robot_model.hpp"
#include "opspace/math/task_target.hpp"
#include "opspace/puma/singularity_set.hpp"
