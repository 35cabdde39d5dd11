#pragma once
// Where a rotation's couple stands. The stabilizer puts the couple on the
// edges its rays L3/L4 meet, perpendicular to the main axis; for a rotation
// that axis is free (M does not move along it), so it is chosen per shape:
// the axis whose left and right rotation points turn M with the least drift
// of C per radian turned.
//
// Why that measure: with the ellipsoidal limit surface of a rigid body
// sliding on a uniform floor (Howe & Cutkosky), a load of net force f and
// torque τ moves C by a distance proportional to f/τ per radian of turn. A
// couple on parallel edges (f = 0) turns M in place; among those the larger
// τ beats the floor's friction torque sooner. On a thin trapezoid pushed
// along its length the push frame's side edges are its short slanted ends
// (lever arms of a few px), where its long parallel sides give levers ten
// times as long and no drift.
//
// Units: px; axes are unit vectors in M's body frame.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/controller/stabilizer.hpp"
#include "rigorpush/controller/task_list.hpp"

#include <vector>

namespace rp::controller {

/// What a couple does per unit push force on each side.
struct CoupleQuality {
  double torque = 0.0;     ///< px: the turn's torque in the wanted sense (both sides' lever arms)
  double net_force = 0.0;  ///< |n_left + n_right|, 0 for parallel edges, at most 2
  bool turns = false;      ///< the couple turns M the wanted way
  /// Drift per torque, 1/px (the figure minimised); infinite if it does not turn.
  double drift_ratio() const;
};

/// The couple of a stabilizer with main axis `axis_body`, turning M
/// counter-clockwise when `ccw`.
CoupleQuality couple_quality(const geom::Polygon& shape, const StabilizerParams& p, const geom::Vec2& axis_body,
                             bool ccw);

/// The best body-frame axis for a rotation of M `ccw`: least drift ratio,
/// ties (within 1e-9 /px) to the larger torque, then to `preferred` (the
/// frame the robots already stand in). Candidates: `preferred` and, for each
/// edge, the axes whose L3 or L4 ray points along the edge's outward normal.
geom::Vec2 best_couple_axis(const geom::Polygon& shape, const StabilizerParams& p, bool ccw,
                            const geom::Vec2& preferred);

/// `tasks` with every rotation (and the reposition before it) in the frame
/// of its best couple; pushes keep the push direction as their axis.
std::vector<Task> with_couple_axes(std::vector<Task> tasks, const geom::Polygon& shape, const StabilizerParams& p);

}  // namespace rp::controller
