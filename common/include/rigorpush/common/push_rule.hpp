#pragma once
// Which headings M can be pushed at in which directions (issue 12).
//
// The stabilizer pushes M from behind at the foot of the perpendicular from
// C on the edge the ray from C against the push leaves through: the force
// acts through C along that edge's inward normal. When the normal is off the
// push direction by an angle φ, every px along the path drifts C tan φ px off
// it, and the adjusters' edges are as far off the lateral, so a realignment
// pushes M along the path as much as across it: past a few degrees the
// sub-tasks fight and the push stalls. The rule lets the planner push only
// along directions that an edge meets squarely.
//
// Units: px and radians.

#include "rigorpush/common/geometry.hpp"

namespace rp {

struct PushRule {
  geom::Polygon shape;         ///< M (not M'), convex, CCW, about its centre C
  double robot_diameter = 10;  ///< px: the pusher must touch the edge away from its corners
  double max_obliquity = 0;    ///< rad: largest allowed angle between push direction and edge normal
  /// px: a push shorter than this is allowed at any obliquity. The
  /// controller ends a push within its end tolerance, so it never carries
  /// such a push out; a re-plan from a stalled M's pose starts with one.
  double min_push = 0;
  /// Smallest cosine allowed between an adjuster's push and the lateral: a
  /// realignment pushes M sideways with one adjuster a side at MAX_FORCE,
  /// which must beat floor friction, so cos φ > μ·m·g / MAX_FORCE. 0: no
  /// condition on the adjusters' edges.
  double adjuster_min_cos = 0;

  /// Angle (rad, in [0, π]) between the world push direction dir and the
  /// inward normal of the edge a pusher meets with M at heading theta; π when
  /// the foot of the perpendicular from C lies within a robot radius of the
  /// edge's ends (a pusher there would turn M).
  double obliquity(double theta, const geom::Vec2& dir) const;
  /// Cosine between the lateral push of the adjuster on side `side` (+1
  /// left, -1 right of the push direction dir) and the inward normal of the
  /// edge the stabilizer gives it (its Figure 19 rule), at heading theta.
  double adjuster_cos(double theta, const geom::Vec2& dir, int side) const;
  /// True when M at heading theta may be pushed by the world vector move
  /// (px; its direction, and its length against min_push): the pusher's
  /// edge within max_obliquity, each adjuster's within adjuster_min_cos.
  bool allows(double theta, const geom::Vec2& move) const;
};

}  // namespace rp
