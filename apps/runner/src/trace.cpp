#include "opspace/runner/trace.hpp"

#include <charconv>
#include <cstring>

#include "opspace/plugin/task.hpp"
#include "opspace/runner/format_g7.hpp"

namespace opspace {

namespace {
// Row buffer: 24 shortest round-trip numbers (at most 24 characters each,
// "-2.2250738585072014e-308") and 29 numbers at 7 significant digits (at most 14) with their commas
// take under 1100; a longer row (a plugin's long mode string) is cut at the buffer's end.
constexpr std::size_t kMaxRow = 1536;

/// Appends ",v" to [p, end): the shortest text that reads back to the same double (exact, 0 for
/// -0) or, with digits = 7, "%.7g" (formatG7, else std::to_chars with the precision, which prints
/// as printf).
char* putNumber(char* p, char* end, double v, int digits) {
  if (p + 1 >= end) return p;
  *p++ = ',';
  if (v == 0.0) v = 0.0;  // no "-0"
  if (digits == 7)
    if (char* q = formatG7(p, end, v)) return q;
  const std::to_chars_result r = digits > 0
                                     ? std::to_chars(p, end, v, std::chars_format::general, digits)
                                     : std::to_chars(p, end, v);
  return r.ec == std::errc() ? r.ptr : p;
}

/// Appends ",text" to [p, end), cut at end.
char* putText(char* p, char* end, const char* text) {
  if (p < end) *p++ = ',';
  while (*text != '\0' && p < end) *p++ = *text++;
  return p;
}

/// Appends ",k" to [p, end) (nothing when it does not fit).
char* putInt(char* p, char* end, int k) {
  if (p + 1 >= end) return p;
  *p++ = ',';
  const std::to_chars_result r = std::to_chars(p, end, k);
  return r.ec == std::errc() ? r.ptr : p;
}
}  // namespace

const char* singularityName(unsigned f) {
  static const char* const names[8] = {"none",  "head",       "elbow",       "head+elbow",
                                       "wrist", "head+wrist", "elbow+wrist", "head+elbow+wrist"};
  return names[f & 7u];
}

TraceWriter::TraceWriter(long expected_rows, HostMeasure measure) {
  text_.reserve(static_cast<std::size_t>(expected_rows + 1) * 1100);
  text_ += "t";
  const char* vec6[] = {"q", "qd", "tau_cmd", "tau_applied"};
  for (const char* v : vec6)
    for (int i = 1; i <= 6; ++i) text_ += std::string(",") + v + std::to_string(i);
  text_ += ",x,y,z,x_des,y_des,z_des,rx,ry,rz,rx_des,ry_des,rz_des,pos_err_mm,ori_err_deg,";
  text_ += hostMeasureColumns(measure);
  text_ +=
      ",sigma_min,host_singular,mode,active,rows_removed,restart,"
      "pos_err_ref_mm,ori_err_ref_deg\n";
}

void TraceWriter::add(const TraceRow& r) {
  char buf[kMaxRow];
  char* const end = buf + sizeof buf - 1;  // one byte kept for the newline
  char* p = std::to_chars(buf, end, r.t, std::chars_format::fixed, 4).ptr;
  // State and torques exact (a trace can be replayed); the derived columns at 7 digits.
  for (const Vec6* v : {&r.q, &r.qd})
    for (int i = 0; i < 6; ++i) p = putNumber(p, end, (*v)[i], 0);
  char* cmd[7];  // where tau_cmd's numbers start (",v"), and its end
  for (int i = 0; i < 6; ++i) {
    cmd[i] = p;
    p = putNumber(p, end, r.tau_cmd[i], 0);
  }
  cmd[6] = p;
  // Unsaturated, the applied torque is the command: its text copied, not formatted again (a
  // number's text is a function of its value alone).
  for (int i = 0; i < 6; ++i) {
    const std::size_t n = static_cast<std::size_t>(cmd[i + 1] - cmd[i]);
    if (r.tau_applied[i] == r.tau_cmd[i] && n > 0 && p + n < end) {
      std::memcpy(p, cmd[i], n);
      p += n;
    } else {
      p = putNumber(p, end, r.tau_applied[i], 0);
    }
  }
  for (const Vec3* v : {&r.pos, &r.pos_des, &r.rot, &r.rot_des})
    for (int i = 0; i < 3; ++i) p = putNumber(p, end, (*v)[i], 7);
  for (double v :
       {r.pos_err_mm, r.ori_err_deg, r.measures[0], r.measures[1], r.measures[2], r.sigma_min})
    p = putNumber(p, end, v, 7);
  p = putText(p, end, r.host_singular ? "1" : "0");
  p = putText(p, end, r.mode);
  p = putText(p, end, singularityName(r.active));
  p = putInt(p, end, r.rows_removed);
  p = putText(p, end, r.restart ? "1" : "0");
  for (double v : {r.pos_err_ref_mm, r.ori_err_ref_deg}) p = putNumber(p, end, v, 7);
  *p++ = '\n';  // a cut row keeps its newline
  text_.append(buf, static_cast<std::size_t>(p - buf));
}

}  // namespace opspace
