#include "rigorpush/robot/seek.hpp"

#include <algorithm>

namespace rp::robot {

Seek seek(const geom::Vec2& position, const geom::Vec2& velocity, const geom::Vec2& target, double speed,
          double arrive_radius, const geom::Vec2& carry) {
  const geom::Vec2 to = target - position;
  const double dist = to.norm();
  Seek s;
  if (dist > 1e-6) {
    double v = speed;
    if (arrive_radius > 0.0) v *= std::min(1.0, dist / arrive_radius);
    s.desired = to / dist * v;
  }
  s.desired += carry;
  if (s.desired.norm() > speed && speed > 0.0) s.desired = s.desired.normalized() * speed;
  s.steer = s.desired - velocity;
  return s;
}

geom::Vec2 target_velocity(const geom::Vec2& last, const geom::Vec2& now, double dt, double max_move) {
  const geom::Vec2 moved = now - last;
  if (dt <= 0.0 || moved.norm() > max_move) return {0, 0};
  return moved / dt;
}

}  // namespace rp::robot
