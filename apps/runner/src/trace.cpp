#include "opspace/runner/trace.hpp"

#include <algorithm>
#include <cstdio>

#include "opspace/plugin/task.hpp"

namespace opspace {

namespace {
// Row buffer: 53 numbers of at most 15 characters ("%.7g" with sign and exponent) take 850; a
// longer row (a plugin's long mode string) is cut at the buffer's end.
constexpr std::size_t kMaxRow = 1024;

// The end of the text after snprintf wrote (or, cut, would have written) k characters at n.
std::size_t advance(std::size_t n, int k) {
  return k > 0 ? std::min(kMaxRow - 1, n + static_cast<std::size_t>(k)) : n;
}
}  // namespace

const char* singularityName(unsigned f) {
  static const char* const names[8] = {"none",       "head",       "elbow",       "head+elbow",
                                       "wrist",      "head+wrist", "elbow+wrist", "head+elbow+wrist"};
  return names[f & 7u];
}

TraceWriter::TraceWriter(long expected_rows) {
  text_.reserve(static_cast<std::size_t>(expected_rows + 1) * 900);
  text_ += "t";
  const char* vec6[] = {"q", "qd", "tau_cmd", "tau_applied"};
  for (const char* v : vec6)
    for (int i = 1; i <= 6; ++i) text_ += std::string(",") + v + std::to_string(i);
  text_ +=
      ",x,y,z,x_des,y_des,z_des,rx,ry,rz,rx_des,ry_des,rz_des,pos_err_mm,ori_err_deg,"
      "head_m,elbow_m,wrist,sigma_min,host_singular,mode,active,rows_removed,restart,"
      "pos_err_ref_mm,ori_err_ref_deg\n";
}

void TraceWriter::add(const TraceRow& r) {
  char buf[kMaxRow];
  std::size_t n = advance(0, std::snprintf(buf, sizeof buf, "%.4f", r.t));
  auto put = [&](double v) {
    n = advance(n, std::snprintf(buf + n, sizeof buf - n, ",%.7g", v == 0.0 ? 0.0 : v));
  };
  for (const Vec6* v : {&r.q, &r.qd, &r.tau_cmd, &r.tau_applied})
    for (int i = 0; i < 6; ++i) put((*v)[i]);
  for (const Vec3* v : {&r.pos, &r.pos_des, &r.rot, &r.rot_des})
    for (int i = 0; i < 3; ++i) put((*v)[i]);
  for (double v : {r.pos_err_mm, r.ori_err_deg, r.head_m, r.elbow_m, r.wrist, r.sigma_min}) put(v);
  n = advance(
      n, std::snprintf(buf + n, sizeof buf - n, ",%d,%s,%s,%d,%d", r.host_singular ? 1 : 0, r.mode,
                       singularityName(r.active), r.rows_removed, r.restart ? 1 : 0));
  for (double v : {r.pos_err_ref_mm, r.ori_err_ref_deg}) put(v);
  buf[std::min(n, sizeof buf - 2)] = '\n';  // a cut row keeps its newline
  text_.append(buf, std::min(n, sizeof buf - 2) + 1);
}

}  // namespace opspace
