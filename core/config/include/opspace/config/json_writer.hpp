// A minimal streaming JSON writer with deterministic number formatting (%.*g), so that files
// written from the same numbers are byte-identical.
#pragma once

#include <string>
#include <vector>

#include "opspace/math/types.hpp"

namespace opspace {

class JsonWriter {
 public:
  explicit JsonWriter(int precision = 12, bool pretty = true)
      : precision_(precision), pretty_(pretty) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(double v);  ///< Non-finite numbers are written as null.
  JsonWriter& value(long v);
  JsonWriter& value(int v) { return value(static_cast<long>(v)); }
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& nullValue();
  /// A vector as an array of numbers.
  JsonWriter& value(const Eigen::VectorXd& v);
  /// A matrix as an array of rows.
  JsonWriter& matrix(const Eigen::MatrixXd& m);

  const std::string& str() const { return out_; }

  static std::string escape(const std::string& s);
  static std::string number(double v, int precision);

 private:
  void separate();
  void newline();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
  int precision_;
  bool pretty_;
};

}  // namespace opspace
