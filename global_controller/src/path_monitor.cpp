#include "rigorpush/controller/path_monitor.hpp"

#include "rigorpush/common/push_rule.hpp"
#include "rigorpush/common/pose_filter.hpp"
#include "rigorpush/controller/role_switch.hpp"
#include "rigorpush/controller/team_sizing.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rp::controller {

using geom::Vec2;

namespace {

// The pushes a pusher can make through C: the edges' inward normals whose
// feet of the perpendicular from C lie on the edge's middle (PushRule).
std::vector<Vec2> square_pushes(const geom::Polygon& shape, double theta, double robot_diameter) {
  const PushRule rule{shape, robot_diameter};
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const Vec2 e = shape[(i + 1) % shape.size()] - shape[i];
    const Vec2 inward = geom::rotate(Vec2{-e.y(), e.x()}.normalized(), theta);
    if (rule.obliquity(theta, inward) <= 1e-6) out.push_back(inward);
  }
  return out;
}

}  // namespace

TemporaryLeg temporary_leg(const geom::Polygon& shape, const geom::Pose& object, const Vec2& target,
                           double robot_diameter, double min_gain) {
  const Vec2 w = target - object.position();
  const Vec2 wanted = w / std::max(w.norm(), 1e-12);
  // The square push nearest the way, to p_i's foot on it: along it C only
  // nears p_i. Where it is far off the way (a triangle's normals lie 120° or
  // more apart) the next leg, from the foot, is along another edge's normal:
  // alternating, the legs close in on p_i. Two legs summing to the way
  // would take C further off than it is whenever no normal lies within 60°
  // of the way. Only if no square push gains more than min_gain, along the
  // way itself (an arbitrary edge meets it, and that edge's normal carries M
  // off it): a leg gaining less ends the step it starts, and the next one
  // is the same (an obtuse triangle at 12 robots 0.70 px off p_i at its
  // target heading flipped sub-task every step, 4261 times).
  TemporaryLeg leg{wanted, target};
  double best_cos = std::min(1.0, min_gain / std::max(w.norm(), 1e-12));
  for (const Vec2& n : square_pushes(shape, object.theta, robot_diameter)) {
    if (n.dot(wanted) > best_cos) {
      best_cos = n.dot(wanted);
      leg.axis = n;
      leg.square = true;
    }
  }
  return leg;
}

MonitorParams MonitorParams::from_scenario(const scenario::Scenario& s) {
  MonitorParams p;
  // The sub-tasks' thresholds as the controller can test them: past the
  // estimate's noise (kNoiseMargin). Everything drawn from ε below (where
  // the pushers stand still, a sub-task's release) follows.
  const EstimateError noise = estimate_error(s);
  p.align_epsilon = s.controller.align_epsilon + kNoiseMargin * noise.position;
  p.orient_epsilon = s.controller.orient_epsilon + kNoiseMargin * noise.heading;
  // The thesis recentres a rotation 10 px off p_i, more than the rotation
  // bound (5% of M's diameter) of an M under 200 px: recentre at half the
  // bound instead, the other half for the overshoot while the pusher gets
  // there. A rotation ends with C within half the push bound, or the next
  // push starts out of its bound (an 8-gon 95 px across: 3.1 px, 3.4%).
  const double d = s.object_diameter();
  p.rotation_recentre = std::min(s.controller.rotation_recentre, 0.5 * scenario::kRotateDeviationBound * d);
  p.rotation_end_offset = 0.5 * scenario::kPushDeviationBound * d;
  // The pushers of a realignment ease off from ε and stand still at 3ε; on
  // an M under 100 px 3ε is past the push bound itself (a 61-px 9-gon
  // drifted 1.33 px, 2.2%): stop within three quarters of it, the rest for
  // M's slide while the adjuster comes in.
  p.push_stop_lateral = std::max(std::min(3.0 * p.align_epsilon, 0.75 * scenario::kPushDeviationBound * d),
                                 1.5 * p.align_epsilon);
  p.push_end_tolerance = s.controller.push_end_tolerance;
  // The last push may end hypot(end tolerance, ε) off the goal, more than
  // the final-error bound of an M under 71 px (a 61-px 9-gon ended 0.66 px
  // off, 1.08%): there one re-centring push follows from three quarters of it.
  p.final_window = 0.75 * scenario::kFinalErrorBound * d;
  p.final_tolerance = std::min(std::hypot(p.push_end_tolerance, p.align_epsilon), p.final_window);
  p.angle_tolerance = s.controller.angle_tolerance;
  // The friction joint's torque limit μ m g r̄ over M's moment m k² (both
  // in metres, physics_world.cpp): the rate a spin let go of decays at.
  const double k2 = geom::gyration_sq(s.object.vertices);
  if (k2 > 0.0) {
    p.spin_decel = s.object.floor_friction * s.physics.gravity * s.physics.px_per_metre *
                   geom::mean_radius(s.object.vertices) / k2;
  }
  p.ready_timeout_steps = s.controller.ready_timeout_steps;
  p.force = force_needs(s);
  p.robot_diameter = s.robots.diameter;
  p.slow_distance = 3.0 * s.robots.diameter;
  return p;
}

PathMonitor::PathMonitor(std::vector<Task> tasks, geom::Polygon shape, StabilizerParams sp, MonitorParams mp)
    : tasks_(std::move(tasks)),
      stabilizer_(std::move(shape), sp),
      params_(mp),
      speed_(mp),
      sweep_radius_(geom::sweep_radius(stabilizer_.shape())) {
  // Room for the final re-centres, so appending one never moves the task a
  // reference in update() points at.
  tasks_.reserve(tasks_.size() + 2 * kMaxFinalRecentres);
  for (const Task& t : tasks_) {
    if (t.type == TaskType::Push) total_length_ += t.length();
  }
  set_done_task();
}

