// The fuzz targets' shared check of a robot description that a loader accepted: it passes the
// checks of a description built in code and gives the controller model finite quantities at rest
// and at each named pose.
#pragma once

#include <vector>

#include "fuzz_check.hpp"
#include "opspace/math/robot_model.hpp"

namespace opspace::fuzz {

inline void checkAcceptedDescription(const RobotDescription& d) {
  expectNoThrow("validateRobotDescription of an accepted description",
                [&] { validateRobotDescription(d); });
  expectNoThrow("the model of an accepted description", [&] {
    const Model model(d);
    Data m(model);
    std::vector<Vec6> qs = {Vec6::Zero()};
    for (const NamedPose& p : d.poses) qs.push_back(p.q_rad);
    for (const Vec6& q : qs) {
      computeAll(model, m, q, Vec6::Zero());
      require(m.T_0c.matrix().allFinite() && m.J_0.allFinite(), "non-finite kinematics");
      require(m.A.allFinite() && m.g.allFinite() && m.b.allFinite(), "non-finite dynamics");
    }
  });
}

}  // namespace opspace::fuzz
