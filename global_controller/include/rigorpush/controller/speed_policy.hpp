#pragma once
// The balance-feedback speed policy: the share of MAX_SPEED a robot seeking
// a balance point uses, from what the path monitor measured of M this step.
// Pushers cruise, slow towards a segment's end and ease off while a drift
// is corrected; a couple turns M slowing towards its target heading, each
// side easing off as C drifts along its push. Units: px, rad, shares of
// MAX_SPEED.

#include <limits>

#include "rigorpush/common/protocol.hpp"
#include "rigorpush/controller/monitor_params.hpp"
#include "rigorpush/controller/team_sizing.hpp"

namespace rp::controller {

/// What the path monitor measured of M against its task this step.
struct Measure {
  double lateral = 0.0;             ///< signed px, + left of the segment
  double lateral_rate = 0.0;        ///< px/s M moves sideways, + to the left
  double max_speed = 50.0;          ///< px/s, the robots' MAX_SPEED
  /// The pushers' edge is not square to the push (a diamond's): their own
  /// push drifts M sideways, so a realignment's win does not last.
  bool oblique_push = false;
  double heading_error = 0.0;       ///< rad, + counter-clockwise
  double rotation_remaining = 0.0;  ///< rad still to turn in the rotation's direction
  double remaining = 0.0;           ///< px to the segment end
  /// px M goes along the push before it touches a spare in its way
  /// (PathMonitor::clear_ahead): the pushers stop for it as for the end.
  double clear_ahead = std::numeric_limits<double>::infinity();
  double deviation = 0.0;           ///< px: from the segment's line in a push, from p_i in a rotation
  bool deviation_rotate = false;    ///< the deviation is the rotate measure
  /// rad M would still turn towards its target heading if let go now (its
  /// spin against the floor's friction torque alone); 0 turning away.
  double coast = 0.0;
  /// Share of MAX_SPEED the push's pushers cruise at: what their force
  /// allows, at most the top cruise (team_sizing.hpp cruise_share).
  double cruise = top_cruise_share();
  /// The correcting side of a realignment slides M at rest on its own. A
  /// heavy M's side that cannot steers it only while the pushers keep it
  /// moving, so they never stand still.
  bool correction_slides = true;
};

class SpeedPolicy {
 public:
  explicit SpeedPolicy(const MonitorParams& p) : p_(p) {}

  /// An adjuster turning M in a couple (a rotation when `rotation`, else a
  /// reorientation). `drift_along` is how far C has moved along this side's
  /// push direction from where it should be, px: that side eases off (fully
  /// at 2ε) so the other pushes C back; a drift the other way speeds it up
  /// to twice the base.
  double couple(bool rotation, const Measure& m, double drift_along) const;
  /// A couple's member standing by at its rest slot, `off_slot` px from it:
  /// it parks there.
  double standby(double off_slot) const;
  /// The temporary push of Algorithm 4.6: the pushers push C back towards
  /// p_i, slowing as the rest of their leg (m.remaining, px) shrinks; the
  /// adjusters stand by.
  double temporary_push(Specialty s, const Measure& m) const;
  /// A push, with its realignment sub-task. Realigning, the pushers ease
  /// off as the drift grows; on an edge not square to the push
  /// (m.oblique_push) they come back to the cruise as M returns to the line
  /// (m.lateral_rate).
  double push(Specialty s, SubTask sub, const Measure& m) const;

 private:
  /// err / full, within [min_speed_scale, 1].
  double ramp(double err, double full) const;
  /// ramp, at most the correcting speed: the pace of a push that corrects
  /// (the temporary push).
  double correcting_ramp(double err, double full) const;
  MonitorParams p_;
};

}  // namespace rp::controller
