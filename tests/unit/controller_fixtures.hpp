#pragma once
// Shapes, parameters and checks the controller-core test files share.

#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/navigation.hpp"
#include "rigorpush/controller/path_monitor.hpp"
#include "rigorpush/controller/stabilizer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace rp::controller::testing {

using geom::Polygon;
using geom::Vec2;

inline const Polygon kRect{{-50, -33}, {50, -33}, {50, 33}, {-50, 33}};
/// Experiment 4's 12-gon ("circle"): 22 px edges, too short for a couple's row.
inline const Polygon kGon12{{41.854, 7.38},    {32.557, 27.318},  {14.536, 39.937},   {-7.38, 41.854},
                            {-27.318, 32.557}, {-39.937, 14.536}, {-41.854, -7.38},   {-32.557, -27.318},
                            {-14.536, -39.937}, {7.38, -41.854},  {27.318, -32.557},  {39.937, -14.536}};

inline void expect_point(const Vec2& got, double x, double y, const char* what) {
  EXPECT_NEAR(got.x(), x, 1e-6) << what;
  EXPECT_NEAR(got.y(), y, 1e-6) << what;
}

inline StabilizerParams params() {
  StabilizerParams p;
  p.robot_diameter = 10;
  p.rest_distance = 25;
  p.gamma = geom::deg_to_rad(20);
  return p;
}

inline MonitorParams monitor_params() {
  MonitorParams p;
  p.align_epsilon = 0.5;
  p.orient_epsilon = geom::deg_to_rad(0.5);
  p.robot_diameter = 10;
  return p;
}

/// The robots as dealt at step 0, then standing at their rest slots,
/// ranked, at step 1 (M at the origin, heading 0): the first push has
/// begun. Returns them as placed.
inline std::vector<RobotView> start_push_at_rest(PathMonitor& m, std::vector<RobotView> placed) {
  m.update(0, {0, 0, 0}, {0, 0}, placed);
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  for (RobotView& r : placed) r.position = m.point_for(m.rest_point(r.specialty), r.id, r.specialty);
  m.rank_teams(placed);
  m.update(1, {0, 0, 0}, {0, 0}, placed);
  EXPECT_EQ(m.task().type, TaskType::Push);
  return placed;
}

/// Twelve robots a team, dealt far off, at their rest slots as the first
/// push begins (start_push_at_rest).
inline std::vector<RobotView> teams_of_twelve_at_rest(PathMonitor& m) {
  std::vector<RobotView> dealt;
  std::uint16_t id = 1;
  for (Specialty s : kSpecialties) {
    for (int k = 0; k < 12; ++k) dealt.push_back({id++, s, {-500.0, 10.0 * id}, false});
  }
  return start_push_at_rest(m, dealt);
}

inline std::vector<RobotView> robots_at(const Stabilizer& st) {
  return {{1, Specialty::Pusher, st.point(PointType::PushRest), false},
          {2, Specialty::LeftAdjuster, st.point(PointType::LeftRest), false},
          {3, Specialty::RightAdjuster, st.point(PointType::RightRest), false}};
}

inline scenario::Scenario fleet_scenario() {
  scenario::Scenario s;
  s.workspace = {1000, 800};
  s.obstacles = {{{0, 100}, {60, 100}, {60, 160}, {0, 160}}};
  s.object.vertices = kRect;
  s.start = {300, 300, 0};
  s.robots.diameter = 10;
  s.robots.entrance = {40, 40};
  return s;
}

// A 1000 x 800 px workspace; kRect placed at (300, 300) in it.
inline NavigationParams workspace() {
  NavigationParams p;
  p.width = 1000;
  p.height = 800;
  return p;
}
inline const Polygon kPlacedRect = geom::translate(kRect, {300, 300});

// Every waypoint but the target on the lane `lane` px from m (round corners
// are circumscribed: their vertices stand a little out).
inline void expect_lane(const std::vector<Vec2>& path, const Polygon& m, double lane) {
  ASSERT_GE(path.size(), 3u);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double d = geom::distance_point_convex(path[i], m);
    EXPECT_GE(d, lane - 1e-6) << i;
    EXPECT_LE(d, lane + 1.0) << i;
  }
}

}  // namespace rp::controller::testing
