#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

std::optional<Want> rotating_want(Specialty s, TaskType task, SubTask sub, int rotation_dir) {
  if (task != TaskType::Rotate || sub == SubTask::TemporaryPush) return std::nullopt;
  return couple_want(s, rotation_dir > 0, Behavior::Rotating);
}

Outcome rotating(const Situation& s, const Want& want) { return work_at_point(s, want, Behavior::Rotating); }

}  // namespace rp::robot
