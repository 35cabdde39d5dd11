#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

std::optional<Want> pushing_want(Specialty s, TaskType task, SubTask sub) {
  if (s != Specialty::Pusher) return std::nullopt;  // the adjusters stand by at their rest points
  const bool push = task == TaskType::Push && sub != SubTask::TurnedCw && sub != SubTask::TurnedCcw &&
                    sub != SubTask::DriftedLeft && sub != SubTask::DriftedRight;
  const bool rotation_push = task == TaskType::Rotate && sub == SubTask::TemporaryPush;
  if (!push && !rotation_push) return std::nullopt;
  return Want{PointType::PushBalance, Behavior::Pushing, true};
}

Outcome pushing(const Situation& s, const Want& want) { return work_at_point(s, want, Behavior::Pushing); }

}  // namespace rp::robot
