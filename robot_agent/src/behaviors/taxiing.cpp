#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

Outcome Taxiing::propose(const Situation& s) {
  const RobotParams& p = s.params;
  if (phase_ == Phase::NeedPath) {
    if (!home_) home_ = s.self.position;
    if (s.info.taxi_path->empty()) {
      // Not released yet (the controller lets the team leave the entrance
      // one by one): hold the place it woke up at, against robots brushing
      // past, and ask again next step.
      return Proposal{Behavior::Waiting,
                      Motion{*home_, 0.5 * p.max_speed, true, {DriveTarget::EntranceHold, 0}, 0.0, false}};
    }
    path_.assign(s.info.taxi_path->begin(), s.info.taxi_path->end());
    phase_ = Phase::Taxiing;
  }
  if (phase_ == Phase::Taxiing) {
    while (!path_.empty() && (path_.front() - s.self.position).norm() < p.diameter) path_.pop_front();
    if (!path_.empty()) {
      const int left = static_cast<int>(path_.size());
      return Proposal{Behavior::Taxiing,
                      Motion{path_.front(), p.max_speed, left == 1, {DriveTarget::TaxiWaypoint, left}, 0.0, true}};
    }
    phase_ = Phase::Done;
  }
  return {};
}

}  // namespace rp::robot
