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
/// parks on a rest point instead of orbiting it. `carry` (px/s) is the
/// target's own velocity, added so a robot parked on a point that moves
/// (a rest slot riding beside M) keeps it instead of trailing it by
/// arrive_radius × its speed share; the desired speed stays within `speed`.
Seek seek(const geom::Vec2& position, const geom::Vec2& velocity, const geom::Vec2& target, double speed,
          double arrive_radius = 0.0, const geom::Vec2& carry = {0, 0});

/// px/s: how fast a target went from `last` to `now` in `dt` s; zero for a
/// move of more than `max_move` px, which is a new point, not motion.
geom::Vec2 target_velocity(const geom::Vec2& last, const geom::Vec2& now, double dt, double max_move);

}  // namespace rp::robot
