#include "rigorpush/controller/target_provider.hpp"

#include <algorithm>
#include <cmath>

namespace rp::controller {

using geom::Vec2;

TargetProvider::TargetProvider(const Fleet& fleet, const PathMonitor& monitor, const Navigator& nav,
                               double robot_diameter, int taxi_interval_steps)
    : fleet_(fleet),
      monitor_(monitor),
      nav_(nav),
      robot_diameter_(robot_diameter),
      taxi_interval_steps_(taxi_interval_steps) {}

namespace {
bool on_boundary(PointType t) {
  switch (t) {
    case PointType::PushRest:
    case PointType::LeftRest:
    case PointType::RightRest:
      return false;
    default:
      return true;
  }
}
}  // namespace

Vec2 TargetProvider::outward_normal(PointType t) const {
  if (!on_boundary(t)) return {0, 0};
  return monitor_.stabilizer().world_normal(t);
}

Answer TargetProvider::answer(const Query& q, const geom::Polygon& object, const geom::Pose& pose,
                              const RobotPositions& robots) const {
  Answer a;
  const Member* m = fleet_.find(q.robot_id);
  if (!m) {
    a.status = ReplyStatus::UnknownRobot;
    return a;
  }
  a.specialty = m->specialty;
  a.spawn = m->spawn;
  if (!m->specialty) {
    a.status = ReplyStatus::NotRegistered;  // registered, waiting for the team to be dealt
    return a;
  }
  const Task& t = monitor_.task();
  a.task_index = static_cast<std::uint16_t>(monitor_.task_index());
  a.task_type = t.type;
  a.subtask = monitor_.subtask();
  a.rotation_dir = monitor_.frame_task().rotation_dir;
  a.object_theta = pose.theta;
  a.axis_angle = monitor_.stabilizer().axis_angle();
  const Specialty spec = *m->specialty;
  a.speed_scale = monitor_.speed_scale(spec, RobotView{q.robot_id, spec, q.position, false});
  a.standby = monitor_.standing_by(q.robot_id, spec);
  if (q.queries & query::kTargets) {
    for (PointType p : q.targets) a.points.emplace_back(p, point_for(q, spec, p));
  }
  if (q.queries & query::kVisibility) a.visible = visible(q, spec, object);
  if (q.queries & query::kRepositionPath) a.path = reposition_path(q, spec, object, pose.position(), robots);
  if (q.queries & query::kTaxiPath) a.path = taxi_path(q, *m, object, pose, robots);
  if (q.queries & query::kCollision) a.collision = crowded(q, robots, object);
  return a;
}

bool TargetProvider::visible(const Query& q, Specialty s, const geom::Polygon& object) const {
  const Vec2 target = point_for(q, s, q.visibility_target);
  // A robot sent ahead sees its slot once its straight way there keeps out
  // of M's way (and the walls): crossing in front of M it would be run into.
  if (monitor_.staged(q.robot_id)) {
    return !geom::segment_intersects_convex(q.position, target, monitor_.staging_keep_out()) &&
           nav_.line_free(q.position, target);
  }
  return nav_.visible(q.position, target, outward_normal(q.visibility_target), object);
}

Vec2 TargetProvider::point_for(const Query& q, Specialty s, PointType t) const {
  // Every point is this robot's own slot of it (formation.hpp).
  return monitor_.point_for(t, q.robot_id, s);
}

std::vector<Vec2> TargetProvider::reposition_path(const Query& q, Specialty s, const geom::Polygon& object,
                                                  const Vec2& centre,
                                                  const RobotPositions& robots) const {
  // An empty repositioning path means: wait your turn (the team goes round
  // M one by one).
  const std::int64_t since = q.step == kNoStep
                                 ? PathMonitor::kLongSince
                                 : monitor_.steps_since_turn(q.robot_id, static_cast<std::uint32_t>(q.step));
  if (since < 0) return {};
  const Vec2 target = point_for(q, s, q.visibility_target);
  if (monitor_.staged(q.robot_id)) return nav_.path_around(q.position, target, monitor_.staging_keep_out());
  // While M turns, its corners sweep the lanes round its sides: a robot
  // going to a place outside that disk (standing by) goes round the disk,
  // as a taxi does. Right adjusters following their standby slots round a
  // hull turning 0.37° a step were struck in its lanes and threw C 15 px
  // off p_i.
  const bool turning = monitor_.task().type == TaskType::Rotate && monitor_.subtask() != SubTask::TemporaryPush;
  if (turning && (target - centre).norm() > geom::sweep_radius(object, centre)) {
    return nav_.taxi_path(q.position, target, object, centre);
  }
  // Left behind beyond the lanes (a right adjuster caught on a wall's
  // corner as M went through a gap, 184 px off when the next reposition
  // began), a robot taxis back round the obstacles: the lanes round M do
  // not see them.
  std::vector<Vec2> path;
  if (nav_.left_behind(q.position, object)) {
    // In a push, round where M is still to go: a taxi sees only the disk
    // M sweeps turning where it stands, and a spare dealt to the far side
    // from 70 px ahead of a diamond drove straight across its way and was
    // struck at its front corner (exp2 at 48 robots: M turned 10°, push 2.02%).
    if (monitor_.frame_task().type == TaskType::Push) {
      const geom::Polygon keep_out = monitor_.staging_keep_out();
      if (geom::segment_intersects_convex(q.position, target, keep_out)) path = nav_.path_around(q.position, target, keep_out);
    }
    if (path.empty()) path = nav_.taxi_path(q.position, target, object, centre);
    // A taxi ends where its way enters the disk M sweeps; a robot already
    // there (beyond the lanes off an elongated M's short side) goes on
    // round the lanes, or it is sent to where it stands for ever (a
    // trapezoid's pusher, 148 px off its slot through three repositions).
    if (path.empty() || (path.back() - q.position).norm() < robot_diameter_) path.clear();
  }
  if (path.empty()) {
    const Task& t = monitor_.task();
    path = nav_.reposition_path(q.position, target, object,
                                t.type == TaskType::Push ? std::optional<Vec2>(t.axis) : std::nullopt);
  }
  // Its turn come, it still waits while someone stands in its way: going
  // through would squeeze one of the two into M. Not for ever (two may
  // stand in each other's way).
  if (since >= kWayWaitSteps) return path;
  // In the next push's way it goes at once, through a row of its own team
  // leaving too: waiting for its way there held a rotation's couple row
  // against M's front, and with it the push, 170 steps.
  if (monitor_.frame_task().type == TaskType::Push && monitor_.in_push_way(q.position)) return path;
  std::vector<Vec2> others;
  for (const auto& [id, p] : robots) {
    if (id != q.robot_id) others.push_back(p);
  }
  if (Navigator::way_clear(q.position, path, others, 2.5 * robot_diameter_, 0.95 * robot_diameter_)) return path;
  return {};
}

std::vector<Vec2> TargetProvider::taxi_path(const Query& q, const Member& m, const geom::Polygon& object,
                                            const geom::Pose& pose, const RobotPositions& robots) const {
  // The thesis taxis every robot to q0, the lane point behind M, and
  // repositions it from there; a whole team arriving at one point jams it
  // and shoves M. Each robot taxis towards its own rest slot instead,
  // around the obstacles and the disk M sweeps turning.
  // The team leaves the entrance one robot at a time, the robot nearest
  // M first, so nobody's way there runs through robots still waiting.
  const Vec2 start = monitor_.start_position();
  auto earlier = [&](const Member& o) {
    const double mine = (m.spawn - start).norm(), theirs = (o.spawn - start).norm();
    return theirs < mine || (theirs == mine && o.id < m.id);
  };
  std::size_t order = 0;
  for (const auto& [id, member] : fleet_.members()) order += earlier(member) ? 1 : 0;
  const bool turn_come = q.step == kNoStep || q.step >= order * static_cast<std::size_t>(taxi_interval_steps_);
  // Before its turn a robot leaves as soon as nobody stands in its way:
  // the lattice's front leaves at once and each robot behind follows as
  // its way clears, instead of one every 15 steps (48 robots took 705
  // steps only to leave). Checked every kTaxiCheckSteps: a path costs a
  // visibility graph.
  if (!turn_come && q.step % kTaxiCheckSteps != 0) return {};
  const Specialty s = *m.specialty;
  const Vec2 to = point_for(q, s, monitor_.rest_point(s));
  // A robot staged ahead taxis round the way M goes, not only round where
  // it stands: two taxiing alongside a push at the top cruise to their
  // slots at its end were caught by M and drove it 29 px off its line
  // (exp3 at 48 robots).
  auto path = monitor_.staged(q.robot_id) ? nav_.path_around(q.position, to, monitor_.staging_keep_out())
                                          : nav_.taxi_path(q.position, to, object, pose.position());
  if (turn_come) return path;
  std::vector<Vec2> others;
  for (const auto& [id, p] : robots) {
    if (id != q.robot_id) others.push_back(p);
  }
  if (!Navigator::way_clear(q.position, path, others, kTaxiLookAhead * robot_diameter_, robot_diameter_)) return {};
  return path;
}

bool TargetProvider::crowded(const Query& q, const RobotPositions& robots, const geom::Polygon& object) const {
  const bool near = std::any_of(robots.begin(), robots.end(), [&](const auto& r) {
    return r.first != q.robot_id && (r.second - q.position).norm() < 1.05 * robot_diameter_;
  });
  // A robot touching M never spins out of a crowd: spinning, it drives M
  // along its edge like a wheel through the contact's friction (a 48-robot
  // 8-gon's adjusters standing by shoved it 7 px off p_i in mid-rotation).
  return near && geom::distance_point_convex(q.position, object) >= kTouchingM * robot_diameter_;
}

}  // namespace rp::controller