void PathMonitor::set_done_task() {
  done_task_ = Task{};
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

PointType PathMonitor::rest_point(Specialty s) const { return rest_point_of(s); }

double PathMonitor::speed_scale(Specialty s, const std::optional<RobotView>& robot) const {
  const Task& t = task();
  if (couple_active()) return couple_speed(s, robot);
  if (t.type == TaskType::Rotate) return speed_.temporary_push(s, measure_);
  if (t.type != TaskType::Push) return 1.0;
  if (robot && push_spare(robot->id, s)) return speed_.standby(off_slot(rest_point_of(s), *robot));
  // Standing pushers leave a side too weak to slide M on its own stalled.
  Measure m = measure_;
  m.correction_slides = correction_slides();
  if (s == Specialty::Pusher && correction_pushes_back() && m.correction_slides && correction_at_m()) return 0.0;
  return speed_.push(s, subtask_, m);
}

bool PathMonitor::correction_at_m() const {
  const auto side = correcting_side();
  if (!side) return false;
  const auto team = teams_.find(*side);
  if (team == teams_.end()) return false;
  const PointType b = balance_point_of(*side);
  for (std::uint16_t id : team->second) {
    const auto at = positions_.find(id);
    if (push_spare(id, *side) || at == positions_.end()) continue;
    if (off_slot(b, RobotView{id, *side, at->second, false}) < kMannedRadius * params_.robot_diameter) return true;
  }
  return false;
}

bool PathMonitor::on_goal(double off) const {
  return off <= params_.final_tolerance || (!correction_slides() && off <= params_.final_window);
}

std::optional<Specialty> PathMonitor::correcting_side() const {
  if (subtask_ == SubTask::DriftedLeft) return Specialty::LeftAdjuster;
  if (subtask_ == SubTask::DriftedRight) return Specialty::RightAdjuster;
  return std::nullopt;
}

int PathMonitor::team_size(Specialty s) const {
  const auto it = teams_.find(s);
  return it == teams_.end() ? 0 : static_cast<int>(it->second.size());
}

int PathMonitor::team_workers(Specialty s) const { return push_workers(s, std::max(1, team_size(s))); }

bool PathMonitor::correction_slides() const {
  const auto side = correcting_side();
  return !side || team_workers(*side) * params_.force.per_pusher > params_.force.slide;
}

bool PathMonitor::correction_pushes_back() const {
  // A realignment on an edge whose normal leans back along the push (a
  // triangle's hypotenuse) presses M into the pushers: pushing on, however
  // slowly, a blocked pusher's drive presses with all of MAX_FORCE, and a
  // right triangle at 3 robots stood 2400 steps between the two. They stand
  // (and yield, robot side) while it realigns. An edge within the heading
  // tolerance of square to the push is square: a box's side tilted 0.4°
  // counted as leaning back, and its 8 pushers stood while its two
  // adjusters could not slide the 18-kg M (exp7_heavy, 12,000 steps).
  const auto side = correcting_side();
  return side && stabilizer_.world_normal(balance_point_of(*side)).dot(frame_task().axis) >
                     std::sin(params_.orient_epsilon);
}

bool PathMonitor::pushers_edge_oblique() const {
  // Square within the heading tolerance, as correction_pushes_back has it.
  const Vec2 n = stabilizer_.world_normal(balance_point_of(Specialty::Pusher));
  return std::abs(geom::cross(n, frame_task().axis)) > std::sin(params_.orient_epsilon);
}

double PathMonitor::couple_speed(Specialty s, const std::optional<RobotView>& robot) const {
  // A rotation, and a reorientation during a push, are turned by a couple:
  // the two adjusters push at opposite ends of M (the pushers stand back).
  // The thesis reorients with the left adjuster alone, which shoves M
  // sideways as much as it turns it, and a team of them much more.
  if (s == Specialty::Pusher) return 1.0;
  if (robot && formation_standby(stabilizer_, couple_point(s), slot(robot->id, s), params_.robot_diameter)) {
    return speed_.standby(off_slot(couple_point(s), *robot));
  }
  // The couple starts only when both sides are manned: a side that arrives
  // first waits at its point instead of shoving M alone.
  if (!couple_.manned && robot && off_slot(couple_point(s), *robot) < kMannedRadius * params_.robot_diameter) {
    return 0.0;
  }
  // The side whose push direction C has drifted along eases off: from p_i
  // in a rotation; in a reorientation off the segment's line, or back along
  // it from the furthest point reached (on edges that are not parallel the
  // couple's net force can point backwards: an obtuse triangle slid 300 px
  // back down its segment while its pushers could not get behind it).
  const Task& t = task();
  if (!side_turns(s)) return 0.0;
  const Vec2 push_dir = -stabilizer_.world_normal(couple_point(s));
  const bool rotation = t.type == TaskType::Rotate;
  const Task& ft = frame_task();
  const double back = std::max(0.0, measure_.remaining - couple_.least_remaining);
  const Vec2 drift = rotation ? Vec2(object_.position() - tasks_[index_].from)
                              : Vec2(Vec2{-ft.axis.y(), ft.axis.x()} * measure_.lateral - ft.axis * back);
  return speed_.couple(rotation, measure_, drift.dot(push_dir));
}

double PathMonitor::progress() const {
  if (total_length_ <= 0.0) return finished_ ? 1.0 : 0.0;
  double along = done_length_;
  const Task& t = task();
  if (t.type == TaskType::Push) along += std::clamp(t.length() - measure_.remaining, 0.0, t.length());
  return std::clamp(along / total_length_, 0.0, 1.0);
}

void PathMonitor::begin_task(std::uint32_t step, const std::vector<RobotView>& robots) {
  task_started_ = step;
  ++tasks_begun_;
  order_reposition(robots);
  rank_workers_by_column();
  plan_staging();
  subtask_ = SubTask::None;
  couple_.restart(step);
  stabilizer_.reset_memory();
  if (index_ >= tasks_.size()) settle_started_ = step;
}

void PathMonitor::append_final_recentre(const Vec2& c) {
  ++final_recentres_;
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

void PathMonitor::append_final_turn(double theta) {
  ++final_recentres_;
  const Task& last = tasks_.back();
  Task turn;
  turn.type = TaskType::Rotate;
  turn.from = turn.to = last.to;
  turn.theta = theta;
  turn.target_theta = last.target_theta;
  turn.rotation_dir = geom::wrap_angle(last.target_theta - theta) > 0.0 ? 1 : -1;
  // The robots' frame at M's heading now: the path's last frame, turned by
  // what M is off its final heading.
  turn.axis = geom::rotate(done_task_.axis, theta - last.target_theta);
  turn.path_index = last.path_index + 1;
  Task reposition = turn;
  reposition.type = TaskType::Reposition;
  tasks_.push_back(reposition);
  tasks_.push_back(turn);
}

void PathMonitor::update_stabilizer() {
  if (subtask_ == SubTask::TemporaryPush) {
    // Algorithm 4.6: a temporary stabilizer tool whose push runs from where
    // C is towards p_i, fixed in M's body when the push began.
    stabilizer_.update(object_, temp_axis_body_);
    return;
  }
  const Task& ft = frame_task();
  stabilizer_.update(object_, geom::rotate(ft.axis, -ft.theta), ft.type == TaskType::Rotate);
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

bool PathMonitor::side_turns(Specialty s) const {
  // A side whose edge's foot lies off the edge's usable middle gets a point
  // clamped onto the wrong side of it: its push would turn M the wrong way
  // (a hull's final re-centre reoriented it 9° further off). It stands.
  const PointType t = couple_point(s);
  const double sense = t == couple_point_of(s, true) ? 1.0 : -1.0;
  auto lever = [&](PointType p) {
    return sense * geom::cross(stabilizer_.point(p) - object_.position(), -stabilizer_.world_normal(p));
  };
  // A vertex couple's pushes cancel: their sum turns M, each alone need not.
  if (stabilizer_.vertex_couple()) {
    const Specialty other = s == Specialty::LeftAdjuster ? Specialty::RightAdjuster : Specialty::LeftAdjuster;
    return lever(t) + lever(couple_point_of(other, sense > 0)) > 0.0;
  }
  return lever(t) > 0.0;
}

bool PathMonitor::couple_manned(const std::vector<RobotView>& robots) const {
  // A side that stands (side_turns) is never coming: waiting for it held a
  // right triangle's reorientations at 48 robots 240 steps each, the left
  // side at its point and the right still at its rest rows, and the push
  // of 800 px took 17496 steps (2858 at 12 robots).
  bool left = !side_turns(Specialty::LeftAdjuster), right = !side_turns(Specialty::RightAdjuster);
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
  return couple_point_of(s, ccw);
}

const std::map<std::uint16_t, int>& PathMonitor::ranks_of(Specialty s) const {
  if (!ranks_fresh_) {
    ranks_.clear();
    for (const auto& [spec, team] : teams_) {
      auto& ranks = ranks_[spec];
      const std::vector<std::uint16_t> ranked = ranked_team(team, rank_key_);
      for (std::size_t i = 0; i < ranked.size(); ++i) ranks[ranked[i]] = static_cast<int>(i);
    }
    ranks_fresh_ = true;
  }
  return ranks_[s];
}

TeamSlot PathMonitor::slot(std::uint16_t id, Specialty s) const {
  const auto it = teams_.find(s);
  TeamSlot sl;
  if (it != teams_.end()) {
    const auto& ranks = ranks_of(s);
    const auto r = ranks.find(id);
    sl.rank = r == ranks.end() ? 0 : r->second;
    sl.size = std::max<int>(1, static_cast<int>(it->second.size()));
  }
  sl.couple_rows = couple_needs().rows;
  sl.workers = resting_workers(s, sl.size);
  return sl;
}

int PathMonitor::resting_workers(Specialty s, int team) const {
  return frame_task().type == TaskType::Push ? push_workers(s, team) : 0;
}

CoupleSize PathMonitor::couple_needs() const {
  // A reorientation turns M while it slides, when a small torque turns it:
  // only a rotation in place must beat the floor's whole friction torque.
  if (frame_task().type != TaskType::Rotate) return {};
  return couple_in(stabilizer_, frame_task().rotation_dir > 0);
}

CoupleSize PathMonitor::couple_in(const Stabilizer& st, bool ccw) const {
  return couple_size(st, couple_point_of(Specialty::LeftAdjuster, ccw), couple_point_of(Specialty::RightAdjuster, ccw),
                     params_.force.turn, params_.force.per_pusher, 1.0 / params_.force.px_per_metre,
                     params_.robot_diameter);
}

int PathMonitor::largest_couple() const {
  int most = 1;
  for (const Task& t : tasks_) {
    if (t.type != TaskType::Rotate) continue;
    Stabilizer st = stabilizer_;
    st.reset_memory();
    st.update({t.from.x(), t.from.y(), t.theta}, geom::rotate(t.axis, -t.theta), true);
    most = std::max(most, couple_in(st, t.rotation_dir > 0).members);
  }
  return most;
}

int PathMonitor::couple_shortfall(Specialty s) const {
  if (s == Specialty::Pusher) return 0;
  return std::max(0, couple_needs().members - team_size(s));
}

void PathMonitor::see_teams(const std::vector<RobotView>& robots) {
  ranks_fresh_ = false;
  teams_.clear();
  positions_.clear();
  for (const RobotView& r : robots) {
    if (r.lost) continue;
    teams_[r.specialty].push_back(r.id);
    positions_[r.id] = r.position;
  }
}

void PathMonitor::rank_teams(const std::vector<RobotView>& robots) {
  // The teams as just dealt (teams_, by id): ranked and ordered by the last update's, a
  // newly dealt member was no member at all, so every one of them counted
  // as its team's rank 0 and a worker, and the real worker (the nearest)
  // left last (exp1 at 48 robots: 180 steps after its turn should have come).
  see_teams(robots);
  rank_key_.clear();
  for (auto [s, team] : teams_) {
    std::sort(team.begin(), team.end());
    const int n = static_cast<int>(team.size());
    const int workers = resting_workers(s, n);
    std::vector<bool> placed(team.size(), false);
    for (int k = 0; k < n; ++k) {
      const Vec2 p = formation_point(stabilizer_, rest_point_of(s), {k, n, 1, workers}, params_.robot_diameter, free_);
      std::size_t best = team.size();
      for (std::size_t i = 0; i < team.size(); ++i) {
        if (placed[i]) continue;
        if (best == team.size() || (positions_.at(team[i]) - p).norm() < (positions_.at(team[best]) - p).norm()) {
          best = i;
        }
      }
      placed[best] = true;
      rank_key_[team[best]] = k;
    }
  }
  ranks_fresh_ = false;
  order_reposition(robots);
}

void PathMonitor::rank_workers_by_column() {
  // A heavy M's pushers walk from their rest rows into the balance point's
  // columns. Ranked as their rest slots were, a member whose column lay to
  // its side crossed the others and, packed in, pushed across its column
  // instead of along it: 25 pushers of a 60-kg M walled in 62 px behind it
  // gave it less than its friction. Taking the columns in the order the
  // workers stand across the push, nobody crosses.
  if (index_ >= tasks_.size() || tasks_[index_].type != TaskType::Push) return;
  const auto team = teams_.find(Specialty::Pusher);
  if (team == teams_.end()) return;
  const int w = push_workers(Specialty::Pusher, static_cast<int>(team->second.size()));
  if (w <= 1) return;
  std::vector<std::uint16_t> workers(team->second.size());
  for (const auto& [id, rank] : ranks_of(Specialty::Pusher)) workers[static_cast<std::size_t>(rank)] = id;
  workers.resize(static_cast<std::size_t>(w));
  // Unranked (no deal yet), the team goes by id: its workers take the
  // first keys and the spares stay after them.
  const bool unranked = std::none_of(team->second.begin(), team->second.end(),
                                     [&](std::uint16_t id) { return rank_key_.count(id) > 0; });
  std::vector<int> keys;
  for (const std::uint16_t id : workers) {
    const auto k = rank_key_.find(id);
    if ((!unranked && k == rank_key_.end()) || !positions_.count(id)) return;
    keys.push_back(unranked ? static_cast<int>(keys.size()) : k->second);
  }
  const Vec2 n = stabilizer_.world_normal(PointType::PushBalance);
  const Vec2 across(-n.y(), n.x());
  std::vector<int> slots(static_cast<std::size_t>(w));
  for (int r = 0; r < w; ++r) slots[static_cast<std::size_t>(r)] = r;
  auto slot_at = [&](int r) {
    return formation_point(stabilizer_, PointType::PushBalance, {r, w, 1}, params_.robot_diameter).dot(across);
  };
  std::stable_sort(slots.begin(), slots.end(), [&](int a, int b) { return slot_at(a) < slot_at(b) - 1e-9; });
  std::stable_sort(workers.begin(), workers.end(), [&](std::uint16_t a, std::uint16_t b) {
    return positions_.at(a).dot(across) < positions_.at(b).dot(across);
  });
  for (std::size_t i = 0; i < workers.size(); ++i) {
    rank_key_[workers[i]] = keys[static_cast<std::size_t>(slots[i])];
  }
  ranks_fresh_ = false;
}

void PathMonitor::order_reposition(const std::vector<RobotView>& robots) {
  // The order each team leaves in: the next task's workers first, then
  // outermost first. Each goes round in a lane no nearer M than itself
  // (Navigator::reposition_path), so it passes outside the inner ones still
  // holding; leaving nearest first, the inner ones stepped out into the
  // rows behind them and a row pushed its inner neighbour into M (the maze
  // at 48 robots: 3.9% push deviation, 1.4% outermost first). The workers
  // are few (a light M's push needs one a team), and a team of 16 leaving
  // one every 12 steps made the push wait 190 steps for its last.
  reposition_order_.clear();
  if (index_ >= tasks_.size() || tasks_[index_].type != TaskType::Reposition) return;
  const geom::Polygon m = geom::transform(stabilizer_.shape(), object_);
  const bool push = frame_task().type == TaskType::Push;
  const double d = params_.robot_diameter;
  std::map<std::pair<Specialty, int>, std::vector<std::tuple<bool, bool, double, std::uint16_t>>> by_team;
  for (const RobotView& r : robots) {
    if (r.lost) continue;
    const bool in_way = push && in_push_way(r.position);
    const double off = geom::distance_point_convex(r.position, m);
    by_team[{r.specialty, lane_index(off, kRepositionClearance * d, d)}].emplace_back(!works_next(r), !in_way, -off,
                                                                                     r.id);
  }
  for (auto& [s, team] : by_team) {
    std::sort(team.begin(), team.end());
    for (std::size_t i = 0; i < team.size(); ++i) reposition_order_[std::get<3>(team[i])] = static_cast<int>(i);
  }
}

int PathMonitor::push_workers(Specialty s, int team) const {
  const int force = std::clamp(params_.force.cruise_pushers, 1, std::max(1, team));
  const int columns = formation_columns(stabilizer_, balance_point_of(s), force, params_.robot_diameter);
  const int rows = (force + columns - 1) / columns;
  return std::min(team, rows * columns);
}

bool PathMonitor::push_spare(std::uint16_t id, Specialty s) const {
  if (frame_task().type != TaskType::Push) return false;
  const TeamSlot sl = slot(id, s);
  return sl.rank >= push_workers(s, sl.size);
}

bool PathMonitor::standing_by(std::uint16_t id, Specialty s) const {
  if (staged(id)) return true;
  // In a couple an adjuster works by the couple's rows, whatever the push's
  // workers are: a push's spare adjuster in a reorientation's first row
  // turns M and is not waiting.
  if (s != Specialty::Pusher && couple_active()) {
    return formation_standby(stabilizer_, couple_point(s), slot(id, s), params_.robot_diameter);
  }
  return push_spare(id, s);
}

Vec2 PathMonitor::point_for(PointType t, std::uint16_t id, Specialty s) const {
  if (const auto st = staged(id)) return *st;
  const TeamSlot sl = slot(id, s);
  TeamSlot work = sl;
  if (t == balance_point_of(s) && frame_task().type == TaskType::Push) {
    // The push's spares stand by at their rest slots (push_spare); its
    // workers stand as a team of their own, centred on the point.
    work.size = push_workers(s, sl.size);
    if (sl.rank >= work.size) return formation_point(stabilizer_, rest_point_of(s), sl, params_.robot_diameter, free_);
  }
  const Vec2 p = formation_point(stabilizer_, t, work, params_.robot_diameter, free_);
  if (frame_task().type != TaskType::Rotate) return p;
  const bool standing_by = t == rest_point_of(s) || formation_standby(stabilizer_, t, sl, params_.robot_diameter);
  if (!standing_by) return p;
  const Vec2 slot = outside_sweep(p);
  const bool spare = formation_standby(stabilizer_, couple_point(s), sl, params_.robot_diameter);
  const auto at = positions_.find(id);
  return spare && at != positions_.end() ? clear_of_sweep(at->second, slot) : slot;
}

Vec2 PathMonitor::clear_of_sweep(const Vec2& robot, const Vec2& slot) const {
  // A member the couple does not need only has to be clear of M's sweep.
  // Sent round M to its own slot, at 48 robots the whole crowd moved at
  // once by a wall, and those caught between it and M shoved M 16 px off
  // p_i (a 7-gon) before it had turned at all. It stays where it is if
  // that is already clear and near M (within the repositioning lanes, or
  // no farther out than its slot: one still taxiing in goes on to it), or
  // steps straight out to the sweep's edge.
  const Vec2 c = object_.position();
  const double here = (robot - c).norm();
  const double near = std::max((slot - c).norm(), sweep_radius_ + kSpareBand * params_.robot_diameter);
  if (here >= sweep_edge()) return here <= near ? robot : slot;
  // Inside: outside_sweep steps it out, or leaves it where it is when it cannot.
  const Vec2 out = outside_sweep(robot);
  return out != robot ? out : slot;
}

double PathMonitor::sweep_edge() const { return sweep_radius_ + kSweepClearance * params_.robot_diameter; }

Vec2 PathMonitor::outside_sweep(const Vec2& p) const {
  // A rest slot 2.5 diameters off an edge's middle is well inside the disk
  // a turning M's corners sweep: a hull at 12 robots turning 0.8° a step
  // struck its pushers standing by and was thrown 13 px off p_i. Through
  // a rotation (and the reposition before it) those standing by wait on
  // the ray from C through their slot, beyond the sweep and the innermost
  // lane's clearance, unless that place is walled off.
  Vec2 q = p;
  out_of_sweep_at(object_.position(), q);
  return q;
}

double PathMonitor::off_slot(PointType t, const RobotView& r) const {
  return (r.position - point_for(t, r.id, r.specialty)).norm();
}

std::optional<Vec2> PathMonitor::staged(std::uint16_t id) const {
  // plan_staging clears it as every task begins and fills it only for a push.
  const auto it = staged_.find(id);
  if (it == staged_.end()) return std::nullopt;
  return it->second;
}

geom::Polygon PathMonitor::staging_keep_out() const {
  // What M still sweeps in this push, or in the push a reposition is for
  // (M now and M at the push's end), out to the innermost repositioning
  // lane.
  const Task& t = index_ < tasks_.size() ? frame_task() : tasks_.back();
  const geom::Polygon now = geom::transform(stabilizer_.shape(), object_);
  return geom::offset_convex(geom::convex_hull(now, geom::translate(now, t.to - object_.position())),
                             kRepositionClearance * params_.robot_diameter);
}

bool PathMonitor::can_stage(std::uint16_t id, Specialty s) const {
  // A push's spare, but not one a reorientation's couple calls on.
  if (!push_spare(id, s)) return false;
  if (s == Specialty::Pusher) return true;
  const TeamSlot sl = slot(id, s);
  const double d = params_.robot_diameter;
  return formation_standby(stabilizer_, couple_point_of(s, true), sl, d) &&
         formation_standby(stabilizer_, couple_point_of(s, false), sl, d);
}

void PathMonitor::plan_staging() {
  // A push followed by another push or a turn: its spares go ahead to the
  // next task's rest slots at this push's end (before a turn, beyond the
  // disk M sweeps), in the specialty the
  // new deal will give their team (nearest_deal, as Run deals it), round
  // the way M still goes. A team that changes sides then need not go round
  // M in the reposition: exp1 at 48 robots spent 265-370 steps a
  // reposition while a team of 16 went round M's front corner one by one.
  // A slot M passes on its way (a team that stays behind M) is not staged.
  staged_.clear();
  if (index_ + 2 >= tasks_.size()) return;
  const Task& cur = tasks_[index_];
  const Task& next = tasks_[index_ + 2];
  const bool turn = next.type == TaskType::Rotate;
  if (cur.type != TaskType::Push || tasks_[index_ + 1].type != TaskType::Reposition ||
      (next.type != TaskType::Push && !turn)) {
    return;
  }
  Stabilizer ahead = stabilizer_;
  ahead.update({next.from.x(), next.from.y(), next.theta}, geom::rotate(next.axis, -next.theta), turn);
  const Vec2 shift = cur.to - object_.position();
  std::array<std::vector<Vec2>, 3> teams;
  std::array<Vec2, 3> rest;
  for (Specialty s : kSpecialties) {
    rest[static_cast<std::size_t>(s)] = ahead.point(rest_point_of(s));
    const auto it = teams_.find(s);
    if (it == teams_.end()) continue;
    for (std::uint16_t id : it->second) teams[static_cast<std::size_t>(s)].push_back(positions_.at(id) + shift);
  }
  const auto to = nearest_deal(teams, rest, params_.force.min_pushers);
  const geom::Polygon keep_out = staging_keep_out();
  for (const auto& [s, ids] : teams_) {
    std::vector<std::uint16_t> stagers;
    for (std::uint16_t id : ids) {
      if (can_stage(id, s) && !geom::point_in_convex(positions_.at(id), keep_out)) stagers.push_back(id);
    }
    const int n = static_cast<int>(ids.size());
    for (int k = 0; k < n && !stagers.empty(); ++k) {
      Vec2 p =
          formation_point(ahead, rest_point_of(to[static_cast<std::size_t>(s)]), {k, n}, params_.robot_diameter, free_);
      // Before a turn, a rest slot is beyond the disk M sweeps (outside_sweep).
      if (turn && !out_of_sweep_at(next.from, p)) continue;
      if (geom::point_in_convex(p, keep_out)) continue;
      const auto best = std::min_element(stagers.begin(), stagers.end(), [&](std::uint16_t a, std::uint16_t b) {
        return (positions_.at(a) - p).norm() < (positions_.at(b) - p).norm();
      });
      staged_[*best] = p;
      stagers.erase(best);
    }
  }
}

bool PathMonitor::out_of_sweep_at(const Vec2& c, Vec2& p) const {
  const Vec2 out = p - c;
  const double r = sweep_edge();
  if (out.norm() >= r) return true;
  if (out.norm() < 1e-9) return false;
  const Vec2 q = c + out.normalized() * r;
  if (free_ && !free_(p, q)) return false;
  p = q;
  return true;
}

bool PathMonitor::works_next(const RobotView& r) const {
  const Task& next = frame_task();
  if (next.type == TaskType::Rotate) {
    // A couple's first row turns M; the rest stand by outside its sweep.
    return r.specialty != Specialty::Pusher &&
           !formation_standby(stabilizer_, couple_point(r.specialty), slot(r.id, r.specialty), params_.robot_diameter);
  }
  if (next.type != TaskType::Push) return true;
  const TeamSlot sl = slot(r.id, r.specialty);
  return sl.rank < push_workers(r.specialty, sl.size);
}

bool PathMonitor::in_push_way(const Vec2& p) const {
  // Ahead of M's front face, where M runs into it in its first
  // kRepositionClearance diameters (within a robot's radius and a tenth):
  // a row of a rotation's couple still against M's front when the push
  // began, or a team going round M's front corner, turned M 2.4° and threw
  // C 2.4 px off (exp1 at 48 robots). One in the lane a little farther out
  // gets away as M comes (waiting for those held exp1's repositions
  // 300-370 steps at 48 robots); beside M, a lane runs along the push and
  // M does not close on it.
  const Task& next = frame_task();
  const double d = params_.robot_diameter;
  const Vec2 c = object_.position();
  const geom::Polygon m = geom::transform(stabilizer_.shape(), object_);
  double front = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : m) front = std::max(front, (v - c).dot(next.axis));
  if ((p - c).dot(next.axis) < front - 0.5 * d) return false;
  const double ahead = std::min(next.length(), kRepositionClearance * d);
  return geom::distance_point_convex(p, geom::convex_hull(m, geom::translate(m, next.axis * ahead))) < kInWayRadius * d;
}

double PathMonitor::clear_ahead(const Vec2& axis) const {
  // How far M goes along `axis` before it touches each spare: the ray
  // from the robot back along the push against M grown by a radius. A
  // robot beside a diamond's front edge is ahead of the apex but not in
  // its way. The push's workers go to M to work there (an adjuster's point
  // on exp3's forward-leaning side is ahead of its front), and a spare at
  // its rest slot rides with M (the slot is carried: a diamond's right
  // side team stood 21 px ahead of its front edge).
  // M grown by a radius is made only once a spare is off its slot: on
  // most steps of a push none is, and this runs every step.
  std::optional<geom::Polygon> grown;
  const double reach = kClearAheadReach * params_.robot_diameter;
  double clear = std::numeric_limits<double>::infinity();
  for (const auto& [specialty, ids] : teams_) {
    for (std::uint16_t id : ids) {
      const auto at = positions_.find(id);
      if (at == positions_.end()) continue;
      const RobotView r{id, specialty, at->second, false};
      if (!push_spare(id, specialty) || off_slot(rest_point(specialty), r) <= kReadyRadius * params_.robot_diameter) {
        continue;
      }
      if (!grown) {
        grown = geom::offset_convex_round(geom::transform(stabilizer_.shape(), object_), 0.5 * params_.robot_diameter);
      }
      if (const auto hit = geom::clip_segment(r.position, r.position - axis * reach, *grown)) {
        clear = std::min(clear, hit->first * reach);
      }
    }
  }
  return clear;
}

bool PathMonitor::robots_ready(const std::vector<RobotView>& robots) const {
  const bool rotation = frame_task().type == TaskType::Rotate;
  const bool push = frame_task().type == TaskType::Push;
  const Vec2 c = object_.position();
  for (const RobotView& r : robots) {
    if (r.lost) continue;
    // Each member has a rest slot of its own (formation.hpp): ready means at it.
    const Vec2 slot = point_for(rest_point(r.specialty), r.id, r.specialty);
    if ((r.position - slot).norm() <= kReadyRadius * params_.robot_diameter) continue;
    // A heavy push's worker anywhere behind the edge by its column's rest
    // block walks up into its column from there. Waiting for it at its own
    // slot waited for ever: its block is a wall of robots 11 px apart, and
    // one that came round M to the wrong side of a row (exp7_heavy at 12
    // robots: 19 px off, in front of the first row) or two with slots
    // across each other in the second row spun there until the timeout.
    if (push && in_column_block(stabilizer_, rest_point(r.specialty), this->slot(r.id, r.specialty), r.position,
                                params_.robot_diameter)) {
      continue;
    }
    if (works_next(r)) return false;
    // A push's spares may be anywhere but in M's way: a team going round M
    // from ahead of it to a side, still in front when the workers were
    // ready, was run into (exp1 at 48 robots: push deviation 0.54% to 1.76%).
    if (push && in_push_way(r.position)) return false;
    // Before a rotation a robot on its way round M is struck by its corners,
    // but one still taxiing from afar to a place outside the sweep goes round
    // the sweep (Navigator::taxi_path): the couple need not wait for it (48
    // robots leaving the entrance held exp1's first rotation 680 steps).
    // Nor for one still on its taxi from the entrance anywhere outside the
    // sweep, while M has not moved since that taxi was planned round M's
    // sweep where it stands (no move done yet): exp1's first rotation at 48
    // robots waited 240 steps for the lattice's last robots coming in.
    const bool outside = (slot - c).norm() >= sweep_edge() - 1e-6;
    const double here = (r.position - c).norm();
    const bool afar = outside && (here > sweep_edge() + kSpareBand * params_.robot_diameter ||
                                  (r.taxiing && moves_completed_ == 0 && here > sweep_edge()));
    if (rotation && !afar) return false;
  }
  return true;
}

void PathMonitor::update(std::uint32_t step, const geom::Pose& object, const Vec2& velocity,
                         const std::vector<RobotView>& robots, double omega) {
  object_ = object;
  omega_ = omega;
  see_teams(robots);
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
      settle(step, c, velocity);
      return;
    }
    measure(c, object.theta, velocity);
    if (task_complete(step, robots)) {
      advance(step, robots, c);
      continue;
    }
    // Sub-tasks: reorientation outranks realignment (Figure 30).
    const SubTask previous = subtask_;
    const TaskType type = tasks_[index_].type;
    if (type == TaskType::Push) {
      push_subtask(step);
    } else if (type == TaskType::Rotate) {
      rotate_subtask(step, object);
    } else {
      subtask_ = SubTask::None;
    }
    feed_stall(step);
    if (subtask_ != previous) {
      couple_.restart(step);
      couple_.orient_best = std::abs(measure_.heading_error);
      couple_.orient_best_step = step;
    }
    if (couple_active() && !couple_.manned) {
      couple_.manned = couple_manned(robots) || step - couple_.wait_since >= kMannedTimeoutSteps;
    }
    return;
  }
}

