#include "snapshot_frames.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "opspace/config/json_writer.hpp"
#include "opspace/config/names.hpp"
#include "opspace/config/yaml_node.hpp"
#include "opspace/math/error.hpp"
#include "view_frames.hpp"

namespace opspace::cli {

namespace {

constexpr int kTrailEvery = 10;  // cycles between two points of the path so far

SnapshotFrame frameAt(double at, const CycleView& c, const std::vector<Vec3>& trail) {
  SnapshotFrame f;
  f.at = at;
  f.frame = toViewFrame(c);
  f.trail = trail;
  f.trail.push_back(c.actual.translation());
  return f;
}

Eigen::VectorXd finite(const Eigen::VectorXd& v) {  // JSON has no NaN: a lost direction is 0
  return v.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
}

void points(JsonWriter& w, const std::vector<Vec3>& ps) {
  w.beginArray();
  for (const Vec3& p : ps) w.value(finite(p));
  w.endArray();
}

std::vector<Vec3> readPoints(const YamlNode& n) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(n.at(i).asVec3());
  return out;
}

void writeFrame(JsonWriter& w, const SnapshotFrame& f) {
  const sim::ViewFrame& v = f.frame;
  w.beginObject();
  w.key("at").value(f.at);
  w.key("t").value(v.t);
  w.key("q").value(finite(v.q));
  w.key("desired_p").value(finite(v.desired.translation()));
  Eigen::Matrix3d r = v.desired.linear();
  w.key("desired_R").value(finite(Eigen::Map<Eigen::VectorXd>(r.data(), 9)));  // column-major
  w.key("mode").value(v.mode);
  w.key("strategy_active").value(static_cast<long>(v.strategy_active));
  w.key("host_active").value(static_cast<long>(v.host_active));
  w.key("head_dir").value(finite(v.directions.head_dir));
  w.key("elbow_dir").value(finite(v.directions.elbow_dir));
  w.key("wrist_dir").value(finite(v.directions.wrist_dir));
  w.key("trail");
  points(w, f.trail);
  w.endObject();
}

SnapshotFrame readFrame(const YamlNode& n) {
  n.requireOnlyKeys({"at", "t", "q", "desired_p", "desired_R", "mode", "strategy_active",
                     "host_active", "head_dir", "elbow_dir", "wrist_dir", "trail"});
  SnapshotFrame f;
  sim::ViewFrame& v = f.frame;
  f.at = n.at("at").asDoubleIn(0.0, 1e9);
  v.t = n.at("t").asDouble();
  v.q = n.at("q").asVec6();
  const std::vector<double> r = n.at("desired_R").asDoubles(9);
  v.desired.linear() = Eigen::Map<const Eigen::Matrix3d>(r.data());
  v.desired.translation() = n.at("desired_p").asVec3();
  v.mode = n.at("mode").asString();
  v.strategy_active = static_cast<unsigned>(n.at("strategy_active").asIntIn(0, 7));
  v.host_active = static_cast<unsigned>(n.at("host_active").asIntIn(0, 7));
  v.directions.head_dir = n.at("head_dir").asVec3();
  v.directions.elbow_dir = n.at("elbow_dir").asVec3();
  v.directions.wrist_dir = n.at("wrist_dir").asVec3();
  v.directions.active = v.strategy_active | v.host_active;
  f.trail = readPoints(n.at("trail"));
  return f;
}

}  // namespace

SnapshotRecorder::SnapshotRecorder(const Scenario& s) {
  base_.scenario = s.name;
  base_.robot_file = std::filesystem::absolute(s.robot_file).lexically_normal().string();
  base_.desired_path = desiredPath(s);
  mid_t_ = 0.5 * s.duration_s;
  mid_cycle_ = std::clamp(std::lround(mid_t_ / s.dt()), 0L, std::max(0L, s.cycles() - 1));
}

void SnapshotRecorder::observe(const CycleView& c) {
  const long k = k_++;
  if (k % kTrailEvery == 0) trail_.push_back(c.actual.translation());
  if (k == 0) {
    start_ = {frameAt(0.0, c, trail_)};
    start_singular_ = c.host_singular;  // starts singular: its middle shows more
  } else if (c.host_singular && singular_.empty() && !start_singular_) {
    singular_ = {frameAt(c.t, c, trail_)};
  }
  if (k == mid_cycle_) mid_ = {frameAt(mid_t_, c, trail_)};
  last_ = toViewFrame(c);
}

SnapshotFrames SnapshotRecorder::result() const {
  SnapshotFrames f = base_;
  if (start_.empty()) return f;
  f.frames = start_;
  if (!singular_.empty())
    f.frames.push_back(singular_.front());
  else if (!mid_.empty())
    f.frames.push_back(mid_.front());
  else  // the run ended first (diverged): its last cycle
    f.frames.push_back(SnapshotFrame{mid_t_, last_, trail_});
  return f;
}

std::string snapshotFramesJson(const SnapshotFrames& f) {
  JsonWriter w(10, false);
  w.beginObject();
  w.key("scenario").value(f.scenario);
  w.key("robot").value(f.robot_file);
  w.key("desired_path");
  points(w, f.desired_path);
  w.key("frames").beginArray();
  for (const SnapshotFrame& s : f.frames) writeFrame(w, s);
  w.endArray();
  w.endObject();
  return w.str() + "\n";
}

SnapshotFrames readSnapshotFrames(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  root.requireOnlyKeys({"scenario", "robot", "desired_path", "frames"});
  SnapshotFrames f;
  f.scenario = checkedName(root.at("scenario"));  // it names the pictures
  f.robot_file = root.at("robot").asString();
  f.desired_path = readPoints(root.at("desired_path"));
  const YamlNode frames = root.at("frames");
  for (std::size_t i = 0; i < frames.size(); ++i) f.frames.push_back(readFrame(frames.at(i)));
  return f;
}

}  // namespace opspace::cli
