#pragma once
// The robot behaviours of thesis §4.3.1, one named unit each: what it needs
// to decide whether it applies, and the motion it commands when it does.
// The Arbiter (arbiter.hpp) asks them in Figure 30's priority order.
//
// A behaviour's outcome: it does not apply (std::monostate), it needs to
// know more from the controller first (Needs), or it proposes a motion.
// Units: px, px/s, N, steps.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/robot/drive.hpp"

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
  double boost_factor = 2.0;      ///< MAX_FORCE multiplier for a couple robot pressed against M
  /// N: the most a crowded robot moving freely pushes with (Avoiding); 0:
  /// MAX_FORCE.
  double crowd_force = 0.0;
  double px_per_metre = 100.0;    ///< the world's scale, to turn px/s into m/s for forces
  double time_step = 1.0 / 60.0;  ///< s
  /// Integral gain of the drive, N per (m/s) per s: lets a robot hold its
  /// desired speed while it pushes a load, up to MAX_FORCE.
  double drive_ki = 240.0;

  /// robots.{diameter, mass, max_speed, max_force, boost_factor} and
  /// physics.px_per_metre of the scenario; crowd_force from M's slide force
  /// (avoiding_crowd_force).
  static RobotParams from_scenario(const scenario::Scenario& s);
};

struct SelfState {
  std::uint32_t step = 0;
  geom::Vec2 position{0, 0};  ///< px
  geom::Vec2 velocity{0, 0};  ///< px/s
};

/// What the controller answered this step (merged over the step's rounds).
struct ControllerInfo {
  bool have_task = false;
  /// The specialty the controller has the robot hold now (it may switch
  /// on the fly, role_switch.hpp); empty: the one it registered with.
  std::optional<Specialty> specialty;
  TaskType task = TaskType::None;
  SubTask subtask = SubTask::None;
  int rotation_dir = 0;
  double speed_scale = 1.0;
  /// The controller has the robot stand by at its working point (a spare).
  bool standby = false;
  std::map<PointType, geom::Vec2> points;
  std::optional<PointType> visibility_of;
  bool visible = false;
  std::optional<std::vector<geom::Vec2>> reposition_path;
  std::optional<std::vector<geom::Vec2>> taxi_path;
  std::optional<bool> collision;
};

/// What to ask the controller (one gc_request).
struct Needs {
  std::uint8_t queries = 0;  ///< rp::query bits
  std::vector<PointType> targets;
  PointType visibility_target = PointType::PushRest;
  bool empty() const { return queries == 0; }
};

/// The stabilizer point a robot works at for a task and sub-task, the
/// behaviour that chooses it, and whether it lies on M (a balance point,
/// pushed against) or off it (a rest point, parked at).
struct Want {
  PointType point = PointType::PushRest;
  Behavior behavior = Behavior::Repositioning;
  bool balance = false;
  friend bool operator==(const Want&, const Want&) = default;
};

/// A seek order for the drive.
struct Motion {
  geom::Vec2 target{0, 0};  ///< px
  double speed = 0.0;       ///< px/s
  bool arrive = false;      ///< slow down near the target to park on it
  DriveKey key{};
  double force_limit = 0.0;  ///< N; 0: MAX_FORCE
  /// Moving freely (not pressed against M, not held at the entrance):
  /// Avoiding may spin it out of a crowd.
  bool avoidable = false;
};

struct Proposal {
  Behavior behavior = Behavior::Waiting;
  Motion motion;
};

using Outcome = std::variant<std::monostate, Needs, Proposal>;

/// Everything a behaviour may look at this step.
struct Situation {
  const SelfState& self;
  const ControllerInfo& info;
  Specialty specialty;
  const RobotParams& params;
  bool crowded;  ///< the controller's collision check (Behaviour 4.10)
};

/// Taxiing (Behaviour 4.11): from the entrance along the controller's path
/// to the robot's rest slot. Applies until the path's end; until the
/// controller releases the robot (an empty path) it holds its spawn and
/// waits. When a reposition begins on the way, the rest slot it was sent
/// to may have moved: it asks for a path again and keeps the old one until
/// the controller gives one.
class Taxiing {
 public:
  enum class Phase { NeedPath, Taxiing, Done };
  Phase phase() const { return phase_; }
  /// True while it still has to ask for its path.
  bool needs_path(const ControllerInfo& info) const { return phase_ == Phase::NeedPath && !info.taxi_path; }
  Outcome propose(const Situation& s);