void PathMonitor::settle(std::uint32_t step, const Vec2& c, const Vec2& velocity) {
  measure_.deviation = tasks_.empty() ? 0.0 : (c - done_task_.to).norm();
  measure_.deviation_rotate = false;
  if (velocity.norm() < params_.settle_speed ||
      step - settle_started_ >= static_cast<std::uint32_t>(params_.settle_max_steps)) {
    finished_ = true;
  }
}

std::pair<double, bool> PathMonitor::deviation_at(const Vec2& c) const {
  const Task& ft = frame_task();
  if (ft.type == TaskType::Push) return {std::abs(geom::cross(ft.axis, c - ft.from)), false};
  return {(c - ft.from).norm(), ft.type == TaskType::Rotate};
}

void PathMonitor::measure(const Vec2& c, double theta, const Vec2& velocity) {
  const Task& ft = frame_task();
  Measure& m = measure_;
  if (ft.type == TaskType::Push) {
    m.lateral = geom::cross(ft.axis, c - ft.from);
    m.lateral_rate = geom::cross(ft.axis, velocity);
    m.max_speed = params_.force.max_speed * params_.force.px_per_metre;
    m.oblique_push = pushers_edge_oblique();
    m.remaining = (ft.to - c).dot(ft.axis);
    m.heading_error = geom::wrap_angle(theta - ft.theta);
    m.cruise = cruise_share(params_.force, team_workers(Specialty::Pusher));
    m.clear_ahead = clear_ahead(ft.axis);
  } else {
    // rotation_remaining keeps its value through a push frame.
    m.lateral = 0.0;
    m.lateral_rate = 0.0;
    m.remaining = 0.0;
    m.heading_error = geom::wrap_angle(theta - ft.target_theta);
    m.rotation_remaining = ft.rotation_dir != 0 ? -m.heading_error * ft.rotation_dir : std::abs(m.heading_error);
    // A rotation's temporary push is a push of its own, to its leg's end.
    if (subtask_ == SubTask::TemporaryPush) m.remaining = temp_leg_remaining(c);
  }
  std::tie(m.deviation, m.deviation_rotate) = deviation_at(c);
  // The sense M must turn to reach its target heading: the rotation's, or
  // back against the heading error. Let go now, it turns ω²/2α that way.
  const double towards = ft.type != TaskType::Push && ft.rotation_dir != 0 ? ft.rotation_dir
                         : m.heading_error > 0.0                          ? -1.0
                                                                          : 1.0;
  m.coast = params_.spin_decel > 0.0 && omega_ * towards > 0.0 ? omega_ * omega_ / (2.0 * params_.spin_decel) : 0.0;
}

