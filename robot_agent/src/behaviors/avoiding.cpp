#include "rigorpush/robot/behaviors.hpp"

#include <algorithm>

namespace rp::robot {

// The thesis also boosts a repositioning robot's force through the crowd; we
// do not: a boosting herd presses its inner members into M (exp3 at 48
// robots: 3.3 px push deviation with it, 1.9 px without). The boost goes to
// couples pressed against M instead (point_motion).
bool avoiding_applies(const Situation& s, const Motion& m) { return s.crowded && m.avoidable; }

// A robot moving freely needs little force: at MAX_SPEED its rolling
// resistance is m·c·v (0.25 N for the default robot). What a crowded one
// pushes with beyond that goes into the robots in its way, and through a
// robot that touches M into M. Its drive would press at MAX_FORCE, more
// than M's whole slide force (10 N against 5.9 N for the default M), so one
// robot jostling the neighbour of M shoved it: the maze at 48 robots 3.3 px
// in a reposition, a bar at 12 robots 1.9 px. At half the slide force it
// takes more than two crowded robots pressing in line to move M; a heavy M
// keeps MAX_FORCE.
double avoiding_crowd_force(double slide_force, double max_force) { return std::min(max_force, 0.5 * slide_force); }

double avoiding_force_limit(const RobotParams& p, double force_limit) {
  const double own = force_limit > 0.0 ? force_limit : p.max_force;
  return p.crowd_force > 0.0 ? std::min(own, p.crowd_force) : force_limit;
}

}  // namespace rp::robot
