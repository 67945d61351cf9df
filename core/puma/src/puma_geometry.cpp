// The PUMA's lengths and eq. 6 measures.
#include "opspace/puma/puma_geometry.hpp"

#include <charconv>
#include <cmath>

namespace opspace {

PumaLengths pumaLengths(const Model& model) {
  const auto& j = model.description.joints;
  PumaLengths l;
  l.a2 = j[2].a_m;
  l.a3 = j[3].a_m;
  l.d2 = j[1].d_m;
  l.d3 = j[2].d_m;
  l.d4 = j[3].d_m;
  return l;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-12;

// Shortest text that reads back exactly.
std::string number(double v) {
  char num[32];
  const std::to_chars_result r = std::to_chars(num, num + sizeof num, v);
  return std::string(num, r.ptr);
}

std::string entry(std::size_t i, const char* key, const std::string& expected, double got) {
  return "joints[" + std::to_string(i) + "]." + key + ": expected " + expected + ", got " +
         number(got);
}

}  // namespace

std::string pumaGeometryMismatch(const Model& model) {
  const auto& j = model.description.joints;
  for (std::size_t i = 0; i < 6; ++i)  // a generic placement (URDF) that modified DH cannot give
    if (j[i].origin)
      return "joints[" + std::to_string(i) + "]: expected modified DH, got a generic placement";
  const double alpha_deg[6] = {0.0, -90.0, 0.0, 90.0, -90.0, 90.0};
  for (std::size_t i = 0; i < 6; ++i)
    if (std::abs(j[i].alpha_rad - alpha_deg[i] * kPi / 180.0) > kTol)
      return entry(i, "alpha_rad",
                   number(alpha_deg[i] * kPi / 180.0) + " (" +
                       std::to_string(static_cast<int>(alpha_deg[i])) + " deg)",
                   j[i].alpha_rad);
  // (joint index, key, the entry's value) of the offsets that must vanish.
  const struct {
    std::size_t i;
    const char* key;
    double value;
  } zero[] = {{0, "a_m", j[0].a_m}, {1, "a_m", j[1].a_m}, {0, "d_m", j[0].d_m},
              {4, "a_m", j[4].a_m}, {5, "a_m", j[5].a_m}, {4, "d_m", j[4].d_m},
              {5, "d_m", j[5].d_m}};
  for (const auto& z : zero)
    if (std::abs(z.value) > kTol) return entry(z.i, z.key, "0", z.value);
  if (!(std::abs(j[2].a_m) > kTol)) return entry(2, "a_m", "a nonzero upper arm a_2", j[2].a_m);
  return "";
}

SingularityMeasures computeSingularityMeasures(const Model& model, const Vec6& q) {
  const PumaLengths l = pumaLengths(model);
  // Eq. 6 factors (erratum: the head-lock factor is the expression of Section 5).
  const double c2 = std::cos(q[1]), c3 = std::cos(q[2]), s3 = std::sin(q[2]);
  const double c23 = std::cos(q[1] + q[2]), s23 = std::sin(q[1] + q[2]);
  SingularityMeasures m;
  m.head_m = l.a2 * c2 + l.a3 * c23 + l.d4 * s23;
  m.elbow_m = l.d4 * c3 - l.a3 * s3;
  m.wrist = std::sin(q[4]);
  return m;
}

}  // namespace opspace