bool PathMonitor::task_complete(std::uint32_t step, const std::vector<RobotView>& robots) {
  switch (tasks_[index_].type) {
    case TaskType::Push:
      // The last push also waits for the adjusters to bring C onto the
      // line, its end being the goal; but C within the goal's tolerance is
      // on the goal. At rest, a heavy M's adjusters may not slide it at all
      // (exp7_heavy at 12 robots: C 0.54 px off the line at the goal, two
      // adjusters of 10 N against 53 N, two stalls of 2036 steps). Where the
      // correcting side cannot slide M at rest, nobody can bring C nearer:
      // within three quarters of the final-error bound it is done (at the
      // top cruise the same run ended 0.75 px off and stalled twice again).
      return measure_.remaining <= params_.push_end_tolerance &&
             (index_ + 1 < tasks_.size() || std::abs(measure_.lateral) <= params_.align_epsilon ||
              on_goal(std::hypot(measure_.remaining, measure_.lateral)));
    case TaskType::Rotate:
      // Past the target counts as done too: the next push's reorientation
      // takes back a small overshoot, where waiting for the window again
      // would cost a whole extra turn. But not more than a quarter turn
      // past it: M turned the wrong way round (heading error near 180°) is
      // not done, however the wrapped angle reads.
      // And not while M still spins on past the tolerance: the reposition
      // that follows would walk the teams into its sweep.
      return measure_.rotation_remaining <= params_.angle_tolerance &&
             measure_.rotation_remaining > -0.5 * geom::kPi && subtask_ != SubTask::TemporaryPush &&
             rotation_centred(object_) &&
             (measure_.coast - measure_.rotation_remaining <= params_.angle_tolerance ||
              measure_.coast <= kAtRestTurn * params_.angle_tolerance);
    case TaskType::Reposition:
      if (robots_ready(robots)) return true;
      if (step - task_started_ < static_cast<std::uint32_t>(params_.ready_timeout_steps)) return false;
      timed_out_.clear();
      for (const RobotView& r : robots) {
        if (r.lost) continue;
        const double off = off_slot(rest_point(r.specialty), r);
        if (off > kReadyRadius * params_.robot_diameter) timed_out_.emplace_back(r.id, off);
      }
      return true;
    default:
      return true;
  }
}

