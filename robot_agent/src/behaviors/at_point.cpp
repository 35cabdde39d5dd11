// What every behaviour at M shares: the want chain and the motion to a
// visible stabilizer point.
#include "rigorpush/robot/behaviors.hpp"

#include <algorithm>

namespace rp::robot {

namespace {
constexpr double kStallSpeedShare = 0.25;  ///< below this share of its desired speed a pushing robot is stalled
/// The share of MAX_FORCE a robot told to stand at its point holds with.
/// Enough to stop its own drift (0.5 kg: 2 m/s² at the default 10 N); far
/// less than what one adjuster at MAX_FORCE has left over M's floor
/// friction (5.9 N for the default 2 kg at 0.3), so it yields to a push on M.
constexpr double kStandForceShare = 0.1;
/// Robot diameters from a point on M within which a robot touches it:
/// a disk's half plus 0.3 of slack.
constexpr double kTouchRadius = 0.8;
/// s: a robot closing on its point goes no faster than its gap to touching
/// covered in this time. Its drive stops it from MAX_SPEED in two steps,
/// within a pixel (10 N on 0.5 kg: 33 px/s a step), so it reaches M at its
/// point's own share and not faster.
constexpr double kApproachTime = 0.1;

}  // namespace

// Zero once it touches: a robot that kept closing at its gap's pace would
// follow M wherever M went and keep it going (an adjuster chased a
// realignment's coast 0.65 px past the line).
double approach_speed(const RobotParams& p, double dist) {
  return std::clamp((dist - kTouchRadius * p.diameter) / kApproachTime, 0.0, p.max_speed);
}

Outcome work_at_point(const Situation& s, const Want& want, Behavior b) {
  if (want.behavior != b || parked(s, want)) return {};
  const Motion m = point_motion(s, want);
  // A spare standing by does not work: it goes to its place, then waits.
  if (s.info.standby && want.balance) return Proposal{m.speed > 0.0 ? Behavior::Repositioning : Behavior::Waiting, m};
  return Proposal{b, m};
}

Want couple_want(Specialty s, bool ccw, Behavior b) {
  if (s == Specialty::Pusher) return {PointType::PushRest, b, false};
  return {couple_point_of(s, ccw), b, true};
}

Want wanted_point(Specialty s, TaskType task, SubTask sub, int rotation_dir) {
  if (auto w = reorientation_want(s, task, sub)) return *w;
  if (auto w = realignment_want(s, task, sub)) return *w;
  if (auto w = pushing_want(s, task, sub)) return *w;
  if (auto w = rotating_want(s, task, sub, rotation_dir)) return *w;
  // Repositioning, standing by during a push or the temporary push,
  // settling: each robot to its rest point.
  return rest_want(s);
}

Want rest_want(Specialty s) { return {rest_point_of(s), Behavior::Repositioning, false}; }

bool parked(const Situation& s, const Want& want) {
  const auto point = s.info.points.find(want.point);
  return !want.balance && point != s.info.points.end() &&
         (point->second - s.self.position).norm() < 0.5 * s.params.diameter + s.params.diameter;
}

Motion point_motion(const Situation& s, const Want& want) {
  const RobotParams& p = s.params;
  const geom::Vec2 target = s.info.points.at(want.point);
  const double share = p.max_speed * (want.balance ? std::clamp(s.info.speed_scale, 0.0, 1.0) : 1.0);
  // The share is for the work at the point, not for the way there: an
  // adjuster called to realign walked the 50 px from its rest slot at the
  // correction's 12 px/s, 240 steps in which its pushers crept at 30%
  // (exp1 at 3 robots: a third of the run realigning). A robot told to
  // stand (share 0) stays where it is.
  const double dist = (target - s.self.position).norm();
  const double speed = want.balance && share > 0.0 ? std::max(share, approach_speed(p, dist)) : share;
  // Avoiding's force boost for a robot pressed against M (§4.3.1), given to
  // a couple: at the rotation points of a short or uneven edge the levers
  // can be too short for two robots at MAX_FORCE to beat the floor's
  // friction torque, and M then stands still however long they push (the
  // maze's bar turned by its 40 px ends). A rotation's couple boosts
  // whenever pressed; a reorientation's only while stalled, because there
  // the couple's unbalanced part, doubled, slides M off the line as it turns
  // (exp3 at 48: 2.8 px).
  const bool touching = want.balance && dist < kTouchRadius * p.diameter;
  const bool stalled = s.self.velocity.norm() < kStallSpeedShare * share;
  const bool pressed =
      touching && (want.behavior == Behavior::Rotating || (want.behavior == Behavior::Reorientation && stalled));
  // Told to stand (a pusher while an adjuster realigns, a couple side that
  // waits), a robot braced at MAX_FORCE is a wall: a right triangle's
  // realignment at 3 robots pushed M into its standing pusher and neither
  // moved for 2400 steps. It yields instead.
  const bool standing = want.balance && speed <= 0.0;
  const double force_limit = standing ? kStandForceShare * p.max_force : pressed ? p.max_force * p.boost_factor : 0.0;
  return Motion{target,
                speed,
                !want.balance,
                {DriveTarget::StabilizerPoint, static_cast<int>(want.point)},
                force_limit,
                !want.balance};
}

}  // namespace rp::robot
