#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

std::optional<Want> reorientation_want(Specialty s, TaskType task, SubTask sub) {
  if (task != TaskType::Push || (sub != SubTask::TurnedCw && sub != SubTask::TurnedCcw)) return std::nullopt;
  // The thesis reorients with the left adjusters alone, which shoves M
  // sideways as much as it turns it; a couple of both sides at the rotation
  // points turns it in place (M turned clockwise: a counter-clockwise
  // couple). The pushers are pulled back to p_r.
  const bool ccw = sub == SubTask::TurnedCw;
  switch (s) {
    case Specialty::Pusher:
      return Want{PointType::PushRest, Behavior::Reorientation, false};
    case Specialty::LeftAdjuster:
      return Want{ccw ? PointType::LeftRotCcw : PointType::LeftRotCw, Behavior::Reorientation, true};
    case Specialty::RightAdjuster:
      return Want{ccw ? PointType::RightRotCcw : PointType::RightRotCw, Behavior::Reorientation, true};
  }
  return std::nullopt;
}

Outcome reorientation(const Situation& s, const Want& want) { return work_at_point(s, want, Behavior::Reorientation); }

}  // namespace rp::robot