void PathMonitor::advance(std::uint32_t step, const std::vector<RobotView>& robots, const Vec2& c) {
  const Task& t = tasks_[index_];
  if (index_ + 1 == tasks_.size() && final_recentres_ < kMaxFinalRecentres) {
    // The last task left C off the goal: a rotation's couple drifts it, and
    // a push can overrun its end (a reorientation's couple creeps M along).
    // A re-centre can overrun too (a trapezoid shoved as the team came back
    // from its last rotation went 67 px past the goal): a few more follow,
    // each from where C is. With C on the goal, a heading left off it (a
    // last rotation run past its target: a bar at 12 robots ended 1.35°
    // past 210°) is turned back in place.
    const double heading_off = geom::wrap_angle(object_.theta - t.target_theta);
    if (!on_goal((c - t.to).norm())) {
      append_final_recentre(c);
    } else if (std::abs(heading_off) > params_.angle_tolerance) {
      append_final_turn(object_.theta);
    }
  }
  if (tasks_[index_].type == TaskType::Push) done_length_ += tasks_[index_].length();
  if (tasks_[index_].type != TaskType::Reposition) ++moves_completed_;
  ++index_;
  begin_task(step, robots);
}

void PathMonitor::push_subtask(std::uint32_t step) {
  const double he = measure_.heading_error, la = measure_.lateral;
  const double oe = params_.orient_epsilon, ae = params_.align_epsilon, rel = params_.release_fraction;
  const bool orienting = subtask_ == SubTask::TurnedCw || subtask_ == SubTask::TurnedCcw;
  const bool aligning = subtask_ == SubTask::DriftedLeft || subtask_ == SubTask::DriftedRight;
  if (orienting) couple_.least_remaining = std::min(couple_.least_remaining, measure_.remaining);
  // A couple still waiting to be manned is not stalled: it has not begun.
  if (orienting && (!couple_.manned || std::abs(he) < couple_.orient_best - kProgressEpsilon)) {
    couple_.orient_best = std::abs(he);
    couple_.orient_best_step = step;
  }
  // A couple that has stopped gaining (friction beats its levers, a side
  // jammed short of its point) lets go and may not start again for as long:
  // the push goes on meanwhile and the next couple forms afresh, where
  // holding would stall the run for ever.
  const bool stalled = orienting && step - couple_.orient_best_step >= kOrientStallSteps;
  if (stalled) couple_.orient_blocked_until = step + kOrientRestSteps;
  // Nor does the hysteresis outrank a drift: a couple on non-parallel edges
  // slides M as it turns, and within the threshold the drift is the larger
  // error (exp3 at 48: 2.8 px while the heading sat at 0.48°).
  const bool drifting = std::abs(he) <= oe && std::abs(la) > ae;
  const SubTask turn = he < 0 ? SubTask::TurnedCw : SubTask::TurnedCcw;
  const SubTask drift = la < 0 ? SubTask::DriftedRight : SubTask::DriftedLeft;
  if (orienting && std::abs(he) > rel * oe && !stalled && !drifting) {
    // Keep going until the heading is well inside its threshold, the way
    // the error now says (a turn that overshot comes back).
    subtask_ = turn;
  } else if (std::abs(he) > oe && step >= couple_.orient_blocked_until) {
    subtask_ = turn;
  } else if ((aligning && std::abs(la) > rel * ae) || std::abs(la) > ae) {
    subtask_ = drift;
  } else {
    subtask_ = SubTask::None;
  }
}

