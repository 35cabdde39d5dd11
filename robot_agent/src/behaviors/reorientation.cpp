#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

std::optional<Want> reorientation_want(Specialty s, TaskType task, SubTask sub) {
  if (task != TaskType::Push || (sub != SubTask::TurnedCw && sub != SubTask::TurnedCcw)) return std::nullopt;
  // The thesis reorients with the left adjusters alone, which shoves M
  // sideways as much as it turns it; a couple of both sides at the rotation
  // points turns it in place (M turned clockwise: a counter-clockwise
  // couple). The pushers are pulled back to p_r.
  return couple_want(s, sub == SubTask::TurnedCw, Behavior::Reorientation);
}

Outcome reorientation(const Situation& s, const Want& want) { return work_at_point(s, want, Behavior::Reorientation); }

}  // namespace rp::robot
