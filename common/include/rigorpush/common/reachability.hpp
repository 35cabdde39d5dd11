#pragma once
// Can the robots get from the entrance to M at all? A breadth-first flood of
// the positions a robot's centre may take (a robot radius clear of the
// workspace edge, the obstacles and M at its start pose), on a grid a
// quarter of a robot diameter fine: a passage 1.5 diameters wide is always
// found; a narrower one may be reported closed, which errs on the side of
// not starting a run the robots might not be able to join.
//
// Units: px.

#include "rigorpush/common/geometry.hpp"

#include <vector>

namespace rp::scenario {

struct ReachQuery {
  double width = 0.0, height = 0.0;      ///< workspace, px
  std::vector<geom::Polygon> obstacles;  ///< convex, absolute
  geom::Polygon object;                  ///< M placed at its start pose, absolute
  geom::Vec2 entrance{0, 0};             ///< where robots appear, px
  double robot_diameter = 10.0;          ///< px
};

/// The cells the flood's grid has, a quarter of a robot diameter apart; a
/// double, for a scenario's may not fit an int.
double reach_cells(const ReachQuery& q);

/// True if a robot at the entrance can drive to within a grid cell of
/// touching M.
bool robots_reach_object(const ReachQuery& q);

}  // namespace rp::scenario