void PathMonitor::rotate_subtask(std::uint32_t step, const geom::Pose& object) {
  const Task& t = tasks_[index_];
  const Vec2 c = object.position();
  const double off = (c - t.from).norm();
  const bool pushing_back = subtask_ == SubTask::TemporaryPush;
  const bool at_angle = measure_.rotation_remaining <= params_.angle_tolerance;
  // The temporary push is a push task of its own from where C was towards
  // p_i (temporary_leg): it ends at its target's foot on its line even if C
  // is not exactly back (a new one starts, along the new direction, if
  // still needed).
  const bool short_of_target = !pushing_back || temp_leg_remaining(c) > params_.push_end_tolerance;
  const double threshold =
      pushing_back ? params_.release_fraction * params_.rotation_recentre : params_.rotation_recentre;
  // At the target heading only C's offset is left to take back: beyond the
  // end offset a square push that gains takes it (and runs to its end).
  const bool off_end = !pushing_back && at_angle && off > params_.rotation_end_offset && recentrable(object);
  const bool too_far = off > threshold;
  if (short_of_target && (too_far || off_end || (pushing_back && temp_for_block_))) {
    if (!pushing_back) start_temporary_push(object, off_end && off <= threshold);
  } else if (pushing_back) {
    subtask_ = SubTask::None;
    couple_.restart(step);
    stabilizer_.reset_memory();
    update_stabilizer();
  }
}

