// The readers of the scenario keys the table cannot read by type alone (scenario_keys.cpp names
// them): names, paths, joint vectors, waypoints, plugins; and the checks they share with it.
#pragma once

#include <cmath>
#include <string>

#include "opspace/config/scenario.hpp"
#include "opspace/config/yaml_node.hpp"

namespace opspace::scenario_read {

/// Degrees to radians, as the joint and rotation keys in degrees are read.
constexpr double kDeg = M_PI / 180.0;

/// `p` relative to `dir` (absolute and empty paths as they are).
std::string resolvePath(const std::string& dir, const std::string& p);
/// A number in (0, max].
double positive(const YamlNode& n, double max);
/// A segment duration: a number in (0, max], at least 1 ms.
double segmentDuration(const YamlNode& n, double max);
/// Refuses a nonzero encoder resolution finer than 1e-9 rad (block: imperfections).
void checkQuantum(const YamlNode& block, const Scenario& s);
/// Refuses engine mujoco with rotor_mount parent (block: plant).
void checkRotorMount(const YamlNode& block, const Scenario& s);

// kCustom readers (ScenarioKey::read).
void readName(const YamlNode& n, const std::string& dir, Scenario& s);
void readRobot(const YamlNode& n, const std::string& dir, Scenario& s);
void readInitial(const YamlNode& n, const std::string& dir, Scenario& s);
void readTrajectory(const YamlNode& n, const std::string& dir, Scenario& s);
void readStrategy(const YamlNode& n, const std::string& dir, Scenario& s);
void readPotentials(const YamlNode& n, const std::string& dir, Scenario& s);
void readPluginDirs(const YamlNode& n, const std::string& dir, Scenario& s);
void readWindowFrom(const YamlNode& n, const std::string& dir, Scenario& s);

}  // namespace opspace::scenario_read
