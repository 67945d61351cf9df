// Conversions between Orocos KDL's types and the project's (Eigen), for the tests that check the
// model against KDL (tests/math/test_model_vs_kdl.cpp, tests/robots/test_urdf_vs_kdl.cpp).
#pragma once

#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "opspace/math/types.hpp"

namespace opspace::test {

inline KDL::JntArray jnt(const Vec6& v) {
  KDL::JntArray a(6);
  for (int i = 0; i < 6; ++i) a(static_cast<unsigned>(i)) = v[i];
  return a;
}

inline Vec6 vec(const KDL::JntArray& a) {
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = a(static_cast<unsigned>(i));
  return v;
}

inline Vec3 vec3(const KDL::Vector& v) {
  return Vec3(v.x(), v.y(), v.z());
}

inline Iso3 iso(const KDL::Frame& f) {
  Iso3 t = Iso3::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
    t.translation()[r] = f.p(r);
  }
  return t;
}

}  // namespace opspace::test
