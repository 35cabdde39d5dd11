#pragma once
// The controller's side of the robot conversation (thesis Algorithm 4.4 and
// §4.3.1): current task, target points by type, visibility, repositioning
// and taxiing paths, collision check. Answers depend only on the world of
// the step being answered and the request, so a run is deterministic.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/navigation.hpp"
#include "rigorpush/controller/path_monitor.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace rp::controller {

struct Query {
  std::uint16_t robot_id = 0;
  std::uint32_t step = 0;
  std::uint8_t queries = 0;  ///< rp::query bits
  geom::Vec2 position{0, 0};
  std::vector<PointType> targets;
  PointType visibility_target = PointType::PushRest;
};

struct Answer {
  ReplyStatus status = ReplyStatus::Ok;
  std::optional<Specialty> specialty;
  geom::Vec2 spawn{0, 0};
  std::uint16_t task_index = 0;
  TaskType task_type = TaskType::None;
  SubTask subtask = SubTask::None;
  int rotation_dir = 0;
  double object_theta = 0.0;
  double axis_angle = 0.0;
  double speed_scale = 1.0;
  std::vector<std::pair<PointType, geom::Vec2>> points;
  bool visible = false;
  bool collision = false;
  std::vector<geom::Vec2> path;
  /// The robot's working point is a place to stand by: a spare of its team.
  bool standby = false;
};

/// Where every robot is this step (id -> position), from rp/world.
using RobotPositions = std::map<std::uint16_t, geom::Vec2>;

class TargetProvider {
 public:
  /// Longest a robot whose turn to go round M has come waits for its way to
  /// clear (time-steps).
  static constexpr std::int64_t kWayWaitSteps = 240;

  /// `taxi_interval_steps`: steps between two robots leaving the entrance.
  TargetProvider(const Fleet& fleet, const PathMonitor& monitor, const Navigator& nav, double robot_diameter,
                 int taxi_interval_steps = 15);

  /// Answers one request for the current step. `object` is M's placed polygon.
  Answer answer(const Query& q, const geom::Polygon& object, const geom::Pose& object_pose,
                const RobotPositions& robots) const;

 private:
  geom::Vec2 outward_normal(PointType t) const;
  /// Whether the asking robot sees its point `q.visibility_target`.
  bool visible(const Query& q, Specialty s, const geom::Polygon& object) const;
  /// The asking robot's own slot of point `t`, px.
  geom::Vec2 point_for(const Query& q, Specialty s, PointType t) const;
  /// Its lane round M to its target, empty while its turn has not come.
  std::vector<geom::Vec2> reposition_path(const Query& q, Specialty s, const geom::Polygon& object, const geom::Vec2& centre,
                                          const RobotPositions& robots) const;
  /// Its way from the entrance to its rest slot, empty until it is
  /// released: at its turn, or earlier once nobody else (`robots`) stands
  /// within a diameter of the first kTaxiLookAhead diameters of its way.
  std::vector<geom::Vec2> taxi_path(const Query& q, const Member& m, const geom::Polygon& object,
                                    const geom::Pose& pose, const RobotPositions& robots) const;
  static constexpr int kTaxiCheckSteps = 5;
  /// Robot diameters of its way a robot leaving early needs clear: a
  /// spawn lattice's two rows ahead (1.5 diameters apart) and a diameter
  /// more, so it never sets off into a robot still waiting.
  static constexpr double kTaxiLookAhead = 4.0;
  /// The collision check of Behaviour 4.10: another robot within 1.05
  /// diameters, unless the robot touches M (`object`, world px): within
  /// kTouchingM diameters of it, a spin would drive M like a wheel.
  bool crowded(const Query& q, const RobotPositions& robots, const geom::Polygon& object) const;
  static constexpr double kTouchingM = 0.7;  ///< robot diameters from M's boundary to the robot's centre

  const Fleet& fleet_;
  const PathMonitor& monitor_;
  const Navigator& nav_;
  double robot_diameter_;
  int taxi_interval_steps_;
};

}  // namespace rp::controller
