// libFuzzer target: the bytes as a scenario, parsed from memory as if it were a file of
// configs/scenarios/ (so that the shipped robot and base files resolve). ConfigError naming that
// file on one line is the loader's only answer to bad input; anything else (another exception, a
// sanitizer report, a hang) is a finding. An accepted scenario then goes through what
// `opspace run` does before its first cycle, bar loading plugins (not deterministic, not
// in-process safe): the controller model, the trajectory and the hash of the resolved config.
#include <cstddef>
#include <cstdint>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz_check.hpp"
#include "opspace/config/scenario.hpp"
#include "opspace/config/scenario_yaml.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"
#include "opspace/math/robot_model.hpp"
#include "opspace/math/trajectory.hpp"

using namespace opspace;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = OPSPACE_SOURCE_DIR "/configs/scenarios";
  const std::string file = dir + "/fuzz_scenario.yaml";
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  try {
    s = parseScenario(YamlNode::loadString(text, file), dir);
  } catch (const ConfigError& e) {
    fuzz::checkMessage(e.what(), file);
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("loader threw ") + typeid(e).name() + ": " + e.what());
  }

  fuzz::expectNoThrow("the run's set-up of an accepted scenario", [&] {
    require(s.cycles() >= 1 && s.cycles() <= 1000000, "control periods out of range");
    const Model model(perturbedModel(s, s.seed));
    Data m(model);
    computeAll(model, m, s.q0, s.qd0);
    require(m.A.allFinite() && m.b.allFinite() && m.g.allFinite(), "non-finite model at q0");
    const Trajectory tr = buildTrajectory(s);
    auto finiteAt = [](const Trajectory& traj, double t, const char* which) {
      const TaskTarget target = traj.evaluate(t);
      require(
          target.pose.matrix().allFinite() && target.twist.allFinite() && target.accel.allFinite(),
          std::string("non-finite ") + which + " trajectory at t = " + std::to_string(t));
      return target;
    };
    // Each segment's start and middle (the first 64), the end and the run's last cycle.
    std::vector<double> times = {tr.endTime(), s.duration_s};
    double t0 = 0.0;
    for (std::size_t i = 0; i < s.waypoints.size() && i < 64; ++i) {
      times.push_back(t0);
      times.push_back(t0 + 0.5 * s.waypoints[i].duration_s);
      t0 += s.waypoints[i].duration_s;
    }
    for (const double t : times) finiteAt(tr, t, "the");
    // The paper's restart (Section 8), half way and after the end, as the runner makes it.
    for (const double t : {0.5 * tr.endTime(), tr.endTime() + 1.0}) {
      const TaskTarget at = finiteAt(tr, t, "the");
      const Trajectory r =
          tr.restartedFrom(t, at.pose, at.twist, at.accel, s.restart_min_duration_s);
      for (const double u : {t, t + 0.5 * s.restart_min_duration_s, r.endTime()})
        finiteAt(r, u, "a restarted");
    }
    require(hashText(canonicalText(s)).size() == 16, "hash of the wrong length");
  });
  return 0;
}
