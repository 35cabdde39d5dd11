#include "rigorpush/controller/speed_policy.hpp"

#include <algorithm>
#include <cmath>

namespace rp::controller {

namespace {
// Share of the adjuster's correcting pace at which M coming back to the
// line counts as the correction won (SpeedPolicy::push).
constexpr double kWinningReturn = 0.5;
// px between M's front and a spare in its way at which the pushers stand:
// within a pixel the slowest push still meets it in a few steps.
constexpr double kClearAheadStop = 1.0;
}  // namespace

double SpeedPolicy::ramp(double err, double full) const { return std::clamp(err / full, p_.min_speed_scale, 1.0); }

double SpeedPolicy::correcting_ramp(double err, double full) const {
  return std::min(p_.correcting_speed_scale, ramp(err, full));
}

double SpeedPolicy::couple(bool rotation, const Measure& m, double drift_along) const {
  // A light M pushed hard turns on its momentum, not on its pushers' pace:
  // a 60-px 9-gon still turned 1.4° past its target after they stopped.
  // They let go once its spin alone carries it there, and push again if
  // it stops short.
  if (m.coast >= (rotation ? m.rotation_remaining : std::abs(m.heading_error))) return 0.0;
  // Slowing the turn as the target heading nears lets the 0.5° window
  // catch it (at full speed M turns more than a degree per step).
  const double base = rotation
                          ? std::min(p_.rotate_speed_scale, ramp(m.rotation_remaining, p_.rotate_slow_angle))
                          : std::min(p_.rotate_speed_scale, ramp(std::abs(m.heading_error), 4.0 * p_.orient_epsilon));
  // Hold C in place: the couple's two pushes are never exactly equal, and
  // whatever the difference beats the floor's friction moves C. Full easing
  // (that side stops) at a drift of two ε: a couple that keeps C on its
  // point within about a pixel.
  const double gain = 1.0 / std::max(1e-6, 2.0 * p_.align_epsilon);
  return base * std::clamp(1.0 - gain * drift_along, 0.0, 2.0);
}

double SpeedPolicy::standby(double off_slot) const {
  return off_slot < p_.robot_diameter ? 0.0 : p_.correcting_speed_scale;
}

double SpeedPolicy::temporary_push(Specialty s, const Measure& m) const {
  if (s != Specialty::Pusher) return 1.0;
  // On what is left of its own leg, not on C's distance from p_i: pushed
  // the wrong way (a pusher on an edge whose normal leads off the leg),
  // the deviation grows and a ramp on it never slowed them (an obtuse
  // triangle at 48 robots: 7.6 -> 27 px in 100 steps).
  return correcting_ramp(std::max(0.0, m.remaining), 2.0 * p_.rotation_recentre);
}

double SpeedPolicy::push(Specialty s, SubTask sub, const Measure& m) const {
  const bool realigning = sub == SubTask::DriftedLeft || sub == SubTask::DriftedRight;
  if (realigning && s != Specialty::Pusher) return ramp(std::abs(m.lateral), 4.0 * p_.align_epsilon);
  if (s != Specialty::Pusher) return 1.0;
  if (m.remaining <= p_.push_end_tolerance) return 0.0;  // at the end: hold while the adjusters finish
  // A spare in M's way is an end too, one that moves off: M driven into
  // one crossing its front in a crowd (the maze at 48 robots) turned 3.6°,
  // and the reorientation cost 250 steps. Touching, they wait.
  if (m.clear_ahead <= kClearAheadStop) return 0.0;
  const double stop = std::min(m.remaining, m.clear_ahead);
  if (!realigning) return std::min(std::max(m.cruise, p_.min_speed_scale), ramp(stop, p_.slow_distance));
  // A back edge that is not square to the push (a diamond, a polygon's
  // oblique side) pushes M sideways as well as forward: the pushers ease off
  // as the drift grows and stand still beyond push_stop_lateral, so the adjuster's
  // correction wins instead of chasing it.
  // An 18-kg M's two adjusters give 20 N against 53 N of friction: at rest
  // it never moves sideways (exp7_heavy at 12 robots stalled 12,000 steps),
  // while moving their push turns its slide. There the pushers keep going,
  // slowest.
  const double span = std::max(1e-6, p_.push_stop_lateral - p_.align_epsilon);
  const double ease = std::clamp(1.0 - (std::abs(m.lateral) - p_.align_epsilon) / span, 0.0, 1.0);
  const double cruise = std::min(std::max(m.cruise, p_.min_speed_scale), ramp(stop, p_.slow_distance));
  const double easing = ease * std::min(p_.correcting_speed_scale, cruise);
  // On an edge not square to the push (a diamond's), once the correction
  // wins (M comes back towards the line), the pushers return to the cruise
  // in proportion to its pace: fully when M comes back at kWinningReturn
  // of the pace the adjuster pushes at. Their own push drifts M again at
  // once, so easing for the whole realignment held the diamond at a third
  // of the cruise for 60% of its pushes (exp2 at 3 robots: 5408 time-steps;
  // returning, 4736). On a square edge the drift is not theirs and the
  // win lasts: returning there, a rectangle's C swung across the line and
  // back at 12 robots, each side's adjuster catching it in turn (exp5_fine
  // 2836 -> 3650 steps).
  const double back = m.max_speed > 0.0 ? -std::copysign(1.0, m.lateral) * m.lateral_rate / m.max_speed : 0.0;
  const double pushed = ramp(std::abs(m.lateral), 4.0 * p_.align_epsilon);
  const double win = m.oblique_push ? std::clamp(back / (kWinningReturn * pushed), 0.0, 1.0) : 0.0;
  const double share = std::max(easing, win * cruise);
  return m.correction_slides ? share : std::max(p_.min_speed_scale, share);
}

}  // namespace rp::controller
