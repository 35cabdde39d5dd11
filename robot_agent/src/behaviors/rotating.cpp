#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

std::optional<Want> rotating_want(Specialty s, TaskType task, SubTask sub, int rotation_dir) {
  if (task != TaskType::Rotate || sub == SubTask::TemporaryPush) return std::nullopt;
  const bool ccw = rotation_dir > 0;
  switch (s) {
    case Specialty::Pusher:
      return Want{PointType::PushRest, Behavior::Rotating, false};
    case Specialty::LeftAdjuster:
      return Want{ccw ? PointType::LeftRotCcw : PointType::LeftRotCw, Behavior::Rotating, true};
    case Specialty::RightAdjuster:
      return Want{ccw ? PointType::RightRotCcw : PointType::RightRotCw, Behavior::Rotating, true};
  }
  return std::nullopt;
}

Outcome rotating(const Situation& s, const Want& want) { return work_at_point(s, want, Behavior::Rotating); }

}  // namespace rp::robot
