#include "rigorpush/robot/robot_brain.hpp"

#include <algorithm>
#include <cmath>

namespace rp::robot {

using geom::Vec2;

namespace {
constexpr double kStallSpeedShare = 0.25;  ///< below this share of its desired speed a pushing robot is stalled
}  // namespace

RobotBrain::RobotBrain(Specialty specialty, RobotParams params) : specialty_(specialty), params_(params) {}

RobotBrain::Want RobotBrain::wanted_point(Specialty s, TaskType task, SubTask sub, int rotation_dir) {
  const bool reorient = sub == SubTask::TurnedCw || sub == SubTask::TurnedCcw;
  const bool realign = sub == SubTask::DriftedLeft || sub == SubTask::DriftedRight;
  if (task == TaskType::Push) {
    switch (s) {
      case Specialty::Pusher:
        // Reorientation pulls the pushers back (Behavior 4.12); realignment
        // keeps them pushing (Behavior 4.13).
        if (reorient) return {PointType::PushRest, Behavior::Reorientation, false};
        if (realign) return {PointType::PushBalance, Behavior::Realignment, true};
        return {PointType::PushBalance, Behavior::Pushing, true};
      case Specialty::LeftAdjuster:
        // Reorientation turns M back by a couple of the two adjusters at the
        // rotation points (M turned clockwise: a counter-clockwise couple).
        if (sub == SubTask::TurnedCw) return {PointType::LeftRotCcw, Behavior::Reorientation, true};
        if (sub == SubTask::TurnedCcw) return {PointType::LeftRotCw, Behavior::Reorientation, true};
        if (sub == SubTask::DriftedLeft) return {PointType::LeftBalance, Behavior::Realignment, true};
        if (sub == SubTask::DriftedRight) return {PointType::LeftRest, Behavior::Realignment, false};
        return {PointType::LeftRest, Behavior::Repositioning, false};
      case Specialty::RightAdjuster:
        if (sub == SubTask::TurnedCw) return {PointType::RightRotCcw, Behavior::Reorientation, true};
        if (sub == SubTask::TurnedCcw) return {PointType::RightRotCw, Behavior::Reorientation, true};
        if (sub == SubTask::DriftedRight) return {PointType::RightBalance, Behavior::Realignment, true};
        if (sub == SubTask::DriftedLeft) return {PointType::RightRest, Behavior::Realignment, false};
        return {PointType::RightRest, Behavior::Repositioning, false};
    }
  }
  if (task == TaskType::Rotate && sub != SubTask::TemporaryPush) {
    const bool ccw = rotation_dir > 0;
    switch (s) {
      case Specialty::Pusher:
        return {PointType::PushRest, Behavior::Rotating, false};
      case Specialty::LeftAdjuster:
        return {ccw ? PointType::LeftRotCcw : PointType::LeftRotCw, Behavior::Rotating, true};
      case Specialty::RightAdjuster:
        return {ccw ? PointType::RightRotCcw : PointType::RightRotCw, Behavior::Rotating, true};
    }
  }
  if (task == TaskType::Rotate) {
    // The temporary push of Algorithm 4.6: a push back to p_i with the
    // adjusters standing by.
    switch (s) {
      case Specialty::Pusher:
        return {PointType::PushBalance, Behavior::Pushing, true};
      case Specialty::LeftAdjuster:
        return {PointType::LeftRest, Behavior::Repositioning, false};
      case Specialty::RightAdjuster:
        return {PointType::RightRest, Behavior::Repositioning, false};
    }
  }
  // Repositioning, settling, or anything else: each robot to its rest point.
  switch (s) {
    case Specialty::Pusher:
      return {PointType::PushRest, Behavior::Repositioning, false};
    case Specialty::LeftAdjuster:
      return {PointType::LeftRest, Behavior::Repositioning, false};
    case Specialty::RightAdjuster:
      return {PointType::RightRest, Behavior::Repositioning, false};
  }
  return {PointType::PushRest, Behavior::Repositioning, false};
}

Needs RobotBrain::initial_needs() const {
  Needs n;
  n.queries = query::kTask | query::kCollision;
  if (phase_ == Phase::NeedTaxiPath) {
    n.queries |= query::kTaxiPath;
    return n;
  }
  if (phase_ == Phase::Taxiing) return n;
  n.queries |= query::kTargets | query::kVisibility;
  n.targets = {last_want_};
  n.visibility_target = last_want_;
  return n;
}

Decision RobotBrain::seek(const SelfState& self, const Vec2& target, double speed, bool arrive, int target_id,
                          double force_limit) {
  // Reynolds seek (Algorithm 4.8): desired velocity straight at the target
  // at `speed`; arriving ones slow down inside two diameters so they park
  // instead of orbiting their point.
  const Vec2 to = target - self.position;
  const double dist = to.norm();
  Vec2 desired{0, 0};
  if (dist > 1e-6) {
    double v = speed;
    if (arrive) v *= std::min(1.0, dist / (2.0 * params_.diameter));
    desired = to / dist * v;
  }
  const Vec2 steer = desired - self.velocity;  // px/s
  // The drive: the force that makes the steering velocity change in one
  // step for the robot's own mass, plus an integral term along the desired
  // direction that holds the speed against a load (M, a crowd).
  if (target_id != last_target_id_) integral_ = {0, 0};
  last_target_id_ = target_id;
  const double k = 1.0 / params_.px_per_metre;
  const Vec2 dir = desired.norm() > 1e-9 ? Vec2(desired.normalized()) : Vec2{0, 0};
  const double along = steer.dot(dir) * k;  // m/s short of the desired speed
  double i_along = integral_.dot(dir) + params_.drive_ki * along * params_.time_step;
  const double limit = force_limit > 0.0 ? force_limit : params_.max_force;
  i_along = std::clamp(i_along, 0.0, limit);
  integral_ = dir * i_along;
  Vec2 force = steer * (k * params_.mass / params_.time_step) + integral_;
  if (force.norm() > limit) force = force.normalized() * limit;
  Decision d;
  d.force = force;
  d.target = target;
  return d;
}

std::variant<Needs, Decision> RobotBrain::decide(const SelfState& self, const ControllerInfo& info) {
  Needs needs;
  if (!info.have_task || !info.collision) needs.queries |= query::kTask | query::kCollision;
  const double reach = 0.5 * params_.diameter;

  // Taxiing (Behavior 4.11): follow the controller's path from the entrance.
  if (phase_ == Phase::NeedTaxiPath) {
    if (!info.taxi_path) {
      needs.queries |= query::kTaxiPath;
      return needs;
    }
    if (!needs.empty()) return needs;
    if (!home_) home_ = self.position;
    if (info.taxi_path->empty()) {
      // Not released yet (the controller lets the team leave the entrance
      // one by one): hold the place it woke up at, against robots brushing
      // past, and ask again next step.
      Decision d = seek(self, *home_, 0.5 * params_.max_speed, true, 999);
      d.behavior = Behavior::Waiting;
      return d;
    }
    taxi_path_.assign(info.taxi_path->begin(), info.taxi_path->end());
    phase_ = Phase::Taxiing;
  }
  if (!needs.empty()) return needs;
  const bool crowded = *info.collision;

  if (phase_ == Phase::Taxiing) {
    while (!taxi_path_.empty() && (taxi_path_.front() - self.position).norm() < params_.diameter)
      taxi_path_.pop_front();
    if (!taxi_path_.empty()) {
      Decision d = seek(self, taxi_path_.front(), params_.max_speed, taxi_path_.size() == 1,
                        1000 + static_cast<int>(taxi_path_.size()));
      d.behavior = Behavior::Taxiing;
      if (crowded) d.flags |= command_flags::kSpin;  // Behavior 4.10: spin out of a jam
      return d;
    }
    phase_ = Phase::Working;
  }

  const Want want = wanted_point(specialty_, info.task, info.subtask, info.rotation_dir);
  const auto point = info.points.find(want.point);
  if (point == info.points.end() || info.visibility_of != want.point) {
    needs.queries |= query::kTargets | query::kVisibility;
    needs.targets = {want.point};
    needs.visibility_target = want.point;
    return needs;
  }

  // Repositioning (Behavior 4.9): the target is hidden behind M, so go
  // round M along the controller's path until it comes into view.
  if (!info.visible) {
    const bool fresh =
        reposition_for_ == want.point && !reposition_path_.empty() && self.step - reposition_since_ < 120;
    if (!fresh && !info.reposition_path) {
      needs.queries |= query::kRepositionPath | query::kVisibility;
      needs.visibility_target = want.point;
      if (!info.points.count(want.point)) {
        needs.queries |= query::kTargets;
        needs.targets = {want.point};
      }
      return needs;
    }
    if (!fresh && info.reposition_path->empty()) {
      // Not its turn yet (a team goes round M one by one): hold where it
      // was told so, and ask again next step.
      // It holds firmly: a waiting robot that yields is the one pushed into
      // M (holding with a quarter of MAX_FORCE took exp1 at 48 robots from
      // 1.5 to 2.1 px of push deviation, exp3 from 1.6 to 2.9).
      if (!hold_) hold_ = self.position;
      Decision d = seek(self, *hold_, 0.5 * params_.max_speed, true, 998);
      d.behavior = Behavior::Repositioning;
      if (crowded) d.flags |= command_flags::kSpin;
      return d;
    }
    hold_.reset();
    if (!fresh) {
      reposition_path_.assign(info.reposition_path->begin(), info.reposition_path->end());
      reposition_for_ = want.point;
      reposition_since_ = self.step;
    }
    // Follow the lane closely: cutting a waypoint early cuts its corner
    // towards M.
    while (reposition_path_.size() > 1 && (reposition_path_.front() - self.position).norm() < 0.3 * params_.diameter) {
      reposition_path_.pop_front();
    }
    last_want_ = want.point;
    Decision d = seek(self, reposition_path_.front(), params_.max_speed, false,
                      2000 + static_cast<int>(reposition_path_.size()));
    d.behavior = Behavior::Repositioning;
    if (crowded) d.flags |= command_flags::kSpin;
    return d;
  }
  reposition_path_.clear();
  reposition_for_.reset();
  hold_.reset();
  last_want_ = want.point;

  const Vec2 target = point->second;
  const double speed = params_.max_speed * (want.balance ? std::clamp(info.speed_scale, 0.0, 1.0) : 1.0);
  // Avoiding's force boost for a robot pressed against M (§4.3.1), given to
  // a couple: at the rotation points of a short or uneven edge the levers
  // can be too short for two robots at MAX_FORCE to beat the floor's
  // friction torque, and M then stands still however long they push (the
  // maze's bar turned by its 40 px ends). A rotation's couple boosts
  // whenever pressed; a reorientation's only while stalled, because there
  // the couple's unbalanced part, doubled, slides M off the line as it turns
  // (exp3 at 48: 2.8 px).
  const bool touching = want.balance && (target - self.position).norm() < reach + 0.3 * params_.diameter;
  const bool stalled = self.velocity.norm() < kStallSpeedShare * speed;
  const bool pressed =
      touching && (want.behavior == Behavior::Rotating || (want.behavior == Behavior::Reorientation && stalled));
  Decision d = seek(self, target, speed, !want.balance, static_cast<int>(want.point),
                    pressed ? params_.max_force * params_.boost_factor : 0.0);
  if (d.force.norm() > params_.max_force + 1e-9) d.flags |= command_flags::kBoost;
  d.behavior = want.behavior;
  if (!want.balance && (target - self.position).norm() < reach + params_.diameter) d.behavior = Behavior::Waiting;
  if (!want.balance && crowded) d.flags |= command_flags::kSpin;
  return d;
}

}  // namespace rp::robot
