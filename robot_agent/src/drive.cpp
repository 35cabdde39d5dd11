#include "rigorpush/robot/drive.hpp"

#include "rigorpush/robot/robot_brain.hpp"

#include <algorithm>

namespace rp::robot {

using geom::Vec2;

Drive::Drive(const RobotParams& p)
    : mass_(p.mass), px_per_metre_(p.px_per_metre), time_step_(p.time_step), ki_(p.drive_ki), max_force_(p.max_force) {}

void Drive::retarget(const DriveKey& key) {
  if (key_ != key) integral_ = {0, 0};
  key_ = key;
}

Vec2 Drive::force(const Seek& seek, double force_limit) {
  const double k = 1.0 / px_per_metre_;
  const Vec2 dir = seek.desired.norm() > 1e-9 ? Vec2(seek.desired.normalized()) : Vec2{0, 0};
  const double along = seek.steer.dot(dir) * k;  // m/s short of the desired speed
  double i_along = integral_.dot(dir) + ki_ * along * time_step_;
  const double limit = force_limit > 0.0 ? force_limit : max_force_;
  i_along = std::clamp(i_along, 0.0, limit);
  integral_ = dir * i_along;
  Vec2 force = seek.steer * (k * mass_ / time_step_) + integral_;
  if (force.norm() > limit) force = force.normalized() * limit;
  return force;
}

}  // namespace rp::robot
