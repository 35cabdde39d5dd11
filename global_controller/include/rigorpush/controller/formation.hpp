#pragma once
// Where each member of a team stands when a team has more than one robot.
//
// The thesis sends every robot of a specialty to the same point, so a team
// of 16 crowds it, its members shove each other and M (its Tables 3-13 count
// hundreds of such collisions per run and M strays at 48 robots). Here the
// controller gives each member its own slot around the stabilizer's point:
//  - rest points: a row parallel to the point's edge, 1.6 diameters apart,
//    further rows outwards; a heavy push's workers (several pushing in
//    columns) rest in their columns instead, straight behind them;
//  - balance and rotation points: columns along the point's edge, a little
//    more than a diameter apart, placed symmetrically about the point so the
//    team's pushes still act through it (rotation points stay on their side
//    of the balance point, so every push turns M the same way); members
//    beyond the columns queue behind them and push the robot in front, or
//    for a rotation point stand by at their rest slots;
//  - orientation points: one column at the point (they act at a corner).
// A robot still asks for a point by its type and gets its own slot; it
// never learns about the others. Units: px.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/controller/stabilizer.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace rp::controller {

/// A member's place in its team: rank 0..size-1 (rank 0 nearest the point).
struct TeamSlot {
  int rank = 0;
  int size = 1;
  /// Rows a rotation point's columns keep (couple_rows); the members
  /// beyond them stand by at their rest slots.
  int couple_rows = 1;
  /// Members of the team a push sets to work at its balance point
  /// (push_workers); above one, ranks below it rest in that point's columns,
  /// straight behind the column each pushes in, and the rest of the team in
  /// the rows beyond. 0 or 1: every rank in the rows.
  int workers = 0;
};

/// The team in rank order: by `order` (the rank keys), then by id; members
/// without a key after those with one.
std::vector<std::uint16_t> ranked_team(std::vector<std::uint16_t> team_ids, const std::map<std::uint16_t, int>& order);

/// Rank of `id` among `team_ids` (the active members of its specialty):
/// in ascending `order` (id -> key), members without a key after those
/// with one, ties and keyless members in ascending id order.
TeamSlot team_slot(std::uint16_t id, std::vector<std::uint16_t> team_ids,
                   const std::map<std::uint16_t, int>& order = {});

/// Where a robot may park: `p` inside the workspace, clear of obstacles and
/// reachable in a straight line from `from` (a slot behind a wall is free
/// but no robot gets there).
using FreePoint = std::function<bool(const geom::Vec2& from, const geom::Vec2& p)>;

/// World position of member `slot` at point `t` of the stabilizer's current
/// frame. A team of one gets the point itself. Rest slots that `free`
/// rejects (a row running into a wall or an obstacle) are skipped.
geom::Vec2 formation_point(const Stabilizer& st, PointType t, const TeamSlot& slot, double robot_diameter,
                           const FreePoint& free = {});

/// True if `p` lies where worker `slot` of a heavy push may walk up into its
/// column from: behind the balance point's edge, within a diameter of the
/// block of rest slots in its columns (TeamSlot::workers). False for a
/// spare, a light push, a point other than a rest point.
bool in_column_block(const Stabilizer& st, PointType t, const TeamSlot& slot, const geom::Vec2& p,
                     double robot_diameter);

/// Columns a team of `team` robots stands in at balance point `t` (1 for
/// the other kinds of point).
int formation_columns(const Stabilizer& st, PointType t, int team, double robot_diameter);

/// The row member `slot` stands in at balance point `t`: 0 against M, 1
/// queued behind the first row, ... (0 for the other kinds of point).
int formation_row(const Stabilizer& st, PointType t, const TeamSlot& slot, double robot_diameter);

/// How big a rotation's couple must be: `members` robots a side, in `rows`
/// rows of the side's columns.
struct CoupleSize {
  int members = 1;
  int rows = 1;
};

/// Most robots a side of a couple is sized for.
inline constexpr int kMaxCoupleMembers = 1000;

/// The couple at rotation points `left` and `right` whose pushes beat
/// `torque` (N·m), each robot pushing with `force` (N) at its column's
/// lever, through the robots in front of it in a column; `metres_per_px`
/// scales the levers. A light M's takes one robot a side in one row; so
/// does a vertex couple (a vertex has room for one).
CoupleSize couple_size(const Stabilizer& st, PointType left, PointType right, double torque, double force,
                       double metres_per_px, double robot_diameter);

/// True if member `slot` stands by at its rest slot instead of pushing at
/// rotation point `t` (beyond the couple's rows of its columns).
bool formation_standby(const Stabilizer& st, PointType t, const TeamSlot& slot, double robot_diameter);

}  // namespace rp::controller
