#pragma once
// The drive: turns a seek's steering into the force a robot applies. A
// proportional part changes the velocity by the steering in one step for
// the robot's own mass; an integral part along the desired direction holds
// the speed against a load (M, a crowd), up to the force limit. The
// integral belongs to one target: a new target starts it from zero.
// Units: px, px/s, N, s.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/robot/seek.hpp"

#include <cstdint>
#include <optional>

namespace rp::robot {

struct RobotParams;

/// What a robot is driving to, for the drive's integral.
enum class DriveTarget : std::uint8_t {
  EntranceHold,     ///< its spawn, while the team leaves the entrance one by one
  TaxiWaypoint,     ///< a point of its taxiing path
  TurnHold,         ///< where it waits for its turn to go round M
  LaneWaypoint,     ///< a point of its repositioning path
  StabilizerPoint,  ///< a balance, rotation or rest point of the stabilizer tool
};

/// A target of the drive: its kind and which one (waypoints left on the
/// path, or the stabilizer point's PointType).
struct DriveKey {
  DriveTarget kind = DriveTarget::EntranceHold;
  int index = 0;
  friend bool operator==(const DriveKey&, const DriveKey&) = default;
};

class Drive {
 public:
  explicit Drive(const RobotParams& params);

  /// Drive to `key` from now on; a target other than the last one resets the
  /// integral.
  void retarget(const DriveKey& key);
  /// The force for this step, N, at most `force_limit` (0: MAX_FORCE).
  geom::Vec2 force(const Seek& seek, double force_limit = 0.0);
  /// The integral part, N.
  const geom::Vec2& integral() const { return integral_; }

 private:
  double mass_, px_per_metre_, time_step_, ki_, max_force_;
  std::optional<DriveKey> key_;
  geom::Vec2 integral_{0, 0};
};

}  // namespace rp::robot
