#pragma once
// One robot's mind (thesis §4.3.1): the behaviours, their arbitration in
// Figure 30's priority order (Algorithm 4.7), Reynolds seek (Algorithm 4.8)
// and the drive that turns the seek's steering into a force.
//
// A robot knows only its specialty, its own state, and what the controller
// tells it. Each time-step the node asks the brain what it needs to know,
// asks the controller, and lets the brain decide; a decision that needs an
// answer the brain did not predict asks again (rare: task changes).
//
// Units: px, px/s, N, s.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <variant>
#include <vector>

namespace rp::robot {

struct RobotParams {
  double diameter = 10.0;         ///< px
  double mass = 0.5;              ///< kg
  double max_speed = 50.0;        ///< px/s, MAX_SPEED
  double max_force = 10.0;        ///< N, MAX_FORCE
  double boost_factor = 2.0;      ///< MAX_FORCE multiplier while boosting through a crowd
  double px_per_metre = 100.0;    ///< the world's scale, to turn px/s into m/s for forces
  double time_step = 1.0 / 60.0;  ///< s
  /// Integral gain of the drive, N per (m/s) per s: lets a robot hold its
  /// desired speed while it pushes a load, up to MAX_FORCE.
  double drive_ki = 240.0;
};

struct SelfState {
  std::uint32_t step = 0;
  geom::Vec2 position{0, 0};  ///< px
  geom::Vec2 velocity{0, 0};  ///< px/s
};

/// What the controller answered this step (merged over the step's rounds).
struct ControllerInfo {
  bool have_task = false;
  TaskType task = TaskType::None;
  SubTask subtask = SubTask::None;
  int rotation_dir = 0;
  double speed_scale = 1.0;
  std::map<PointType, geom::Vec2> points;
  std::optional<PointType> visibility_of;
  bool visible = false;
  std::optional<std::vector<geom::Vec2>> reposition_path;
  std::optional<std::vector<geom::Vec2>> taxi_path;
  std::optional<bool> collision;
};

struct Needs {
  std::uint8_t queries = 0;  ///< rp::query bits
  std::vector<PointType> targets;
  PointType visibility_target = PointType::PushRest;
  bool empty() const { return queries == 0; }
};

struct Decision {
  geom::Vec2 force{0, 0};  ///< N
  std::uint8_t flags = 0;  ///< rp::command_flags
  Behavior behavior = Behavior::Waiting;
  std::optional<geom::Vec2> target;  ///< where the robot is heading, px (for logs and tests)
};

class RobotBrain {
 public:
  RobotBrain(Specialty specialty, RobotParams params);

  /// What to ask in the first round of a step: predicted from the last step.
  Needs initial_needs() const;
  /// Runs the arbiter. Returns what it still needs to know, or the command.
  /// Internal state changes only when a Decision is returned.
  std::variant<Needs, Decision> decide(const SelfState& self, const ControllerInfo& info);

  Specialty specialty() const { return specialty_; }
  bool taxiing() const { return phase_ != Phase::Working; }

  /// The point a robot of `s` seeks for a task and sub-task, the behaviour
  /// that chooses it, and whether it lies on M (a balance point, pushed
  /// against) or off it (a rest point, parked at).
  struct Want {
    PointType point;
    Behavior behavior;
    bool balance;
  };
  static Want wanted_point(Specialty s, TaskType task, SubTask sub, int rotation_dir);

 private:
  enum class Phase { NeedTaxiPath, Taxiing, Working };

  /// Seek `target` (px) at `speed` (px/s) with a drive force of at most
  /// `force_limit` N (0: MAX_FORCE).
  Decision seek(const SelfState& self, const geom::Vec2& target, double speed, bool arrive, int target_id,
                double force_limit = 0.0);

  Specialty specialty_;
  RobotParams params_;
  Phase phase_ = Phase::NeedTaxiPath;
  std::deque<geom::Vec2> taxi_path_;
  std::optional<geom::Vec2> home_;  ///< where it first found itself (its spawn), px
  std::deque<geom::Vec2> reposition_path_;
  std::optional<geom::Vec2> hold_;  ///< where it waits for its turn to go round M, px
  std::optional<PointType> reposition_for_;
  std::uint32_t reposition_since_ = 0;
  PointType last_want_ = PointType::PushRest;
  int last_target_id_ = -1;
  geom::Vec2 integral_{0, 0};  ///< N
};

}  // namespace rp::robot
