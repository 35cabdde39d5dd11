#pragma once
// Paths for robots: the taxiing path from the entrance to M through a
// visibility graph around the obstacles (thesis Figure 23), the repositioning
// path around M inside its buffer zone (Figures 22 and 24), and the
// visibility test that decides when a robot must reposition.
// Units: px.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"

#include <optional>
#include <vector>

namespace rp::controller {

/// Robot diameters from M's boundary to its innermost repositioning lane.
inline constexpr double kRepositionClearance = 1.4;

/// The repositioning lane a robot `distance` px off M goes round in: the
/// first lane not nearer M than itself, 0 the innermost (`clearance` px
/// off M), the lanes 1.2 diameters apart, at most 4.
int lane_index(double distance, double clearance, double robot_diameter);

struct NavigationParams {
  double robot_radius = 5.0;           ///< px
  double obstacle_clearance = 3.0;     ///< px kept between a taxiing robot and obstacles
  double reposition_clearance = 14.0;  ///< px from M's boundary to the repositioning lane's centre line
  double width = 0.0, height = 0.0;    ///< workspace, px

  /// From the scenario's robot diameter d: radius d/2, 0.3 d from
  /// obstacles, the lane 1.4 d from M; the scenario's workspace.
  static NavigationParams from_scenario(const scenario::Scenario& s);
};

class Navigator {
 public:
  Navigator(std::vector<geom::Polygon> obstacles, NavigationParams params);

  /// Shortest collision-free polyline for a robot from `from` to `to` (px)
  /// around the obstacles and the disk `object` (M where it is now) sweeps
  /// turning about `centre`, grown by the repositioning clearance. The
  /// first point is the first waypoint after `from`; the last is `to`, or
  /// where the way enters the sweep if `to` lies inside it. Falls back to
  /// the straight line when no path exists.
  std::vector<geom::Vec2> taxi_path(const geom::Vec2& from, const geom::Vec2& to, const geom::Polygon& object,
                                    const geom::Vec2& centre) const;

  /// Waypoints around M's repositioning lane from the lane point nearest the
  /// robot to the lane point nearest `target`, the shorter way round unless
  /// an obstacle blocks it, ending at `target`. While M moves along the unit
  /// vector `moving` (a push), the way round its back is taken unless
  /// blocked: a way that runs ahead of M's front meets M.
  std::vector<geom::Vec2> reposition_path(const geom::Vec2& robot, const geom::Vec2& target,
                                          const geom::Polygon& object,
                                          const std::optional<geom::Vec2>& moving = std::nullopt) const;

  /// True if no robot in `others` stands in the first `look_ahead` px of
  /// `path` from `from`: within `clearance` px of that stretch and not
  /// behind `from` (px; typically 2.5 and 0.95 robot diameters).
  static bool way_clear(const geom::Vec2& from, const std::vector<geom::Vec2>& path,
                        const std::vector<geom::Vec2>& others, double look_ahead, double clearance);

  /// True if a robot can drive straight from `robot` to `target` without
  /// touching M. `target_normal` is M's outward normal where the target
  /// lies on its boundary, or zero for a target off M.
  bool visible(const geom::Vec2& robot, const geom::Vec2& target, const geom::Vec2& target_normal,
               const geom::Polygon& object) const;

  /// True if a robot at `robot` is left behind beyond the repositioning
  /// lanes round `object` (more than a diameter past the outermost), where
  /// walls stand between it and M and a taxi, not a lane, takes it back.
  bool left_behind(const geom::Vec2& robot, const geom::Polygon& object) const;

  /// True if a robot centred at p is inside the workspace and keeps the
  /// obstacle clearance.
  bool point_free(const geom::Vec2& p) const;
  /// True if the straight way from a to b crosses no obstacle (grown by a
  /// robot radius and the clearance).
  bool line_free(const geom::Vec2& a, const geom::Vec2& b) const { return segment_clear(a, b, grown_, -1, -1); }
  /// Shortest collision-free polyline from `from` to `to` (px) round the
  /// obstacles and the convex `keep_out` (a push's way, grown): the first
  /// point is the first waypoint after `from` (out of `keep_out` first if
  /// it is in it), the last `to`; empty when there is no way.
  std::vector<geom::Vec2> path_around(const geom::Vec2& from, const geom::Vec2& to,
                                      const geom::Polygon& keep_out) const;

 private:
  // Both ways round M at `clearance` px from it, the shorter first.
  std::pair<std::vector<geom::Vec2>, std::vector<geom::Vec2>> lane_ways(const geom::Vec2& robot,
                                                                        const geom::Vec2& target,
                                                                        const geom::Polygon& object,
                                                                        double clearance) const;
  // The shorter way round that no obstacle blocks, if any.
  std::optional<std::vector<geom::Vec2>> lane_path(const geom::Vec2& robot, const geom::Vec2& target,
                                                   const geom::Polygon& object, double clearance,
                                                   const std::optional<geom::Vec2>& moving) const;
  // True if a robot on `path` would touch an obstacle.
  bool blocked(const std::vector<geom::Vec2>& path) const;
  /// Dijkstra over the visibility graph of `blocks`' corners from `start`
  /// to `to`; `to_inside` (if given) gets the block `to` lies in (-1: none,
  /// or no way).
  std::vector<geom::Vec2> shortest_path(const geom::Vec2& start, const geom::Vec2& to,
                                        const std::vector<geom::Polygon>& blocks, int* to_inside) const;
  bool segment_clear(const geom::Vec2& a, const geom::Vec2& b, const std::vector<geom::Polygon>& blocks, int skip_a,
                     int skip_b) const;

  std::vector<geom::Polygon> obstacles_;
  std::vector<geom::Polygon> grown_;
  NavigationParams params_;
};

}  // namespace rp::controller
