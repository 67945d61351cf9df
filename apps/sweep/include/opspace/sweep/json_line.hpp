// A reader for the one-line JSON records of a sweep (manifest.jsonl, results/*.jsonl): objects,
// arrays, strings, numbers, true, false, null. Numbers keep their text, so that what merge
// writes to summary.csv is the record's own digits (byte-identical whatever read it).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace opspace::sweep {

struct Json {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  std::string text;         ///< A string's value, a number's digits, "true"/"false".
  std::vector<Json> items;  ///< Array elements.
  std::vector<std::pair<std::string, Json>> fields;  ///< Object members, in order.

  /// The member `key`, or nullptr.
  const Json* find(const std::string& key) const;
  /// The member's text ("" when absent or null).
  std::string str(const std::string& key) const;
  bool isNull() const { return kind == Kind::kNull; }
};

/// Parses one JSON value filling the whole of `line`. Throws std::runtime_error on bad input
/// (a torn last line of a results file is caught by its reader).
Json parseJson(const std::string& line);

/// Incremental FNV-1a 64-bit (the hash of opspace::hashText), for hashing a stream.
class Fnv1a {
 public:
  void add(const std::string& s);
  std::string hex() const;

 private:
  unsigned long long h_ = 1469598103934665603ull;
};

/// hashText of a whole file's bytes, streamed; "" if it cannot be read.
std::string hashFile(const std::string& path);

}  // namespace opspace::sweep