 private:
  /// While taxiing: the request for a new path when a reposition has moved
  /// the rest slot and none has come yet; takes it when it comes.
  std::optional<Needs> refresh_path(const Situation& s);
  Phase phase_ = Phase::NeedPath;
  std::deque<geom::Vec2> path_;
  TaskType path_task_ = TaskType::None;  ///< the task of the last step seen
  bool replan_ = false;                  ///< the rest slot moved: a new path is due
  std::optional<geom::Vec2> home_;  ///< where it first found itself (its spawn), px
};

/// Avoiding (Behaviour 4.10): a crowded robot moving freely spins (the
/// spin channel; the force stays the one of the behaviour it rides on).
bool avoiding_applies(const Situation& s, const Motion& m);
/// The most a robot Avoiding pushes with, N: half the force that slides M
/// (`slide_force`, μ·m·g, N), at most MAX_FORCE (`max_force`, N).
double avoiding_crowd_force(double slide_force, double max_force);
/// The force limit of a motion Avoiding rides on, N (0: MAX_FORCE): its own
/// `force_limit`, at most `p.crowd_force`.
double avoiding_force_limit(const RobotParams& p, double force_limit);

/// Repositioning (Behaviour 4.9): its target hidden behind M, the robot goes
/// round M along the controller's lane (holding while its turn has not come);
/// in view, a rest point it is not parked at yet.
class Repositioning {
 public:
  /// A path the robot follows is asked again after this many steps.
  static constexpr std::uint32_t kPathFreshSteps = 120;
  Outcome propose(const Situation& s, const Want& want);

 private:
  Outcome hidden(const Situation& s, const Want& want);
  std::deque<geom::Vec2> path_;
  std::optional<geom::Vec2> hold_;  ///< where it waits for its turn to go round M, px
  std::optional<PointType> path_for_;
  std::uint32_t path_since_ = 0;
};

/// Reorientation (Behaviour 4.12, as a couple): M turned off its heading in
/// a push; the adjusters turn it back at the rotation points, the pushers
/// stand back at p_r.
std::optional<Want> reorientation_want(Specialty s, TaskType task, SubTask sub);
Outcome reorientation(const Situation& s, const Want& want);

/// Realignment (Behaviour 4.13): C drifted off its segment; the adjusters of
/// the side it drifted to push it back at their balance point, the others
/// rest, the pushers keep pushing.
std::optional<Want> realignment_want(Specialty s, TaskType task, SubTask sub);
Outcome realignment(const Situation& s, const Want& want);

/// Pushing (Behaviour 4.14): the pushers push at p_u (also the temporary
/// push of Algorithm 4.6 back onto p_i).
std::optional<Want> pushing_want(Specialty s, TaskType task, SubTask sub);
Outcome pushing(const Situation& s, const Want& want);

/// Rotating (Behaviour 4.15): the adjusters turn M by a couple at the
/// rotation points of its direction; the pushers stand back.
std::optional<Want> rotating_want(Specialty s, TaskType task, SubTask sub, int rotation_dir);
Outcome rotating(const Situation& s, const Want& want);

/// Waiting: no behaviour has work; the robot parks at its rest point.
Outcome waiting(const Situation& s, const Want& want);

/// The want of the behaviour that chooses one now (reorientation,
/// realignment, pushing, rotating), else the robot's rest point for
/// repositioning.
Want wanted_point(Specialty s, TaskType task, SubTask sub, int rotation_dir);
/// Repositioning to the robot's own rest point.
Want rest_want(Specialty s);

/// A couple's want for behaviour `b` turning M counter-clockwise (`ccw`) or
/// clockwise: the adjusters at their rotation points, the pushers at p_r.
Want couple_want(Specialty s, bool ccw, Behavior b);
/// The motion to the visible stabilizer point of `want` (with the couple's
/// boost when pressed against M).
Motion point_motion(const Situation& s, const Want& want);
/// px/s: how fast a robot `dist` px from its point on M may close (up to
/// MAX_SPEED while far; 0 once it touches). A balance point's motion goes
/// at the larger of this and its work's share.
double approach_speed(const RobotParams& p, double dist);
/// True when the robot stands parked at the rest point of `want` (within
/// half a diameter plus one of it).
bool parked(const Situation& s, const Want& want);
/// The outcome of behaviour `b` working at the point of `want`: it applies
/// when the want is its own and the robot is not parked there.
Outcome work_at_point(const Situation& s, const Want& want, Behavior b);

}  // namespace rp::robot
