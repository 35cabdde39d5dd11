#include "rigorpush/robot/lockstep_follower.hpp"

namespace rp::robot {

LockstepFollower::State LockstepFollower::on_state(std::uint32_t step) {
  if (step_ && step == *step_) return State::Repeat;
  if (step_ && step < *step_) return State::Old;
  step_ = step;
  return State::New;
}

std::uint32_t LockstepFollower::send(TimePoint now) {
  sent_ = now;
  return ++seq_;
}

bool LockstepFollower::resend_due(TimePoint now) {
  if (now - sent_ <= retry_) return false;
  sent_ = now;
  return true;
}

}  // namespace rp::robot
