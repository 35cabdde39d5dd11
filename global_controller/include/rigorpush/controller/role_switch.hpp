#pragma once
// Specialty switching on the fly (thesis §6.1, issue 13): a robot whose own
// work is not needed now takes a specialty the step needs and nobody holds.
// A team of two is a pusher and one adjuster; the adjuster goes to the side
// M drifted to, and the pusher mans the couple's other side in a rotation.
// Teams with every specialty manned never switch. Pure: no DDS.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace rp::controller {

/// The specialties the current task and sub-task put to work.
struct RoleNeeds {
  bool pusher = false;
  bool left = false;
  bool right = false;
  bool needs(Specialty s) const;
};

/// What `frame` (the task whose frame the stabilizer holds: a reposition's
/// next move) and sub-task `sub` of task `type` need: a push its pushers
/// and the adjusters of the side C drifted to, a couple (rotation,
/// reorientation) both adjuster sides, a temporary push its pushers.
RoleNeeds role_needs(TaskType type, TaskType frame, SubTask sub);

/// One active robot: the specialty it was dealt and the one it holds now.
struct RoleHolder {
  std::uint16_t id = 0;
  Specialty dealt = Specialty::Pusher;
  Specialty now = Specialty::Pusher;
};

struct RoleSwitch {
  std::uint16_t id = 0;
  Specialty to = Specialty::Pusher;
};

/// The switches that man every needed specialty nobody holds: the robot
/// taken is one whose current specialty is not needed, the one dealt the
/// wanted specialty first, then one of the largest idle team, then the
/// lowest id. Deterministic for its input; none when every need is manned
/// or no robot is idle.
std::vector<RoleSwitch> switch_roles(const RoleNeeds& needs, std::vector<RoleHolder> holders);

/// A pusher free to join a rotation's couple, and where it stands (px).
struct FreePusher {
  std::uint16_t id = 0;
  geom::Vec2 position{0, 0};
};

/// Pushers a heavy M's rotation calls into its couple (issue 13: "pushers
/// rotate during rotations"): side 0 (left) and side 1 (right) lack
/// `short_by` robots to fill the rows their torque needs, and the pushers
/// nearest a side's couple point (`points`, px) go to it, the sides taking
/// one in turn, left first, while more than `keep_pushers` remain (the
/// temporary push needs them). Deterministic: ties go to the lower id.
std::vector<RoleSwitch> reinforce_couple(std::array<int, 2> short_by, std::vector<FreePusher> pushers,
                                         const std::array<geom::Vec2, 2>& points, int keep_pushers);

/// A new deal for a reposition (issue 13: "the next push starts without a
/// long reposition"): each team, the robots holding one specialty now
/// (`teams`, indexed by Specialty, their positions in px), takes a whole
/// specialty, so that in sum its members stand nearest the rest points of
/// the next task's frame (`rest`, indexed by Specialty, px). Before a push
/// north after one east, the old right adjusters (south of M) become its
/// pushers and nobody goes round M but the old left adjusters. The pushers'
/// team keeps at least `min_pushers` members. Returns `to[s]`, the
/// specialty the team holding s takes; ties keep the deal as it is.
std::array<Specialty, 3> nearest_deal(const std::array<std::vector<geom::Vec2>, 3>& teams,
                                      const std::array<geom::Vec2, 3>& rest, int min_pushers);

}  // namespace rp::controller