void PathMonitor::start_temporary_push(const geom::Pose& object, bool for_block) {
  subtask_ = SubTask::TemporaryPush;
  temp_for_block_ = for_block;
  const TemporaryLeg leg = leg_from(object);
  temp_axis_world_ = leg.axis;
  temp_target_ = leg.target;
  measure_.remaining = temp_leg_remaining(object.position());
  temp_axis_body_ = geom::rotate(temp_axis_world_, -object.theta);
  stabilizer_.reset_memory();
  update_stabilizer();
}

bool PathMonitor::recentrable(const geom::Pose& object) const {
  // Along the way itself (no square push gains) a push meets an edge
  // obliquely and its normal carries M off: an acute triangle at its target
  // heading went 1.16 -> 21.7 px off p_i. An offset no square push can take
  // back is the next push's to realign.
  return leg_from(object).square;
}

TemporaryLeg PathMonitor::leg_from(const geom::Pose& object) const {
  return temporary_leg(stabilizer_.shape(), object, tasks_[index_].from, params_.robot_diameter,
                       params_.push_end_tolerance);
}

bool PathMonitor::rotation_centred(const geom::Pose& object) const {
  const double off = (object.position() - tasks_[index_].from).norm();
  return off <= params_.rotation_end_offset || (off <= params_.rotation_recentre && !recentrable(object));
}

