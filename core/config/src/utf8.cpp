#include "utf8.hpp"

namespace opspace {

std::size_t utf8Length(const std::string& s, std::size_t i, bool& valid) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned c = b(0);
  valid = true;
  if (c < 0x80) return 1;
  std::size_t n = 4;
  unsigned lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (c >= 0xc2 && c <= 0xdf) {
    n = 2;
  } else if (c >= 0xe0 && c <= 0xef) {
    n = 3;
    if (c == 0xe0) lo = 0xa0;  // no overlong form
    if (c == 0xed) hi = 0x9f;  // no surrogate
  } else if (c >= 0xf0 && c <= 0xf4) {
    if (c == 0xf0) lo = 0x90;  // no overlong form
    if (c == 0xf4) hi = 0x8f;  // at most U+10FFFF
  } else {
    n = 1;  // 80..c1 (continuation or overlong), f5..ff
  }
  std::size_t k = 1;
  for (; k < n && i + k < s.size(); ++k)
    if (b(k) < (k == 1 ? lo : 0x80) || b(k) > (k == 1 ? hi : 0xbf)) break;
  valid = n > 1 && k == n;  // n = 1: a byte that starts no sequence
  return k;
}

}  // namespace opspace
