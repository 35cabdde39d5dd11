#include "rigorpush/controller/path_monitor.hpp"

#include <algorithm>
#include <cmath>

namespace rp::controller {

using geom::Vec2;

MonitorParams MonitorParams::from_scenario(const scenario::Scenario& s) {
  MonitorParams p;
  p.align_epsilon = s.controller.align_epsilon;
  p.orient_epsilon = s.controller.orient_epsilon;
  p.rotation_recentre = s.controller.rotation_recentre;
  p.push_end_tolerance = s.controller.push_end_tolerance;
  p.final_tolerance = std::hypot(p.push_end_tolerance, p.align_epsilon);
  p.angle_tolerance = s.controller.angle_tolerance;
  p.ready_timeout_steps = s.controller.ready_timeout_steps;
  p.robot_diameter = s.robots.diameter;
  p.slow_distance = 3.0 * s.robots.diameter;
  return p;
}

PathMonitor::PathMonitor(std::vector<Task> tasks, geom::Polygon shape, StabilizerParams sp, MonitorParams mp)
    : tasks_(std::move(tasks)), stabilizer_(std::move(shape), sp), params_(mp) {
  // Room for a final re-centre, so appending it never moves the task a
  // reference in update() points at.
  tasks_.reserve(tasks_.size() + 2);
  for (const Task& t : tasks_) {
    if (t.type == TaskType::Push) total_length_ += t.length();
  }
  done_task_.type = TaskType::Done;
  if (!tasks_.empty()) {
    // After the last task robots keep the last frame.
    const Task& last = tasks_.back();
    done_task_.from = done_task_.to = last.to;
    done_task_.axis =
        last.type == TaskType::Rotate ? geom::rotate(last.axis, last.target_theta - last.theta) : last.axis;
    done_task_.theta = done_task_.target_theta = last.target_theta;
  }
}

const Task& PathMonitor::task() const { return index_ < tasks_.size() ? tasks_[index_] : done_task_; }

const Task& PathMonitor::frame_task() const {
  if (index_ < tasks_.size() && tasks_[index_].type == TaskType::Reposition && index_ + 1 < tasks_.size()) {
    return tasks_[index_ + 1];
  }
  return task();
}

PointType PathMonitor::rest_point(Specialty s) const {
  switch (s) {
    case Specialty::Pusher:
      return PointType::PushRest;
    case Specialty::LeftAdjuster:
      return PointType::LeftRest;
    case Specialty::RightAdjuster:
      return PointType::RightRest;
  }
  return PointType::PushRest;
}

double PathMonitor::speed_scale(Specialty s, const std::optional<RobotView>& robot) const {
  const Task& t = task();
  auto ramp = [&](double err, double full) { return std::clamp(err / full, params_.min_speed_scale, 1.0); };
  if (couple_active()) {
    // A rotation, and a reorientation during a push, are turned by a couple:
    // the two adjusters push at opposite ends of M (the pushers stand back).
    // The thesis reorients with the left adjuster alone, which shoves M
    // sideways as much as it turns it, and a team of them much more.
    if (s == Specialty::Pusher) return 1.0;
    if (robot && formation_standby(stabilizer_, couple_point(s), slot(robot->id, s), params_.robot_diameter)) {
      // Standing by at its rest slot: park there.
      return off_slot(couple_point(s), *robot) < params_.robot_diameter ? 0.0 : params_.correcting_speed_scale;
    }
    // The couple starts only when both sides are manned: a side that
    // arrives first waits at its point instead of shoving M alone.
    if (!couple_manned_ && robot && off_slot(couple_point(s), *robot) < kMannedRadius * params_.robot_diameter) {
      return 0.0;
    }
    // Slowing the turn as the target heading nears lets the 0.5° window
    // catch it (at full speed M turns more than a degree per step).
    const double base =
        t.type == TaskType::Rotate
            ? std::min(params_.rotate_speed_scale, ramp(rotation_remaining_, params_.rotate_slow_angle))
            : std::min(params_.rotate_speed_scale, ramp(std::abs(heading_error_), 4.0 * params_.orient_epsilon));
    // Hold C in place: the couple's two pushes are never exactly equal, and
    // whatever the difference beats the floor's friction moves C. The side
    // whose push direction C has drifted along eases off (the other side
    // then pushes C back), in proportion to the drift: from p_i in a
    // rotation, from the segment's line in a reorientation.
    const Vec2 push_dir = -stabilizer_.world_normal(couple_point(s));
    const Vec2 c = object_.position();
    const Task& ft = frame_task();
    const Vec2 ref =
        t.type == TaskType::Rotate ? Vec2(tasks_[index_].from) : Vec2(c - Vec2{-ft.axis.y(), ft.axis.x()} * lateral_);
    const double along = (c - ref).dot(push_dir);
    // Full easing (that side stops) at a drift of two ε: a couple that keeps
    // C on its point within about a pixel.
    const double gain = 1.0 / std::max(1e-6, 2.0 * params_.align_epsilon);
    return base * std::clamp(1.0 - gain * along, 0.0, 2.0);
  }
  if (t.type == TaskType::Rotate) {
    // Temporary push back to p_i: the pushers push, slowing as C nears it.
    if (s != Specialty::Pusher) return 1.0;
    return std::min(params_.correcting_speed_scale, ramp(deviation_, 2.0 * params_.rotation_recentre));
  }
  if (t.type != TaskType::Push) return 1.0;
  switch (subtask_) {
    case SubTask::DriftedLeft:
    case SubTask::DriftedRight:
      if (s != Specialty::Pusher) return ramp(std::abs(lateral_), 4.0 * params_.align_epsilon);
      {
        // A back edge that is not square to the push (a diamond, a
        // polygon's oblique side) pushes M sideways as well as forward: the
        // pushers ease off as the drift grows and stand still beyond three
        // ε, so the adjuster's correction wins instead of chasing it.
        const double ease =
            std::clamp(1.0 - (std::abs(lateral_) - params_.align_epsilon) / (2.0 * params_.align_epsilon), 0.0, 1.0);
        if (remaining_ <= params_.push_end_tolerance) return 0.0;
        return ease * std::min(params_.correcting_speed_scale, ramp(remaining_, params_.slow_distance));
      }
    default:
      break;
  }
  if (s != Specialty::Pusher) return 1.0;
  if (remaining_ <= params_.push_end_tolerance) return 0.0;  // at the end: hold while the adjusters finish
  return std::min(params_.cruise_speed_scale, ramp(remaining_, params_.slow_distance));
}

double PathMonitor::progress() const {
  if (total_length_ <= 0.0) return finished_ ? 1.0 : 0.0;
  double along = done_length_;
  const Task& t = task();
  if (t.type == TaskType::Push) along += std::clamp(t.length() - remaining_, 0.0, t.length());
  return std::clamp(along / total_length_, 0.0, 1.0);
}

void PathMonitor::begin_task(std::uint32_t step, const std::vector<RobotView>& robots) {
  task_started_ = step;
  reposition_order_.clear();
  if (index_ < tasks_.size() && tasks_[index_].type == TaskType::Reposition) {
    // The order each team leaves in: outermost first. Each goes round in a
    // lane no nearer M than itself (Navigator::reposition_path), so it passes
    // outside the inner ones still holding; leaving nearest first, the inner
    // ones stepped out into the rows behind them and a row pushed its inner
    // neighbour into M (the maze at 48 robots: 3.9% push deviation, 1.4%
    // outermost first).
    const geom::Polygon m = geom::transform(stabilizer_.shape(), object_);
    std::map<Specialty, std::vector<std::pair<double, std::uint16_t>>> by_team;
    for (const RobotView& r : robots) {
      if (r.lost) continue;
      const double d = geom::distance_point_convex(r.position, m);
      by_team[r.specialty].emplace_back(-d, r.id);
    }
    for (auto& [s, team] : by_team) {
      std::sort(team.begin(), team.end());
      for (std::size_t i = 0; i < team.size(); ++i) reposition_order_[team[i].second] = static_cast<int>(i);
    }
  }
  subtask_ = SubTask::None;
  couple_manned_ = false;
  couple_wait_since_ = step;
  stabilizer_.reset_memory();
  if (index_ >= tasks_.size()) settle_started_ = step;
}

void PathMonitor::append_final_recentre(const Vec2& c) {
  final_recentre_added_ = true;
  const Task& last = tasks_.back();
  Task push;
  push.type = TaskType::Push;
  push.from = c;
  push.to = last.to;
  push.theta = push.target_theta = last.target_theta;
  push.axis = (last.to - c).normalized();
  push.path_index = last.path_index + 1;
  Task reposition = push;
  reposition.type = TaskType::Reposition;
  reposition.to = c;
  tasks_.push_back(reposition);
  tasks_.push_back(push);
  total_length_ += push.length();
  done_task_.axis = push.axis;
}

void PathMonitor::update_stabilizer() {
  if (subtask_ == SubTask::TemporaryPush) {
    // Algorithm 4.6: a temporary stabilizer tool whose push runs from where
    // C is towards p_i, fixed in M's body when the push began.
    stabilizer_.update(object_, temp_axis_body_);
    return;
  }
  const Task& ft = frame_task();
  stabilizer_.update(object_, geom::rotate(ft.axis, -ft.theta));
}

std::int64_t PathMonitor::steps_since_turn(std::uint16_t id, std::uint32_t step) const {
  const auto it = reposition_order_.find(id);
  if (index_ >= tasks_.size() || tasks_[index_].type != TaskType::Reposition || it == reposition_order_.end()) {
    return kLongSince;
  }
  return static_cast<std::int64_t>(step) - task_started_ -
         static_cast<std::int64_t>(it->second) * params_.reposition_interval_steps;
}

bool PathMonitor::couple_active() const {
  const Task& t = task();
  if (t.type == TaskType::Rotate) return subtask_ == SubTask::None;
  return t.type == TaskType::Push && (subtask_ == SubTask::TurnedCw || subtask_ == SubTask::TurnedCcw);
}

bool PathMonitor::couple_manned(const std::vector<RobotView>& robots) const {
  bool left = false, right = false;
  for (const RobotView& r : robots) {
    if (r.lost || r.specialty == Specialty::Pusher) continue;
    if (formation_standby(stabilizer_, couple_point(r.specialty), slot(r.id, r.specialty), params_.robot_diameter)) {
      continue;
    }
    const bool near = off_slot(couple_point(r.specialty), r) < kMannedRadius * params_.robot_diameter;
    (r.specialty == Specialty::LeftAdjuster ? left : right) |= near;
  }
  return left && right;
}

PointType PathMonitor::couple_point(Specialty s) const {
  // M turned clockwise needs a counter-clockwise correction and vice versa.
  const bool ccw = task().type == TaskType::Push ? subtask_ == SubTask::TurnedCw : frame_task().rotation_dir > 0;
  if (s == Specialty::LeftAdjuster) return ccw ? PointType::LeftRotCcw : PointType::LeftRotCw;
  return ccw ? PointType::RightRotCcw : PointType::RightRotCw;
}

TeamSlot PathMonitor::slot(std::uint16_t id, Specialty s) const {
  const auto it = teams_.find(s);
  return it == teams_.end() ? TeamSlot{} : team_slot(id, it->second);
}

Vec2 PathMonitor::point_for(PointType t, std::uint16_t id, Specialty s) const {
  return formation_point(stabilizer_, t, slot(id, s), params_.robot_diameter, free_);
}

double PathMonitor::off_slot(PointType t, const RobotView& r) const {
  return (r.position - point_for(t, r.id, r.specialty)).norm();
}

bool PathMonitor::robots_ready(const std::vector<RobotView>& robots) const {
  for (const RobotView& r : robots) {
    if (r.lost) continue;
    // Each member has a rest slot of its own (formation.hpp): ready means at it.
    if (off_slot(rest_point(r.specialty), r) > kReadyRadius * params_.robot_diameter) {
      return false;
    }
  }
  return true;
}

void PathMonitor::update(std::uint32_t step, const geom::Pose& object, const Vec2& velocity,
                         const std::vector<RobotView>& robots) {
  object_ = object;
  teams_.clear();
  for (const RobotView& r : robots) {
    if (!r.lost) teams_[r.specialty].push_back(r.id);
  }
  if (!started_) {
    started_ = true;
    begin_task(step, robots);
  }
  const Vec2 c = object.position();
  // Completing one task can complete the next in the same step (a push
  // already at its end); a few passes settle it.
  for (int pass = 0; pass < 4 && !finished_; ++pass) {
    update_stabilizer();
    if (index_ >= tasks_.size()) {
      const Task& last = done_task_;
      deviation_ = tasks_.empty() ? 0.0 : (c - last.to).norm();
      deviation_rotate_ = false;
      if (velocity.norm() < params_.settle_speed ||
          step - settle_started_ >= static_cast<std::uint32_t>(params_.settle_max_steps)) {
        finished_ = true;
      }
      return;
    }
    const Task& t = tasks_[index_];
    const Task& ft = frame_task();
    if (ft.type == TaskType::Push) {
      lateral_ = geom::cross(ft.axis, c - ft.from);
      remaining_ = (ft.to - c).dot(ft.axis);
      heading_error_ = geom::wrap_angle(object.theta - ft.theta);
      deviation_ = std::abs(lateral_);
      deviation_rotate_ = false;
    } else {
      lateral_ = 0.0;
      remaining_ = 0.0;
      heading_error_ = geom::wrap_angle(object.theta - ft.target_theta);
      rotation_remaining_ = ft.rotation_dir != 0 ? -heading_error_ * ft.rotation_dir : std::abs(heading_error_);
      deviation_ = (c - ft.from).norm();
      deviation_rotate_ = ft.type == TaskType::Rotate;
    }

    bool complete = false;
    switch (t.type) {
      case TaskType::Push:
        // The last push also waits for the adjusters to bring C onto the
        // line: its end is the goal.
        complete = remaining_ <= params_.push_end_tolerance &&
                   (index_ + 1 < tasks_.size() || std::abs(lateral_) <= params_.align_epsilon);
        break;
      case TaskType::Rotate:
        // Past the target counts as done too: the next push's reorientation
        // takes back a small overshoot, where waiting for the window again
        // would cost a whole extra turn.
        complete = rotation_remaining_ <= params_.angle_tolerance;
        break;
      case TaskType::Reposition:
        complete = robots_ready(robots);
        if (!complete && step - task_started_ >= static_cast<std::uint32_t>(params_.ready_timeout_steps)) {
          complete = true;
          timed_out_.clear();
          for (const RobotView& r : robots) {
            if (r.lost) continue;
            const double off = off_slot(rest_point(r.specialty), r);
            if (off > kReadyRadius * params_.robot_diameter) timed_out_.emplace_back(r.id, off);
          }
        }
        break;
      default:
        complete = true;
        break;
    }
    if (complete && index_ + 1 == tasks_.size() && !final_recentre_added_ &&
        (c - t.to).norm() > params_.final_tolerance) {
      // The last task left C off the goal: a rotation's couple drifts it, and
      // a push can overrun its end (a reorientation's couple creeps M along).
      append_final_recentre(c);
    }
    if (complete) {
      if (t.type == TaskType::Push) done_length_ += t.length();
      ++index_;
      begin_task(step, robots);
      continue;
    }

    // Sub-tasks: reorientation outranks realignment (Figure 30).
    const SubTask previous_subtask = subtask_;
    if (t.type == TaskType::Push) {
      const double he = heading_error_, la = lateral_;
      const double oe = params_.orient_epsilon, ae = params_.align_epsilon, rel = params_.release_fraction;
      const bool orienting = subtask_ == SubTask::TurnedCw || subtask_ == SubTask::TurnedCcw;
      const bool aligning = subtask_ == SubTask::DriftedLeft || subtask_ == SubTask::DriftedRight;
      // A couple still waiting to be manned is not stalled: it has not begun.
      if (orienting && (!couple_manned_ || std::abs(he) < orient_best_ - kProgressEpsilon)) {
        orient_best_ = std::abs(he);
        orient_best_step_ = step;
      }
      // A couple that has stopped gaining (friction beats its levers, a side
      // jammed short of its point) lets go and may not start again for as
      // long: the push goes on meanwhile and the next couple forms afresh,
      // where holding would stall the run for ever.
      const bool stalled = orienting && step - orient_best_step_ >= kOrientStallSteps;
      if (stalled) orient_blocked_until_ = step + kOrientRestSteps;
      // Nor does the hysteresis outrank a drift: a couple on non-parallel
      // edges slides M as it turns, and within the threshold the drift is
      // the larger error (exp3 at 48: 2.8 px while the heading sat at 0.48°).
      const bool drifting = std::abs(he) <= oe && std::abs(la) > ae;
      if (orienting && std::abs(he) > rel * oe && !stalled && !drifting) {
        // Keep going until the heading is well inside its threshold, the
        // way the error now says (a turn that overshot comes back).
        subtask_ = he < 0 ? SubTask::TurnedCw : SubTask::TurnedCcw;
      } else if (std::abs(he) > oe && step >= orient_blocked_until_) {
        subtask_ = he < 0 ? SubTask::TurnedCw : SubTask::TurnedCcw;
      } else if (aligning && std::abs(la) > rel * ae) {
        subtask_ = la < 0 ? SubTask::DriftedRight : SubTask::DriftedLeft;
      } else if (std::abs(la) > ae) {
        subtask_ = la < 0 ? SubTask::DriftedRight : SubTask::DriftedLeft;
      } else {
        subtask_ = SubTask::None;
      }
    } else if (t.type == TaskType::Rotate) {
      const double off = (c - t.from).norm();
      const bool pushing_back = subtask_ == SubTask::TemporaryPush;
      // The temporary push is a push task of its own from where C was to
      // p_i: it ends at p_i's foot on its line even if C is not exactly
      // back (a new one starts, along the new direction, if still needed).
      const bool short_of_target = !pushing_back || (t.from - c).dot(temp_axis_world_) > params_.push_end_tolerance;
      if (short_of_target && (pushing_back ? off > params_.release_fraction * params_.rotation_recentre
                                           : off > params_.rotation_recentre)) {
        if (!pushing_back) {
          subtask_ = SubTask::TemporaryPush;
          temp_axis_world_ = (t.from - c).normalized();
          temp_axis_body_ = geom::rotate(temp_axis_world_, -object.theta);
          stabilizer_.reset_memory();
          update_stabilizer();
        }
      } else if (pushing_back) {
        subtask_ = SubTask::None;
        couple_manned_ = false;
        couple_wait_since_ = step;
        stabilizer_.reset_memory();
        update_stabilizer();
      }
    } else {
      subtask_ = SubTask::None;
    }
    if (subtask_ != previous_subtask) {
      couple_manned_ = false;
      couple_wait_since_ = step;
      orient_best_ = std::abs(heading_error_);
      orient_best_step_ = step;
    }
    if (couple_active() && !couple_manned_) {
      couple_manned_ = couple_manned(robots) || step - couple_wait_since_ >= kMannedTimeoutSteps;
    }
    return;
  }
}

}  // namespace rp::controller
