// SingularWindowCache: the same window as following the path, for every shipped scenario and
// twin; a key that ignores what the path does not read (seed, controller, conditions) and
// changes with everything it does read; the oldest path evicted past the capacity.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "opspace/config/scenario_yaml.hpp"
#include "opspace/runner/singular_window.hpp"

namespace opspace {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shippedScenarios() {
  std::vector<std::string> files;
  for (const char* dir : {"", "/ideal", "/ur5e"})
    for (const auto& e :
         fs::directory_iterator(OPSPACE_SOURCE_DIR "/configs/scenarios" + std::string(dir)))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

bool sameWindow(const std::optional<TimeWindow>& a, const std::optional<TimeWindow>& b) {
  return a.has_value() == b.has_value() &&
         (!a || (a->start_s == b->start_s && a->end_s == b->end_s));
}

TEST(WindowCache, GivesTheWindowOfFollowingThePathForEveryShippedScenario) {
  SingularWindowCache cache;
  const std::vector<std::string> files = shippedScenarios();
  ASSERT_GE(files.size(), 30u);
  for (int pass = 0; pass < 2; ++pass)  // the second from the cache (up to its capacity)
    for (const std::string& f : files) {
      const Scenario s = loadScenario(f);
      EXPECT_TRUE(sameWindow(runSingularWindow(s, nullptr, &cache), runSingularWindow(s))) << f;
    }
  // A twin follows its sibling's path: sibling and twin make one path, so there are hits.
  EXPECT_GT(cache.hits(), 0) << "misses " << cache.misses();
}

Scenario base() {
  return loadScenario(OPSPACE_SOURCE_DIR "/configs/scenarios/wrist_escape.yaml");
}

TEST(WindowCache, KeyIgnoresWhatThePathDoesNotRead) {
  const std::string key = pathWindowKey(base());
  const std::vector<std::function<void(Scenario&)>> changes = {
      [](Scenario& s) { s.seed += 1; },
      [](Scenario& s) { s.strategy.name = "dls"; },
      [](Scenario& s) { s.potentials.clear(); },
      [](Scenario& s) { s.imperfections.q_noise_std_rad = 1e-3; },
      [](Scenario& s) { s.imperfections.model_mass_error_pct = 10.0; },
      [](Scenario& s) { s.gains.kp_pos *= 2.0; },
      [](Scenario& s) { s.plant.engine = "mujoco"; },
      [](Scenario& s) { s.name = "other"; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    Scenario s = base();
    changes[i](s);
    EXPECT_EQ(pathWindowKey(s), key) << "change " << i;
  }
}

TEST(WindowCache, KeyChangesWithEveryInputThePathReads) {
  const std::string key = pathWindowKey(base());
  const std::vector<std::function<void(Scenario&)>> changes = {
      [](Scenario& s) { s.q0[4] += 1e-12; },
      [](Scenario& s) { s.rate_hz = 500.0; },
      [](Scenario& s) { s.duration_s += 0.001; },
      [](Scenario& s) { s.waypoints[0].duration_s += 0.1; },
      [](Scenario& s) { s.waypoints[0].delta_rotation_deg.x() += 1e-9; },
      [](Scenario& s) { s.waypoints[0].delta_position_m.z() += 1e-9; },
      [](Scenario& s) { s.waypoints[0].frame = "0"; },
      [](Scenario& s) { s.waypoints[0].position_m = Vec3(0.5, 0.1, 0.2); },
      [](Scenario& s) { s.waypoints.push_back(s.waypoints[0]); },
      [](Scenario& s) { s.robot.joints[2].a_m += 1e-9; },
      [](Scenario& s) { s.robot.joints[3].d_m += 1e-9; },
      [](Scenario& s) { s.robot.joints[4].q_max_rad -= 0.1; },
      [](Scenario& s) { s.robot.joints[0].origin = Iso3::Identity(); },
      [](Scenario& s) { s.robot.links[5].mass_kg += 0.1; },
      [](Scenario& s) { s.robot.gravity_mps2.z() = -9.8; },
  };
  for (std::size_t i = 0; i < changes.size(); ++i) {
    Scenario s = base();
    changes[i](s);
    EXPECT_NE(pathWindowKey(s), key) << "change " << i;
  }
}

TEST(WindowCache, KeepsTheLastPathsOnly) {
  SingularWindowCache cache;
  Scenario s = base();
  s.duration_s = 0.05;  // 50 cycles a path
  const auto with = [&](int i) {
    Scenario t = s;
    t.q0[0] += 0.01 * i;
    return cache.computePathWindow(t);
  };
  for (int i = 0; i <= static_cast<int>(SingularWindowCache::kCapacity); ++i) with(i);
  EXPECT_EQ(cache.misses(), static_cast<long>(SingularWindowCache::kCapacity) + 1);
  with(static_cast<int>(SingularWindowCache::kCapacity));  // the newest: kept
  EXPECT_EQ(cache.hits(), 1);
  with(0);  // the oldest: evicted
  EXPECT_EQ(cache.misses(), static_cast<long>(SingularWindowCache::kCapacity) + 2);
}

}  // namespace
}  // namespace opspace
