#pragma once
// What a person sees of a run, drawn from the DDS samples: the still part
// (workspace, obstacles, M, M' and the plan) and one frame per world sample
// (M's pose, each robot and its winning behaviour, the stabilizer's target
// points, M's deviation from the path). Pure: no DDS. Two renderings share
// it: foxglove.SceneUpdate messages (JSON) for the recorder's /scene channel
// and the viewer page's JSON.
//
// Units: px and radians as in the scenario; Foxglove gets metres at
// kFoxgloveMetresPerPx (1 px = 1 cm), so a 1000-px workspace is 10 m wide.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rp::recorder {

inline constexpr double kFoxgloveMetresPerPx = 0.01;

struct SceneStatic {
  std::string name;
  double width = 0.0, height = 0.0;  ///< px
  std::vector<geom::Polygon> obstacles;
  geom::Polygon object;           ///< M about C, px
  geom::Polygon buffered_object;  ///< M' about C, px
  double object_diameter = 1.0;   ///< px
  double robot_diameter = 10.0;   ///< px
  geom::Pose start, goal;
  std::vector<geom::Pose> plan;  ///< empty until the plan arrives
};

SceneStatic scene_static(const scenario::Scenario& s);

struct SceneRobot {
  std::uint16_t id = 0;
  std::uint8_t behavior = 0;  ///< rp::Behavior
  bool lost = false;
  geom::Vec2 position{0, 0};
};

struct SceneTarget {
  std::uint8_t type = 0;  ///< rp::PointType
  geom::Vec2 point{0, 0};
};

struct SceneFrame {
  std::uint32_t step = 0;
  geom::Pose object;
  std::vector<SceneRobot> robots;
  std::vector<SceneTarget> targets;
  double deviation = 0.0;  ///< px from the plan (PathProgress)
  double progress = 0.0;   ///< 0..1 of the path
  std::uint16_t task = 0, tasks = 0;
  std::uint8_t phase = 0;  ///< RunStatus phase
};

/// "#rrggbb" of a behaviour (rp::Behavior code), one table for every picture.
std::string behavior_color(std::uint8_t behavior);

/// foxglove.SceneUpdate messages (JSON) of a run's frames, the still
/// entities included in each so that a seek in Foxglove's 3D panel shows the
/// whole scene at once; their JSON made once.
class FoxgloveScene {
 public:
  explicit FoxgloveScene(const SceneStatic& still);
  /// `time_ns`: the message's log time.
  std::string update(const SceneFrame& f, std::uint64_t time_ns) const;
  std::size_t plan_size() const { return still_.plan.size(); }

 private:
  SceneStatic still_;
  std::string workspace_, path_;  ///< their lines, JSON
};

/// One update without keeping the still part (tests, a single frame).
std::string foxglove_scene_update(const SceneStatic& s, const SceneFrame& f, std::uint64_t time_ns);
/// The JSON Schema of foxglove.SceneUpdate's fields used above.
const std::string& foxglove_scene_update_schema();

/// The viewer page's still scene and one frame, compact JSON.
nlohmann::json view_static_json(const SceneStatic& s);
nlohmann::json view_frame_json(const SceneFrame& f);

/// The targets of a step: the distinct target points of the robots' last
/// replies (each robot is told the points its task needs).
class TargetBoard {
 public:
  void set(std::uint16_t robot, std::vector<SceneTarget> targets);
  std::vector<SceneTarget> all() const;

 private:
  std::vector<std::pair<std::uint16_t, std::vector<SceneTarget>>> by_robot_;
};

}  // namespace rp::recorder

#include "rigorpush/controller/progress.hpp"

#include <memory>
#include <optional>

namespace rp::recorder {

/// Follows a run's samples (decoded to plain values) and makes a frame of
/// each world sample: M's deviation and share of the path from the plan,
/// the task from the run status, the targets from the robots' replies.
class SceneTracker {
 public:
  explicit SceneTracker(SceneStatic still) : still_(std::move(still)) {}
  void on_plan(std::vector<geom::Pose> plan);
  void on_status(std::uint8_t phase, std::uint16_t task, std::uint16_t tasks);
  void on_targets(std::uint16_t robot, std::vector<SceneTarget> targets) { targets_.set(robot, std::move(targets)); }
  /// `f` carries step, object and robots; the rest is filled in.
  SceneFrame on_world(SceneFrame f);
  const SceneStatic& still() const { return still_; }
  bool have_plan() const { return progress_ != nullptr; }
  /// The last world sample's frame with the status as it is now (a run's
  /// end comes after its last world sample); nullopt before any.
  std::optional<SceneFrame> last_frame() const;
  /// The last world sample's step (nullopt before any) and the run's phase
  /// now: what last_frame() would say, without copying the frame.
  std::optional<std::uint32_t> last_step() const { return last_ ? std::optional(last_->step) : std::nullopt; }
  std::uint8_t phase() const { return phase_; }

 private:
  SceneStatic still_;
  std::unique_ptr<controller::PathProgress> progress_;
  TargetBoard targets_;
  std::optional<SceneFrame> last_;
  std::uint8_t phase_ = 0;
  std::uint16_t task_ = 0, tasks_ = 0;
};

}  // namespace rp::recorder
