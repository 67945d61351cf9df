#include "opspace/config/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "utf8.hpp"

namespace opspace {

std::string JsonWriter::number(double v, int precision) {
  if (!std::isfinite(v)) return "null";
  if (v == 0.0) return "0";  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

// JSON text is UTF-8 (RFC 8259): each ill-formed part of a string becomes one U+FFFD (Unicode's
// "substitution of maximal subparts", as Python's decode(errors="replace")).
std::string JsonWriter::escape(const std::string& s) {
  std::string o = "\"";
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    bool valid = true;
    const std::size_t n = utf8Length(s, i, valid);
    if (!valid) {
      o += "\\ufffd";
    } else if (c == '"' || c == '\\') {
      o += '\\';
      o += s[i];
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o.append(s, i, n);
    }
    i += n;
  }
  return o + "\"";
}

void JsonWriter::newline() {
  if (!pretty_) return;
  out_ += '\n';
  out_.append(2 * first_.size(), ' ');
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    newline();
  }
}

JsonWriter& JsonWriter::beginObject() {
  separate();
  out_ += '{';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += '}';
  if (first_.empty() && pretty_) out_ += '\n';
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  separate();
  out_ += '[';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += ']';
  return *this;
}

JsonWriter& JsonWriter::key(const std::string& k) {
  separate();
  out_ += escape(k);
  out_ += pretty_ ? ": " : ":";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  out_ += number(v, precision_);
  return *this;
}

JsonWriter& JsonWriter::value(long v) {
  separate();
  out_ += std::to_string(v);
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& v) {
  separate();
  out_ += escape(v);
  return *this;
}

JsonWriter& JsonWriter::nullValue() {
  separate();
  out_ += "null";
  return *this;
}

// Numeric arrays go on one line: a 6x6 matrix is six short lines, not 36.
JsonWriter& JsonWriter::value(const Eigen::VectorXd& v) {
  separate();
  out_ += '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out_ += pretty_ ? ", " : ",";
    out_ += number(v[i], precision_);
  }
  out_ += ']';
  return *this;
}

JsonWriter& JsonWriter::matrix(const Eigen::MatrixXd& m) {
  beginArray();
  for (Eigen::Index r = 0; r < m.rows(); ++r) value(Eigen::VectorXd(m.row(r).transpose()));
  return endArray();
}

}  // namespace opspace
