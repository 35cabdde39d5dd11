#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

std::optional<Want> realignment_want(Specialty s, TaskType task, SubTask sub) {
  if (task != TaskType::Push || (sub != SubTask::DriftedLeft && sub != SubTask::DriftedRight)) return std::nullopt;
  const bool left = sub == SubTask::DriftedLeft;
  switch (s) {
    case Specialty::Pusher:
      return Want{PointType::PushBalance, Behavior::Realignment, true};  // the pushers keep pushing
    case Specialty::LeftAdjuster:
      return left ? Want{PointType::LeftBalance, Behavior::Realignment, true}
                  : Want{PointType::LeftRest, Behavior::Realignment, false};
    case Specialty::RightAdjuster:
      return left ? Want{PointType::RightRest, Behavior::Realignment, false}
                  : Want{PointType::RightBalance, Behavior::Realignment, true};
  }
  return std::nullopt;
}

Outcome realignment(const Situation& s, const Want& want) { return work_at_point(s, want, Behavior::Realignment); }

}  // namespace rp::robot
