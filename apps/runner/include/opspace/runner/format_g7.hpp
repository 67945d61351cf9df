// printf's "%.7g" (std::to_chars general, precision 7), byte for byte, for trace.csv's derived
// columns: about a tenth of the library's cost on this machine, with a certified fallback.
#pragma once

namespace opspace {

/// Writes "%.7g" of v into [first, last) and returns the end, or returns nullptr (nothing
/// written that counts) when the fast path cannot be sure: v zero, not finite, beyond about
/// 1e-16..1e28, within 2e-9 of a rounding midpoint of its seventh digit (the scaled value's
/// rounding error is below 1.2e-9), or fewer than 16 bytes of room. The caller then uses
/// std::to_chars(first, last, v, std::chars_format::general, 7). It may write scratch past the
/// number's end within those 16 bytes (fixed-size copies).
char* formatG7(char* first, char* last, double v);

}  // namespace opspace
