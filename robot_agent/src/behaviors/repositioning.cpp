#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

Outcome Repositioning::propose(const Situation& s, const Want& want) {
  if (!s.info.visible) return hidden(s, want);
  path_.clear();
  path_for_.reset();
  hold_.reset();
  return work_at_point(s, want, Behavior::Repositioning);  // a rest point in view
}

Outcome Repositioning::hidden(const Situation& s, const Want& want) {
  const RobotParams& p = s.params;
  const ControllerInfo& info = s.info;
  const bool fresh = path_for_ == want.point && !path_.empty() && s.self.step - path_since_ < kPathFreshSteps;
  if (!fresh && !info.reposition_path) {
    Needs n;
    n.queries = query::kRepositionPath | query::kVisibility;
    n.visibility_target = want.point;
    return n;
  }
  if (!fresh && info.reposition_path->empty()) {
    // Not its turn yet (a team goes round M one by one): hold where it was
    // told so, and ask again next step. It holds firmly: a waiting robot
    // that yields is the one pushed into M (holding with a quarter of
    // MAX_FORCE took exp1 at 48 robots from 1.5 to 2.1 px of push
    // deviation, exp3 from 1.6 to 2.9).
    if (!hold_) hold_ = s.self.position;
    return Proposal{Behavior::Repositioning,
                    Motion{*hold_, 0.5 * p.max_speed, true, {DriveTarget::TurnHold, 0}, 0.0, true}};
  }
  hold_.reset();
  if (!fresh) {
    path_.assign(info.reposition_path->begin(), info.reposition_path->end());
    path_for_ = want.point;
    path_since_ = s.self.step;
  }
  // Follow the lane closely: cutting a waypoint early cuts its corner
  // towards M.
  while (path_.size() > 1 && (path_.front() - s.self.position).norm() < 0.3 * p.diameter) path_.pop_front();
  const int left = static_cast<int>(path_.size());
  return Proposal{Behavior::Repositioning,
                  Motion{path_.front(), p.max_speed, false, {DriveTarget::LaneWaypoint, left}, 0.0, true}};
}

}  // namespace rp::robot
