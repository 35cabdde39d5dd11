#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

// The bottom of Figure 30: parked at its rest point, the robot keeps
// seeking it gently (arriving) so a robot brushing past does not move it.
Outcome waiting(const Situation& s, const Want& want) {
  if (!parked(s, want)) return {};
  return Proposal{Behavior::Waiting, point_motion(s, want)};
}

}  // namespace rp::robot
