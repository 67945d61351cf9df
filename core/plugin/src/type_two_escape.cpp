// TypeTwoEscape: the shared body of head_escape and wrist_escape.
#include "opspace/plugin/type_two_escape.hpp"

namespace opspace {

void TypeTwoEscape::configure(const Params& params, const Model& model) {
  c_ = params_->read(params);
  sense_ = lock_.sense ? lock_.sense(model) : 0.0;
}

void TypeTwoEscape::compute(const PotentialInput& in, Vec6& gamma0) {
  gamma0.setZero();
  const int part = lock_.task_part;
  const Vec3 x_d = in.desired.twist.segment<3>(part);
  TypeTwoEscapeInput e;
  e.measure = lock_.measure(computeSingularityMeasures(in.model, in.data.q));
  e.strategy_weight = lock_.weight(in.singular);
  e.need = in.task_accel.segment<3>(part) + c_.velocity_gain * x_d;
  e.path = in.desired.accel.segment<3>(part) + c_.velocity_gain * x_d;
  lock_.axes(in.data, e.d, e.d_q);
  e.degenerate.setZero();
  e.degenerate.segment<3>(part) = e.d;
  e.joint = lock_.joint;
  e.sense = sense_;
  gamma0[lock_.joint] = typeTwoEscapeTorque(c_, latch_, in.model, in.data, e);
}

}  // namespace opspace
