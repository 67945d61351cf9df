// The parse of a YAML text with checks on each event as its node tree is built (yaml_util.cpp,
// yaml_tree.hpp: one parse for checks and tree), so that any input
// within kMaxInputBytes parses in bounded time and memory with a message that says which limit
// it passed, and a file the tree would silently misread (a duplicate key: yaml-cpp keeps the
// first) is refused. Each failure is one line "<file>:<line>: [key '<path>': ]<message>".
#pragma once

#include <cstddef>
#include <string>

#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/node/node.h>

namespace opspace::yaml_guard {

/// Maps and sequences nested in one another (a scenario uses 4; yaml-cpp itself stops at about
/// 500 levels with "bad file").
constexpr int kMaxNesting = 64;
/// Entries of one map or elements of one sequence (waypoints, potentials, scenarios, ...).
constexpr std::size_t kMaxEntries = 10000;
/// Nodes of a document once its aliases are expanded (an alias "bomb" of a few lines can stand
/// for billions of nodes; a real config has a few hundred).
constexpr std::size_t kMaxNodes = 1000000;
/// Characters of a key: YAML's own limit for an implicit key (YAML 1.2, 7.4.2), which yaml-cpp
/// reports as "illegal map value".
constexpr std::size_t kMaxKeyChars = 1024;
/// Tokens (words and the indicator characters of kIndicators) yaml-cpp's scanner may hold before
/// its parser sees them: it keeps every token of a flow collection that may still turn out to be
/// a key ("[...]: x") and of a line, about 140 bytes each (a top-level "[1, 1, ...]" of 16 MiB
/// took 4 GB). 200000 is a 10000-waypoint trajectory written as one flow sequence.
constexpr std::size_t kMaxPendingTokens = 200000;
constexpr const char* kIndicators = "[]{},:?-&*!|>'\"%#";

/// The document's node tree (an invalid node when the text holds none), from one pass over the
/// parser's events that refuses nesting, entries, nodes, key lengths and held tokens beyond the
/// limits above, an alias inside the node it names (a cycle, which would make every later walk
/// of the tree recurse forever), and a key given twice in one map, each before the tree grows.
YAML::Node parse(const std::string& text, const std::string& file);

/// The message of a yaml-cpp error: its line, with "nesting deeper than" for its depth limit and
/// the key-length limit for a key too long to be one.
std::string syntaxMessage(const YAML::Exception& e, const std::string& text,
                          const std::string& file);

}  // namespace opspace::yaml_guard
