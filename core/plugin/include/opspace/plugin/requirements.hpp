// What a plugin may require of the robot it runs on. A plugin class declares it with
//   static constexpr const char* kRequires = "puma_geometry";   // names, ','-separated
// (none: no declaration); the registration line exports it in PluginInfo::requirements, and the
// host refuses, before configure, a plugin whose requirement the robot model does not meet,
// naming both.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "opspace/math/robot_model.hpp"

namespace opspace {

struct RobotRequirement {
  const char* name;         ///< As plugins write it.
  const char* description;  ///< What it asks of the arm, for messages and `opspace plugins`.
  /// "" when `model` meets the requirement, else the first entry that does not.
  std::string (*mismatch)(const Model& model);
};

/// Every requirement this host knows (puma_geometry: opspace/puma/puma_geometry.hpp).
const std::vector<RobotRequirement>& robotRequirements();
/// The requirement named `name`, or nullptr.
const RobotRequirement* findRobotRequirement(const std::string& name);
/// The names of a requirement text ("a,b", spaces ignored; "" or nullptr: none).
std::vector<std::string> splitRequirements(const char* text);

namespace detail {
template <class T, class = void>
struct PluginRequires {
  static constexpr const char* value = "";
};
template <class T>
struct PluginRequires<T, std::void_t<decltype(T::kRequires)>> {
  static constexpr const char* value = T::kRequires;
};
}  // namespace detail

}  // namespace opspace
