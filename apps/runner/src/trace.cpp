#include "opspace/runner/trace.hpp"

#include <cstdio>

#include "opspace/plugin/task.hpp"

namespace opspace {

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
  text_ += ",x,y,z,x_des,y_des,z_des,rx,ry,rz,rx_des,ry_des,rz_des,pos_err_mm,ori_err_deg,"
           "head_m,elbow_m,wrist,sigma_min,host_singular,mode,active,rows_removed,restart\n";
}

void TraceWriter::add(const TraceRow& r) {
  char buf[1024];
  int n = std::snprintf(buf, sizeof buf, "%.4f", r.t);
  auto put = [&](double v) { n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ",%.7g", v == 0.0 ? 0.0 : v); };
  for (const Vec6* v : {&r.q, &r.qd, &r.tau_cmd, &r.tau_applied})
    for (int i = 0; i < 6; ++i) put((*v)[i]);
  for (const Vec3* v : {&r.pos, &r.pos_des, &r.rot, &r.rot_des})
    for (int i = 0; i < 3; ++i) put((*v)[i]);
  for (double v : {r.pos_err_mm, r.ori_err_deg, r.head_m, r.elbow_m, r.wrist, r.sigma_min}) put(v);
  n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ",%d,%s,%s,%d,%d\n",
                     r.host_singular ? 1 : 0, r.mode, singularityName(r.active), r.rows_removed,
                     r.restart ? 1 : 0);
  text_.append(buf, static_cast<std::size_t>(n));
}

}  // namespace opspace
