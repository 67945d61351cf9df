// What the fuzz targets share: a finding aborts with its reason (libFuzzer keeps the input as a
// crash-* reproducer), and an exception that is not a documented input error is one.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace opspace::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "opspace fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) finding(what);
}

/// The contract of an input error's message: one line (no control characters) naming the file.
inline void checkMessage(const std::string& m, const std::string& file) {
  require(m.rfind(file, 0) == 0, "message does not start with the file name: " + m);
  for (const char c : m)
    require(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f,
            "control character in the message: " + m);
}

/// Runs `body`; an exception escaping it is a finding (the input error was caught earlier).
template <class Body>
void expectNoThrow(const char* stage, Body&& body) {
  try {
    body();
  } catch (const std::exception& e) {
    finding(std::string(stage) + " threw: " + e.what());
  } catch (...) {
    finding(std::string(stage) + " threw a non-std exception");
  }
}

}  // namespace opspace::fuzz
