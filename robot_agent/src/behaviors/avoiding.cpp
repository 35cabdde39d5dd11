#include "rigorpush/robot/behaviors.hpp"

namespace rp::robot {

// The thesis also boosts a repositioning robot's force through the crowd; we
// do not: a boosting herd presses its inner members into M (exp3 at 48
// robots: 3.3 px push deviation with it, 1.9 px without). The boost goes to
// couples pressed against M instead (point_motion).
bool avoiding_applies(const Situation& s, const Motion& m) { return s.crowded && m.avoidable; }

}  // namespace rp::robot
