#include "rigorpush/robot/seek.hpp"

#include <algorithm>

namespace rp::robot {

Seek seek(const geom::Vec2& position, const geom::Vec2& velocity, const geom::Vec2& target, double speed,
          double arrive_radius) {
  const geom::Vec2 to = target - position;
  const double dist = to.norm();
  Seek s;
  if (dist > 1e-6) {
    double v = speed;
    if (arrive_radius > 0.0) v *= std::min(1.0, dist / arrive_radius);
    s.desired = to / dist * v;
  }
  s.steer = s.desired - velocity;
  return s;
}

}  // namespace rp::robot