double PathMonitor::temp_leg_remaining(const Vec2& c) const { return (temp_target_ - c).dot(temp_axis_world_); }

void PathMonitor::feed_stall(std::uint32_t step) {
  TaskProgress p;
  p.task_index = index_;
  p.type = tasks_[index_].type;
  p.remaining = measure_.remaining;
  p.lateral = std::abs(measure_.lateral);
  p.heading_error = std::abs(measure_.heading_error);
  p.rotation_remaining = measure_.rotation_remaining;
  p.off_centre = measure_.deviation_rotate ? measure_.deviation : 0.0;
  stall_.update(step, p);
}

std::string PathMonitor::stall_report(std::uint32_t step) const {
  const Task& t = task();
  const std::string sub = subtask_ == SubTask::None ? "" : ", sub-task " + std::string(to_string(subtask_));
  const std::string how =
      !stall_.crawling() ? fmt::format("made no progress for {} steps", stall_.since_progress(step))
      : t.type == TaskType::Push
          ? fmt::format("crawled: {:.1f} px along in {} steps", stall_.crawl_gain(), stall_.params().window_steps)
          : fmt::format("crawled: {:.2f}° in {} steps", geom::rad_to_deg(stall_.crawl_gain()),
                        stall_.params().window_steps);
  return fmt::format("task {} of {} ({}{}) {} with M at ({:.1f}, {:.1f}, {:.1f}°)", index_ + 1, tasks_.size(),
                     to_string(t.type), sub, how, object_.x, object_.y,
                     geom::rad_to_deg(geom::wrap_angle(object_.theta)));
}

void PathMonitor::reissue_task(std::uint32_t step, const std::vector<RobotView>& robots) {
  if (index_ >= tasks_.size()) return;
  Task r = tasks_[index_];
  r.type = TaskType::Reposition;
  r.to = r.from;
  tasks_.insert(tasks_.begin() + static_cast<std::ptrdiff_t>(index_), r);
  tasks_.reserve(tasks_.size() + 2);
  stall_.restart(step);
  begin_task(step, robots);
}

void PathMonitor::replace_rest(std::vector<Task> tasks, std::uint32_t step, const std::vector<RobotView>& robots) {
  tasks_.erase(tasks_.begin() + static_cast<std::ptrdiff_t>(std::min(index_, tasks_.size())), tasks_.end());
  index_ = tasks_.size();
  tasks_.insert(tasks_.end(), tasks.begin(), tasks.end());
  tasks_.reserve(tasks_.size() + 2 * kMaxFinalRecentres);
  total_length_ = done_length_;
  for (std::size_t i = index_; i < tasks_.size(); ++i) {
    if (tasks_[i].type == TaskType::Push) total_length_ += tasks_[i].length();
  }
  final_recentres_ = 0;
  set_done_task();
  finished_ = false;
  stall_.restart(step);
  begin_task(step, robots);
}

}  // namespace rp::controller
