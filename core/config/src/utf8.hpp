// UTF-8 well-formedness (Unicode 15, table 3-7), shared by the JSON writer (which replaces what
// is ill-formed) and the URDF loader (which refuses it).
#pragma once

#include <cstddef>
#include <string>

namespace opspace {

/// The UTF-8 sequence at s[i]: its length if well-formed (valid = true), else the length of its
/// longest well-formed prefix, at least 1 (valid = false). NUL counts as a well-formed character.
std::size_t utf8Length(const std::string& s, std::size_t i, bool& valid);

}  // namespace opspace
