// The body shared by the type-2 escape potentials (head_escape on joint 1, wrist_escape on
// joint 4; paper Section 7.2): one cycle of typeTwoEscapeTorque (potential_util.hpp) on the lock
// a TypeTwoLock describes. A plugin is a subclass that gives its lock and its parameter table.
#pragma once

#include "opspace/plugin/potential.hpp"
#include "opspace/plugin/potential_util.hpp"
#include "opspace/puma/puma_geometry.hpp"

namespace opspace {

/// What differs between the type-2 locks.
struct TypeTwoLock {
  int joint;      ///< The driven joint (0-based): 0 for q1, 3 for q4.
  int task_part;  ///< Rows of the task the lost direction is in: 0 translation, 3 rotation.
  /// The degenerate axis d in {0} and dd/dq of the driven joint (z_j x d), from forward kinematics.
  void (*axes)(const Data& data, Vec3& d, Vec3& d_q);
  double (*measure)(const SingularityMeasures& m);  ///< The lock's eq. 6 measure.
  double (*weight)(const SingularitySet& set);      ///< The strategy's weight of the lock.
  double (*sense)(const Model& model);              ///< Reachable sense of d (nullptr: both).
};

class TypeTwoEscape : public NullSpacePotential {
 public:
  /// `params` outlives the object (a plugin's static table).
  TypeTwoEscape(const TypeTwoLock& lock, const ParamTable<EscapeConfig>& params)
      : lock_(lock), params_(&params) {}

  void configure(const Params& params, const Model& model) override;
  void reset() override { latch_ = EscapeLatch{}; }
  /// n = F*_part + velocity_gain x_d'_part, path = x_d''_part + velocity_gain x_d'_part (in {0}),
  /// Gamma0[joint] = typeTwoEscapeTorque(...), other joints 0.
  void compute(const PotentialInput& in, Vec6& gamma0) override;

 private:
  TypeTwoLock lock_;
  const ParamTable<EscapeConfig>* params_;
  EscapeConfig c_;
  EscapeLatch latch_;
  double sense_ = 0.0;
};

}  // namespace opspace
