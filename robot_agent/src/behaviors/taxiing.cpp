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
    path_task_ = s.info.task;
    phase_ = Phase::Taxiing;
  }
  if (phase_ == Phase::Taxiing) {
    if (auto asked = refresh_path(s)) return *asked;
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

std::optional<Needs> Taxiing::refresh_path(const Situation& s) {
  // A reposition is where the rest slots move to the next task's frame
  // (within a task, and from a reposition to its task, they stay). Sent to
  // a rotation's rest slot, a robot still taxiing when the rotation ended
  // drove on to it and back round M to the push's (exp2 at 48 robots: 336
  // steps of reposition, 73 at 3 robots). It asks each step until the
  // controller gives a path (it checks a robot's way only every few
  // steps), on the old one meanwhile.
  if (s.info.task != path_task_ && s.info.task == TaskType::Reposition) replan_ = true;
  path_task_ = s.info.task;
  if (!replan_) return std::nullopt;
  if (!s.info.taxi_path) {
    Needs n;
    n.queries = query::kTaxiPath;
    return n;
  }
  if (!s.info.taxi_path->empty()) {
    path_.assign(s.info.taxi_path->begin(), s.info.taxi_path->end());
    replan_ = false;
  }
  return std::nullopt;
}

}  // namespace rp::robot
