#pragma once
// Reynolds seek (thesis Algorithm 4.8) as a pure function: the desired
// velocity points straight at the target at the given speed, and the
// steering is what the robot's velocity lacks of it. Units: px, px/s.

#include "rigorpush/common/geometry.hpp"

namespace rp::robot {

struct Seek {
  geom::Vec2 desired{0, 0};  ///< px/s, Algorithm 4.8 line 3
  geom::Vec2 steer{0, 0};    ///< px/s, line 4 before the force limit (the drive applies it)
};

/// Seek `target` from `position` at `speed` (px/s). With `arrive_radius` >
/// 0 (px) the desired speed falls linearly inside that radius, so a robot
/// parks on a rest point instead of orbiting it.
Seek seek(const geom::Vec2& position, const geom::Vec2& velocity, const geom::Vec2& target, double speed,
          double arrive_radius = 0.0);

}  // namespace rp::robot
