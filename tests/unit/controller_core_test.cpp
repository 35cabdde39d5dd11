#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/formation.hpp"
#include "rigorpush/controller/metrics.hpp"
#include "rigorpush/controller/navigation.hpp"
#include "rigorpush/controller/path_monitor.hpp"
#include "rigorpush/controller/report.hpp"
#include "rigorpush/controller/stabilizer.hpp"
#include "rigorpush/controller/task_list.hpp"
#include "rigorpush/controller/traffic_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using geom::Polygon;
using geom::Vec2;

namespace {
const Polygon kRect{{-50, -33}, {50, -33}, {50, 33}, {-50, 33}};

void expect_point(const Vec2& got, double x, double y, const char* what) {
  EXPECT_NEAR(got.x(), x, 1e-6) << what;
  EXPECT_NEAR(got.y(), y, 1e-6) << what;
}

StabilizerParams params() {
  StabilizerParams p;
  p.robot_diameter = 10;
  p.rest_distance = 25;
  p.gamma = geom::deg_to_rad(20);
  return p;
}
}  // namespace

TEST(TaskList, RepositionBeforeEachNewPushDirection) {
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 50, 0}, {200, 50, 0}};
  const auto t = build_tasks(path);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].type, TaskType::Reposition);
  EXPECT_EQ(t[1].type, TaskType::Push);
  EXPECT_EQ(t[2].type, TaskType::Reposition);
  EXPECT_EQ(t[3].type, TaskType::Push);
  expect_point(t[3].axis, 0, 1, "second push goes up");
  EXPECT_NEAR(t[3].length(), 50, 1e-12);
}

TEST(TaskList, RotationGetsRepositionAndDirection) {
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}, {100, 80, 0.5}};
  const auto t = build_tasks(path);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[2].type, TaskType::Reposition);
  EXPECT_EQ(t[3].type, TaskType::Rotate);
  EXPECT_EQ(t[3].rotation_dir, +1);
  EXPECT_NEAR(t[3].target_theta, 0.5, 1e-12);
  EXPECT_EQ(t[4].type, TaskType::Reposition);  // after a rotation the robots stand anew
}

TEST(Stabilizer, RectanglePointsByHand) {
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  expect_point(st.point(PointType::PushBalance), -50, 0, "p_u");
  expect_point(st.point(PointType::PushRest), -75, 0, "p_r");
  expect_point(st.point(PointType::LeftBalance), 0, 33, "l_a");
  expect_point(st.point(PointType::LeftRest), 0, 58, "l_ar");
  expect_point(st.point(PointType::RightBalance), 0, -33, "r_a");
  expect_point(st.point(PointType::RightRest), 0, -58, "r_ar");
  // Orientation points: the left edge's vertices inset by a robot radius;
  // l_o ahead of C turns M clockwise, r_o behind it counter-clockwise.
  expect_point(st.point(PointType::LeftOrientL), 45, 33, "l_o");
  expect_point(st.point(PointType::LeftOrientR), -45, 33, "r_o");
  // Rotation points: L3/L4 turned by ±20° meet y = ±33 at x = ±33 / tan(70°)
  // = 12.0, less than the lever floor of 60% of the 50 px from the foot to
  // the corner, so they sit at x = ±30 (and more than a diameter from it).
  ASSERT_LT(33.0 / std::tan(geom::deg_to_rad(70)), 30.0);
  const double x = 30.0;
  expect_point(st.point(PointType::LeftRotCcw), -x, 33, "l_r");
  expect_point(st.point(PointType::LeftRotCw), x, 33, "l_l");
  expect_point(st.point(PointType::RightRotCcw), x, -33, "r_r");
  expect_point(st.point(PointType::RightRotCw), -x, -33, "r_l");
  EXPECT_NEAR(st.gamma_used(), geom::deg_to_rad(20), 1e-12);
}

TEST(Stabilizer, PointsRideWithThePose) {
  Stabilizer st(kRect, params());
  st.update({200, 100, geom::kPi / 2}, {1, 0});  // body axis +x, M turned to face up
  expect_point(st.point(PointType::PushBalance), 200, 50, "p_u below C");
  expect_point(st.point(PointType::LeftBalance), 167, 100, "l_a to the left");
  EXPECT_NEAR(st.axis_angle(), geom::kPi / 2, 1e-12);
}

TEST(Stabilizer, PushTorqueSignsMatchTheirNames) {
  // A robot at a point pushes along the inward normal of its edge; the
  // torque about C must turn M the way the point's name says.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  auto torque_down = [&](PointType t) { return geom::cross(st.body_point(t), Vec2{0, -1}); };
  auto torque_up = [&](PointType t) { return geom::cross(st.body_point(t), Vec2{0, 1}); };
  EXPECT_LT(torque_down(PointType::LeftOrientL), 0);  // clockwise
  EXPECT_GT(torque_down(PointType::LeftOrientR), 0);  // counter-clockwise
  EXPECT_GT(torque_down(PointType::LeftRotCcw), 0);
  EXPECT_GT(torque_up(PointType::RightRotCcw), 0);
  EXPECT_LT(torque_down(PointType::LeftRotCw), 0);
  EXPECT_LT(torque_up(PointType::RightRotCw), 0);
}

TEST(Stabilizer, Figure19VertexHitTakesTheNextEdgeAndDoesNotFlipFlop) {
  const Polygon diamond{{0, -50}, {50, 0}, {0, 50}, {-50, 0}};
  Stabilizer st(diamond, params());
  st.update({0, 0, 0}, {1, 0});
  // L2 meets the corner (-50, 0): the edge after it, from (-50,0) to (0,-50).
  EXPECT_EQ(st.edge_of(PointType::PushBalance), 3u);
  expect_point(st.point(PointType::PushBalance), -25, -25, "p_u at the foot on e3");
  // Tilting the axis so L2 meets e2 a little before the corner keeps e3.
  for (double deg : {1.0, -1.0, 3.0, -3.0, 1.0}) {
    st.update({0, 0, 0}, geom::rotate(Vec2{1, 0}, geom::deg_to_rad(deg)));
    EXPECT_EQ(st.edge_of(PointType::PushBalance), 3u) << deg;
  }
  st.reset_memory();
  st.update({0, 0, 0}, geom::rotate(Vec2{1, 0}, geom::deg_to_rad(-30)));
  EXPECT_EQ(st.edge_of(PointType::PushBalance), 2u);  // far from the corner the ray's own edge
}

TEST(Stabilizer, GammaShrinksToStayOnTheBalanceEdge) {
  // A narrow bar: at 20° the rotation rays would leave the long side.
  const Polygon bar{{-50, -5}, {50, -5}, {50, 5}, {-50, 5}};
  Stabilizer st(bar, params());
  st.update({0, 0, 0}, {0, 1});  // axis along the short side: L3/L4 meet the short ends
  EXPECT_LT(st.gamma_used(), geom::deg_to_rad(20));
  EXPECT_EQ(st.edge_of(PointType::LeftRotCcw), st.edge_of(PointType::LeftBalance));
}

namespace {
MonitorParams monitor_params() {
  MonitorParams p;
  p.align_epsilon = 0.5;
  p.orient_epsilon = geom::deg_to_rad(0.5);
  p.robot_diameter = 10;
  return p;
}

std::vector<RobotView> robots_at(const Stabilizer& st) {
  return {{1, Specialty::Pusher, st.point(PointType::PushRest), false},
          {2, Specialty::LeftAdjuster, st.point(PointType::LeftRest), false},
          {3, Specialty::RightAdjuster, st.point(PointType::RightRest), false}};
}
}  // namespace

TEST(PathMonitor, RepositionThenPushThenSettle) {
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  const std::vector<RobotView> far{{1, Specialty::Pusher, {-500, 0}, false}};
  m.update(0, {0, 0, 0}, {0, 0}, far);
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  EXPECT_EQ(m.task().type, TaskType::Push);
  m.update(2, {60, 0, 0}, {20, 0}, {});
  EXPECT_EQ(m.task().type, TaskType::Push);
  EXPECT_NEAR(m.progress(), 0.6, 1e-9);
  EXPECT_LT(m.speed_scale(Specialty::Pusher), 1.0 + 1e-12);
  m.update(3, {99.8, 0, 0}, {5, 0}, {});  // within the 0.5 px end tolerance
  EXPECT_TRUE(m.settling());
  EXPECT_FALSE(m.finished());
  m.update(4, {99.9, 0, 0}, {0.01, 0}, {});
  EXPECT_TRUE(m.finished());
}

TEST(PathMonitor, PusherSlowsNearTheSegmentEnd) {
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {10, 0, 0}, {0, 0}, {});
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::Pusher), 0.6);  // cruise
  m.update(3, {85, 0, 0}, {0, 0}, {});
  EXPECT_NEAR(m.speed_scale(Specialty::Pusher), 0.5, 1e-9);  // 15 px left of a 30 px slow zone
  m.update(4, {90, 0.7, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedLeft);
  // Slowed while the adjusters correct (0.3), and eased by the drift: 0.2 px
  // past ε of the 2ε (1 px) over which the pushers stop.
  EXPECT_NEAR(m.speed_scale(Specialty::Pusher), 0.3 * 0.8, 1e-9);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::RightAdjuster), 0.35);  // 0.7 px of a 2 px ramp
  m.update(5, {91, 1.6, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedLeft);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::Pusher), 0.0);  // beyond 3ε they stand still
}

TEST(PathMonitor, SubTasksStartAboveThresholdAndEndWellInside) {
  PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {50, 0.4, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::None);  // 0.4 px is within ε = 0.5 (errata: only *more than* ε starts it)
  m.update(3, {50, 0.6, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedLeft);
  m.update(4, {50, 0.3, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedLeft);  // hysteresis
  m.update(5, {50, 0.1, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::None);
  m.update(6, {50, -0.7, 0}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedRight);
  m.update(7, {50, -0.7, geom::deg_to_rad(-1)}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::TurnedCw);  // reorientation outranks realignment
  EXPECT_NEAR(m.deviation(), 0.7, 1e-9);
  // A correction that overshoots turns back, it does not keep turning the
  // same way (it did once: M spun a whole turn at 48 robots).
  m.update(8, {50, -0.4, geom::deg_to_rad(0.4)}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::TurnedCcw);
  m.update(9, {50, -0.7, geom::deg_to_rad(0.1)}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedRight);  // well inside: back to the drift
}

TEST(PathMonitor, RepositionTimesOut) {
  auto p = monitor_params();
  p.ready_timeout_steps = 10;
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), p);
  const std::vector<RobotView> far{{1, Specialty::Pusher, {-500, 0}, false}};
  m.update(0, {0, 0, 0}, {0, 0}, far);
  m.update(5, {0, 0, 0}, {0, 0}, far);
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  m.update(10, {0, 0, 0}, {0, 0}, far);
  EXPECT_EQ(m.task().type, TaskType::Push);
}

namespace {
scenario::Scenario fleet_scenario() {
  scenario::Scenario s;
  s.workspace = {1000, 800};
  s.obstacles = {{{0, 100}, {60, 100}, {60, 160}, {0, 160}}};
  s.object.vertices = kRect;
  s.start = {300, 300, 0};
  s.robots.diameter = 10;
  s.robots.entrance = {40, 40};
  return s;
}
}  // namespace

TEST(Fleet, DealsSpecialtiesInIdOrderWhateverTheRegistrationOrder) {
  const auto s = fleet_scenario();
  Fleet a(s), b(s);
  for (std::uint16_t id : std::vector<std::uint16_t>{5, 2, 9, 1}) a.register_robot(id);
  for (std::uint16_t id : std::vector<std::uint16_t>{1, 9, 2, 5}) b.register_robot(id);
  EXPECT_FALSE(a.find(5)->specialty.has_value());  // not dealt before the start
  a.start(7);
  b.start(7);
  EXPECT_EQ(*a.find(1)->specialty, Specialty::Pusher);
  EXPECT_EQ(*a.find(2)->specialty, Specialty::LeftAdjuster);
  EXPECT_EQ(*a.find(5)->specialty, Specialty::RightAdjuster);
  EXPECT_EQ(*a.find(9)->specialty, Specialty::Pusher);
  for (std::uint16_t id : std::vector<std::uint16_t>{1, 2, 5, 9}) EXPECT_EQ(a.find(id)->spawn, b.find(id)->spawn);
}

TEST(Fleet, LateJoinerTakesTheSmallestTeamAndLossesAreTracked) {
  const auto s = fleet_scenario();
  Fleet f(s);
  for (std::uint16_t id : std::vector<std::uint16_t>{1, 2, 3, 4}) f.register_robot(id);
  f.start(1);
  const Member& late = f.register_robot(12, {f.find(1)->spawn, f.find(2)->spawn});
  EXPECT_EQ(*late.specialty, Specialty::LeftAdjuster);  // pushers 2, left 1, right 1
  EXPECT_NE(late.spawn, f.find(1)->spawn);
  EXPECT_FALSE(f.missing_specialty());
  EXPECT_EQ(f.mark_lost(3), Specialty::RightAdjuster);
  EXPECT_EQ(f.missing_specialty(), Specialty::RightAdjuster);
  EXPECT_FALSE(f.mark_lost(3));  // once
}

TEST(Fleet, SpawnSlotsAreClearAndApart) {
  const auto s = fleet_scenario();
  const auto slots = Fleet::spawn_slots(s, 48);
  ASSERT_EQ(slots.size(), 48u);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    EXPECT_FALSE(geom::point_in_convex(slots[i], s.obstacles[0]));
    EXPECT_GE(geom::distance_point_boundary(slots[i], s.obstacles[0]), s.robots.diameter);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((slots[i] - slots[j]).norm(), 1.5 * s.robots.diameter - 1e-9);
  }
}

TEST(Navigation, TaxiPathGoesAroundObstacles) {
  NavigationParams p;
  p.width = 1000;
  p.height = 800;
  const Polygon wall{{400, 0}, {500, 0}, {500, 600}, {400, 600}};
  Navigator nav({wall}, p);
  const Polygon far_object = geom::translate(kRect, {900, 700});
  const auto path = nav.taxi_path({300, 100}, {600, 100}, far_object);
  ASSERT_GE(path.size(), 2u);
  Vec2 prev{300, 100};
  for (const Vec2& q : path) {
    EXPECT_GE(geom::distance_segment_convex(prev, q, wall), p.robot_radius - 1e-6);
    prev = q;
  }
  EXPECT_EQ(path.back(), Vec2(600, 100));
}

namespace {
// A 1000 x 800 px workspace; kRect placed at (300, 300) in it.
NavigationParams workspace() {
  NavigationParams p;
  p.width = 1000;
  p.height = 800;
  return p;
}
const Polygon kPlacedRect = geom::translate(kRect, {300, 300});

// Every waypoint but the target on the lane `lane` px from m (round corners
// are circumscribed: their vertices stand a little out).
void expect_lane(const std::vector<Vec2>& path, const Polygon& m, double lane) {
  ASSERT_GE(path.size(), 3u);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double d = geom::distance_point_convex(path[i], m);
    EXPECT_GE(d, lane - 1e-6) << i;
    EXPECT_LE(d, lane + 1.0) << i;
  }
}
}  // namespace

TEST(Navigation, RepositionPathGoesRoundTheObjectAndVisibilityNeedsAClearLine) {
  const NavigationParams p = workspace();
  Navigator nav({}, p);
  const Polygon& m = kPlacedRect;
  const Vec2 behind{225, 300}, front{375, 300};
  EXPECT_FALSE(nav.visible(behind, {350, 300}, {1, 0}, m));
  EXPECT_TRUE(nav.visible({300, 400}, {300, 333}, {0, 1}, m));
  const auto path = nav.reposition_path(behind, front, m);
  ASSERT_GE(path.size(), 3u);
  Vec2 prev = behind;
  for (const Vec2& q : path) {
    EXPECT_GE(geom::distance_segment_convex(prev, q, m), p.robot_radius) << q.transpose();
    prev = q;
  }
  EXPECT_EQ(path.back(), front);
}

TEST(Navigation, RepositionLanesArePitchedAndNeverNearerMThanTheRobot) {
  // Lanes 14, 26, 38, 50, 62 px from M: a robot touching M (5 px out) goes
  // round in the first; one at 16 px in the second (stepping in would
  // squeeze whoever is between it and M); one in a lane stays in it; one
  // far out goes round in the outermost.
  Navigator nav({}, workspace());
  const std::vector<std::pair<double, double>> cases{{5, 14}, {16, 26}, {26, 26}, {27.5, 38}, {200, 62}};
  for (const auto& [out, lane] : cases) {
    SCOPED_TRACE(out);
    const auto path = nav.reposition_path({250 - out, 300}, {375, 300}, kPlacedRect);
    expect_lane(path, kPlacedRect, lane);
    EXPECT_NEAR(geom::distance_point_convex(path.front(), kPlacedRect), lane, 1e-6);  // straight to the lane
  }
}

TEST(Navigation, ALaneThatRunsIntoAWallBothWaysRoundStepsIn) {
  // Walls 40 px above and below M: the 38 px lane of a robot 30 px behind M
  // passes 2 px from them either way, so it goes round 26 px out instead.
  Navigator nav({{{0, 373}, {1000, 373}, {1000, 400}, {0, 400}}, {{0, 200}, {1000, 200}, {1000, 227}, {0, 227}}},
                workspace());
  expect_lane(nav.reposition_path({220, 300}, {375, 300}, kPlacedRect), kPlacedRect, 26);
}

TEST(Navigation, TheWayIsClearUnlessSomeoneStandsInItsFirstStretch) {
  const std::vector<Vec2> path{{100, 0}};
  const double look = 25, clearance = 9.5;
  auto clear = [&](std::vector<Vec2> others) { return Navigator::way_clear({0, 0}, path, others, look, clearance); };
  EXPECT_TRUE(clear({}));
  EXPECT_FALSE(clear({{20, 0}}));  // in the way
  EXPECT_FALSE(clear({{20, 9}}));  // it would rub past
  EXPECT_TRUE(clear({{20, 10}}));  // a diameter beside the way
  EXPECT_TRUE(clear({{-5, 0}}));   // behind
  EXPECT_TRUE(clear({{40, 0}}));   // beyond the first stretch
  // The stretch follows the path round its corner.
  EXPECT_FALSE(Navigator::way_clear({0, 0}, {{10, 0}, {10, 100}}, {{12, 20}}, look, clearance));
}

TEST(Metrics, RunningStatsAndBehaviourShares) {
  RunningStats s;
  EXPECT_TRUE(s.to_json()["max"].is_null());
  for (double v : {1.0, 2.0, 3.0, 4.0}) s.add(v);
  EXPECT_DOUBLE_EQ(s.max(), 4.0);
  EXPECT_DOUBLE_EQ(s.mean(), 2.5);
  EXPECT_NEAR(s.stddev(), std::sqrt(1.25), 1e-12);
  RunMetrics m;
  m.add_behavior(Behavior::Pushing);
  m.add_behavior(Behavior::Waiting);
  m.add_behavior(Behavior::Waiting);
  m.add_behavior(Behavior::Taxiing);  // not among the listed shares
  m.add_behavior(Behavior::Avoiding);
  EXPECT_NEAR(m.behavior_pct()["waiting"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(m.behavior_pct()["avoiding"].get<double>(), 25.0, 1e-9);
  EXPECT_EQ(m.behavior_pct().size(), kListedBehaviors.size());
  m.add_contact({ContactKind::RobotRobot, Behavior::Repositioning, Behavior::Waiting});
  m.add_contact({ContactKind::RobotRobot, Behavior::Waiting, Behavior::Avoiding});
  m.add_contact({ContactKind::RobotRobot, Behavior::Waiting, Behavior::Pushing});
  m.add_contact({ContactKind::RobotObject, Behavior::Pushing, Behavior::Waiting});
  m.add_contact({ContactKind::RobotObject, Behavior::Repositioning, Behavior::Waiting});
  m.add_contact({ContactKind::RobotObject, Behavior::Avoiding, Behavior::Waiting});
  EXPECT_EQ(m.reposition_robot_robot(), 2u);
  EXPECT_EQ(m.reposition_robot_object(), 2u);
}

TEST(Metrics, TraceRowsAreFixedFormat) {
  TraceRow r;
  r.step = 12;
  r.task_index = 3;
  r.task_type = TaskType::Push;
  r.subtask = SubTask::DriftedLeft;
  r.x = 1.0 / 3.0;
  r.y = 2;
  r.theta = geom::kPi / 2;
  r.deviation = 0.25;
  EXPECT_EQ(format_trace_row(r), "12,3,push,drifted_left,0.3333,2.0000,90.0000,0.2500\n");
}

TEST(Report, PathPictureDrawsWorkspaceObstaclesPosesAndTrace) {
  scenario::Scenario s;
  s.name = "pic";
  s.workspace = {400, 300};
  s.obstacles = {{{100, 0}, {120, 0}, {120, 100}, {100, 100}}, {{200, 200}, {220, 200}, {220, 300}}};
  s.object.vertices = kRect;
  s.start = {60, 60, 0};
  s.goal = {300, 60, 0};
  std::vector<TraceSample> trace;
  for (std::uint32_t k = 0; k < 100; ++k) trace.push_back({k, {60.0 + k, 60, 0}, 0.1 * (k % 7), k > 80});
  const std::string svg = path_svg(s, {s.start, s.goal}, trace, 10);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  std::size_t polygons = 0;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) ++polygons;
  EXPECT_EQ(polygons, 2u + 10u);  // obstacles + M every 10 of 100 steps
  // y is flipped: the start (y = 60) sits 60 px above the bottom edge (300 + margin 10).
  EXPECT_NE(svg.find("cx=\"70.0\" cy=\"250.0\""), std::string::npos);
  const std::string dev = deviation_svg(trace, 120);
  EXPECT_NE(dev.find("#ff7f0e"), std::string::npos);  // the rotate run
  EXPECT_NE(dev.find("#1f77b4"), std::string::npos);
}

TEST(Report, MarkdownCarriesTheSummaryTables) {
  const nlohmann::json s = nlohmann::json::parse(R"({
    "scenario": "corridor", "robots": 3, "seed": 1, "completed": true, "failure": null,
    "time_steps": 4945, "taxi_steps": 160, "wall_seconds": 2.5, "steps_per_second": 1978.0,
    "object_diameter": 120.0,
    "plan": {"planner": "grid", "segments": 4, "rotations": 0, "length": 1440.0, "cost": 144.0, "planning_ms": 7.5},
    "deviation": {"push": {"max": 2.4, "mean": 0.3, "std": 0.2}, "rotate": {"max": null, "mean": null, "std": null}},
    "final_error": {"position": 0.6, "angle_deg": 0.1},
    "behavior_pct": {"pushing": 10.0, "rotating": 0.0, "realignment": 40.0, "reorientation": 5.0, "repositioning": 15.0, "waiting": 30.0},
    "collisions_reposition": {"robot_robot": 1, "robot_object": 14},
    "traffic": {"payload_bytes": {"robot_controller": 100, "robot_physics": 50, "total": 200}, "rtps_bytes": null}})");
  const std::string md = report_markdown(s);
  EXPECT_NE(md.find("| grid | 4 | 0 | 1440.0 | 144.0 | 7.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| push | 2.40 | 0.30 | 0.20 | 2.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| rotate | – | – | – | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 14 |"), std::string::npos) << md;
}

TEST(ThesisTrafficModel, PushingCallCostsThreeBytesOutTwoBack) {
  // Table 14's reading: a pushing robot asks for its target point (request
  // 1 + its position 2) and gets one point (2).
  Query q;
  q.queries = query::kTargets;
  q.targets = {PointType::PushBalance};
  Answer a;
  a.points = {{PointType::PushBalance, Vec2{1, 2}}};
  const ModelSplit s = thesis_model_bytes(q, a);
  EXPECT_EQ(s.behavior.send, 3u);
  EXPECT_EQ(s.behavior.receive, 2u);
  EXPECT_EQ(s.arbitration.send, 0u);
  // The task query is the arbitration row: 1 out, the task type back, and
  // the target angle for a rotation.
  q.queries = query::kTask | query::kVisibility | query::kRepositionPath;
  a.task_type = TaskType::Rotate;
  a.path = {Vec2{0, 0}, Vec2{1, 1}, Vec2{2, 2}};
  const ModelSplit r = thesis_model_bytes(q, a);
  EXPECT_EQ(r.arbitration.send, 1u);
  EXPECT_EQ(r.arbitration.receive, 2u);
  EXPECT_EQ(r.behavior.send, 2u + 1u + 1u);     // position, two requests
  EXPECT_EQ(r.behavior.receive, 1u + 3u * 2u);  // visibility, three path points
}

TEST(ThesisTrafficModel, BooksToTheWinningBehaviourAndAveragesOverRobots) {
  ThesisTrafficModel m;
  Query q;
  q.queries = query::kTask | query::kTargets;
  q.targets = {PointType::PushBalance};
  Answer a;
  a.task_type = TaskType::Push;
  a.points = {{PointType::PushBalance, Vec2{1, 2}}};
  m.add(1, thesis_model_bytes(q, a));
  m.add(2, thesis_model_bytes(q, a));
  m.commit(1, Behavior::Pushing);
  m.commit(2, Behavior::Waiting);
  m.commit(2, Behavior::Pushing);  // nothing pending any more: books nothing
  const auto j = m.to_json(2, 10);
  EXPECT_DOUBLE_EQ(j["per_behavior"]["pushing"]["send"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["per_behavior"]["waiting"]["receive"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["per_behavior"]["behavior_arbitration"]["send"].get<double>(), 1.0);
  // Per robot: (3 + 2) * 2 robots + arbitration (1 + 1) * 2, / 2 robots, / 10 steps.
  EXPECT_DOUBLE_EQ(j["bytes_per_step_per_robot"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(j["bytes_per_step_all"].get<double>(), 1.4);
}

// ---- the stabilizer on the four thesis shapes (experiments 1-4) -------------
//
// Every point by hand: the exact numbers for the rectangle and the diamond,
// closed forms for the regular 12-gon, and for the uneven pentagon the
// construction written out with independent line geometry (feet of
// perpendiculars, ray-line intersections), not the stabilizer's code.

namespace {

// Foot of the perpendicular from C (the origin) on the line through a, b.
Vec2 foot_on(const Vec2& a, const Vec2& b) {
  const Vec2 t = (b - a).normalized();
  return a - t * a.dot(t);
}
Vec2 rest_of(const Vec2& p) { return p * ((p.norm() + 25.0) / p.norm()); }
// Where the ray from C at angle `deg` meets the line through a, b.
Vec2 ray_meets(double deg, const Vec2& a, const Vec2& b) {
  const Vec2 d{std::cos(geom::deg_to_rad(deg)), std::sin(geom::deg_to_rad(deg))};
  const Vec2 e = b - a;
  const double r = geom::cross(a, e) / geom::cross(d, e);
  return d * r;
}

}  // namespace

TEST(Stabilizer, Exp1RectangleEveryPointByHand) {
  // 96 x 72, smallest enclosing circle 120. Axis +x, robot diameter 10.
  const Polygon rect{{-48, -36}, {48, -36}, {48, 36}, {-48, 36}};
  Stabilizer st(rect, params());
  st.update({0, 0, 0}, {1, 0});
  expect_point(st.point(PointType::PushBalance), -48, 0, "p_u");
  expect_point(st.point(PointType::PushRest), -73, 0, "p_r: 2.5 diameters out");
  expect_point(st.point(PointType::LeftBalance), 0, 36, "l_a");
  expect_point(st.point(PointType::LeftRest), 0, 61, "l_ar");
  expect_point(st.point(PointType::RightBalance), 0, -36, "r_a");
  expect_point(st.point(PointType::RightRest), 0, -61, "r_ar");
  // The left (top) edge's ends inset by a robot radius; the one ahead of C
  // turns M clockwise.
  expect_point(st.point(PointType::LeftOrientL), 43, 36, "l_o");
  expect_point(st.point(PointType::LeftOrientR), -43, 36, "r_o");
  // 60% of the 48 px from the foot to the corner (28.8) beats the ±20° ray's
  // 36·tan 20° = 13.1 and stays a diameter from the corner.
  expect_point(st.point(PointType::LeftRotCcw), -28.8, 36, "l_r");
  expect_point(st.point(PointType::LeftRotCw), 28.8, 36, "l_l");
  expect_point(st.point(PointType::RightRotCcw), 28.8, -36, "r_r");
  expect_point(st.point(PointType::RightRotCw), -28.8, -36, "r_l");
}

TEST(Stabilizer, Exp2DiamondEveryPointByHand) {
  // Corners on the axes at 50 px: every ray meets a corner, and Figure 19
  // gives it to the next edge in vertex order; balance points are the
  // edges' midpoints (the feet from C), 35.36 px out.
  const Polygon diamond{{0, -50}, {50, 0}, {0, 50}, {-50, 0}};
  Stabilizer st(diamond, params());
  st.update({0, 0, 0}, {1, 0});
  const double out = (35.355339 + 25.0) / 35.355339 * 25.0;  // rest: 25 px beyond the midpoint
  expect_point(st.point(PointType::PushBalance), -25, -25, "p_u");
  expect_point(st.point(PointType::PushRest), -out, -out, "p_r");
  expect_point(st.point(PointType::LeftBalance), -25, 25, "l_a");
  expect_point(st.point(PointType::LeftRest), -out, out, "l_ar");
  expect_point(st.point(PointType::RightBalance), 25, -25, "r_a");
  expect_point(st.point(PointType::RightRest), out, -out, "r_ar");
  // Left edge (0,50) -> (-50,0), ends inset 5 px along it.
  const double i = 5.0 / std::sqrt(2.0);
  expect_point(st.point(PointType::LeftOrientL), -i, 50 - i, "l_o");
  expect_point(st.point(PointType::LeftOrientR), -50 + i, i, "r_o");
  // ±γ cannot keep both rays on the edges (one side always meets the next
  // edge), so γ halves four times; the rotation points then lie 60% of the
  // 35.36 px from the midpoint (21.21) towards one corner, or at most a
  // diameter short of it (25.36 px) where the shrunk ray lands beyond.
  EXPECT_NEAR(st.gamma_used(), geom::deg_to_rad(20) / 16, 1e-12);
  const double far = 25.355339 / std::sqrt(2.0), near = 21.213203 / std::sqrt(2.0);
  expect_point(st.point(PointType::LeftRotCcw), -25 - far, 25 - far, "l_r");
  expect_point(st.point(PointType::LeftRotCw), -25 + near, 25 + near, "l_l");
  expect_point(st.point(PointType::RightRotCcw), 25 + far, -25 + far, "r_r");
  expect_point(st.point(PointType::RightRotCw), 25 - near, -25 - near, "r_l");
}

TEST(Stabilizer, Exp4TwelveGonEveryPointByHand) {
  // Regular 12-gon, circumradius 42.5, vertices at 10° + k·30°: the axes meet
  // edges 5° past their midpoints, 7.4 px from a corner (more than the
  // quarter-edge margin of 5.5 px), so the feet are the midpoints at 85°,
  // 175°, 265°, at the apothem 42.5·cos 15°.
  Polygon gon;
  for (int k = 0; k < 12; ++k) {
    const double a = geom::deg_to_rad(10.0 + 30.0 * k);
    gon.push_back({42.5 * std::cos(a), 42.5 * std::sin(a)});
  }
  Stabilizer st(gon, params());
  st.update({0, 0, 0}, {1, 0});
  const double ap = 42.5 * std::cos(geom::deg_to_rad(15));
  auto polar = [](double r, double deg) {
    return Vec2{r * std::cos(geom::deg_to_rad(deg)), r * std::sin(geom::deg_to_rad(deg))};
  };
  auto expect = [&](PointType t, const Vec2& p, const char* what) { expect_point(st.point(t), p.x(), p.y(), what); };
  expect(PointType::PushBalance, polar(ap, 175), "p_u");
  expect(PointType::PushRest, polar(ap + 25, 175), "p_r");
  expect(PointType::LeftBalance, polar(ap, 85), "l_a");
  expect(PointType::LeftRest, polar(ap + 25, 85), "l_ar");
  expect(PointType::RightBalance, polar(ap, 265), "r_a");
  expect(PointType::RightRest, polar(ap + 25, 265), "r_ar");
  // The left edge runs from the 70° to the 100° vertex (along 175°); its ends
  // inset 5 px; the 70° end is ahead of C.
  expect(PointType::LeftOrientL, polar(42.5, 70) + polar(5, 175), "l_o");
  expect(PointType::LeftOrientR, polar(42.5, 100) - polar(5, 175), "r_o");
  // Rotation points: the half-edge h = 42.5·sin 15° (11.0 px) leaves room
  // for h minus the quarter-edge margin, h / 2, whatever the ray says.
  const double h2 = 0.5 * 42.5 * std::sin(geom::deg_to_rad(15));
  expect(PointType::LeftRotCcw, polar(ap, 85) + polar(h2, 175), "l_r");
  expect(PointType::LeftRotCw, polar(ap, 85) - polar(h2, 175), "l_l");
  expect(PointType::RightRotCcw, polar(ap, 265) + polar(h2, 355), "r_r");
  expect(PointType::RightRotCw, polar(ap, 265) - polar(h2, 355), "r_l");
}

TEST(Stabilizer, Exp3UnevenPentagonEveryPointByConstruction) {
  // No right angle: the lines from C to the balance points are not
  // perpendicular to the axis. L2 meets edge 4, L3 edge 3, L4 edge 0, each
  // far from a corner (checked below), so each balance point is the foot on
  // that edge and each rest point 25 px beyond it on the ray from C.
  const Polygon p{{-58.38, -23.23}, {34.74, -39.55}, {56.82, 10.37}, {20.34, 39.17}, {-42.06, 29.57}};
  Stabilizer st(p, params());
  st.update({0, 0, 0}, {1, 0});
  auto expect = [&](PointType t, const Vec2& q, const char* what) { expect_point(st.point(t), q.x(), q.y(), what); };
  ASSERT_GT((ray_meets(180, p[4], p[0]) - p[0]).norm(), 10.0);
  ASSERT_GT((ray_meets(90, p[3], p[4]) - p[4]).norm(), 10.0);
  ASSERT_GT((ray_meets(270, p[0], p[1]) - p[1]).norm(), 10.0);
  const Vec2 pu = foot_on(p[4], p[0]), la = foot_on(p[3], p[4]), ra = foot_on(p[0], p[1]);
  expect(PointType::PushBalance, pu, "p_u");
  expect(PointType::PushRest, rest_of(pu), "p_r");
  expect(PointType::LeftBalance, la, "l_a");
  expect(PointType::LeftRest, rest_of(la), "l_ar");
  expect(PointType::RightBalance, ra, "r_a");
  expect(PointType::RightRest, rest_of(ra), "r_ar");
  // Left edge p3 -> p4 inset 5 px at both ends; p3 is ahead of C.
  const Vec2 t3 = (p[4] - p[3]).normalized();
  expect(PointType::LeftOrientL, p[3] + t3 * 5.0, "l_o");
  expect(PointType::LeftOrientR, p[4] - t3 * 5.0, "r_o");
  // Rotation points: from the foot along the edge, towards the end that
  // turns M the named way, by max(60% of the way to that corner, where the
  // ±20° ray meets the edge), at most a diameter short of the corner.
  auto rot = [&](const Vec2& a, const Vec2& b, double ray_deg, double sign) {
    const Vec2 t = (b - a).normalized();
    const Vec2 f = foot_on(a, b);
    const double foot = (f - a).dot(t), len = (b - a).norm();
    const double reach = sign > 0 ? len - foot : foot;
    const double hit = std::abs((ray_meets(ray_deg, a, b) - a).dot(t) - foot);
    const double s = std::min(std::max(0.6 * reach, hit), reach - 10.0);
    return a + t * (foot + sign * s);
  };
  EXPECT_NEAR(st.gamma_used(), geom::deg_to_rad(20), 1e-12);  // ±20° stays on both edges
  expect(PointType::LeftRotCcw, rot(p[3], p[4], 110, +1), "l_r");
  expect(PointType::LeftRotCw, rot(p[3], p[4], 70, -1), "l_l");
  expect(PointType::RightRotCcw, rot(p[0], p[1], 290, +1), "r_r");
  expect(PointType::RightRotCw, rot(p[0], p[1], 250, -1), "r_l");
  // And the names hold: pushing along the inward normal at each rotation
  // point turns M the way it says.
  auto torque = [&](PointType t) { return geom::cross(st.body_point(t), -st.world_normal(t)); };
  EXPECT_GT(torque(PointType::LeftRotCcw), 0);
  EXPECT_LT(torque(PointType::LeftRotCw), 0);
  EXPECT_GT(torque(PointType::RightRotCcw), 0);
  EXPECT_LT(torque(PointType::RightRotCw), 0);
}

// ---- formation slots ----------------------------------------------------------

TEST(Formation, RanksFollowIdsAndATeamOfOneGetsThePoint) {
  EXPECT_EQ(team_slot(7, {9, 7, 3}).rank, 1);
  EXPECT_EQ(team_slot(7, {9, 7, 3}).size, 3);
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  const Vec2 p = formation_point(st, PointType::PushBalance, team_slot(1, {1}), 10.0);
  expect_point(p, -50, 0, "alone at p_u");
}

TEST(Formation, BalanceColumnsSitOnTheEdgeSymmetricAboutThePoint) {
  // 4 pushers on the 66 px back edge x = -50: columns 11 px apart centred on
  // p_u (y = 0): y = ±5.5, ±16.5, so their pushes still act through C.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  std::vector<double> ys;
  for (int r = 0; r < 4; ++r) {
    const Vec2 p = formation_point(st, PointType::PushBalance, {r, 4}, 10.0);
    EXPECT_NEAR(p.x(), -50, 1e-9);
    ys.push_back(p.y());
  }
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], -16.5, 1e-9);
  EXPECT_NEAR(ys[1], -5.5, 1e-9);
  EXPECT_NEAR(ys[2], 5.5, 1e-9);
  EXPECT_NEAR(ys[3], 16.5, 1e-9);
}

TEST(Formation, RotationColumnsStayOnTheirSideOfTheFoot) {
  // Left adjusters turning M counter-clockwise push the top edge left of
  // x = 0 (the foot): every slot must have x < 0, or its push would turn M
  // back.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  // The stretch from 6 px left of the foot to 6 px short of the corner
  // (38 px) holds four columns 11 px apart; the other two members stand by
  // at their rest slots, 25 px out.
  for (int r = 0; r < 6; ++r) {
    const Vec2 p = formation_point(st, PointType::LeftRotCcw, {r, 6}, 10.0);
    if (r < 4) {
      EXPECT_FALSE(formation_standby(st, PointType::LeftRotCcw, {r, 6}, 10.0));
      EXPECT_NEAR(p.y(), 33, 1e-9);
      EXPECT_LT(p.x(), -5.0) << r;
      EXPECT_GT(p.x(), -50.0 + 5.0) << r;  // and off the corner
    } else {
      EXPECT_TRUE(formation_standby(st, PointType::LeftRotCcw, {r, 6}, 10.0));
      expect_point(p, formation_point(st, PointType::LeftRest, {r, 6}, 10.0).x(), 58, "standing by");
    }
  }
}

TEST(Formation, RestRowsSkipBlockedPlaces) {
  // Three pushers rest in a row 25 px behind p_u, 16 px apart; with the
  // row's middle place blocked the third takes the next free one.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  std::vector<Vec2> row;
  for (int r = 0; r < 3; ++r) row.push_back(formation_point(st, PointType::PushRest, {r, 3}, 10.0));
  expect_point(row[0], -75, 0, "middle");
  EXPECT_NEAR(std::abs(row[1].y()), 16, 1e-9);
  EXPECT_NEAR(row[1].y(), -row[2].y(), 1e-9);
  auto not_middle = [](const Vec2&, const Vec2& p) { return p.norm() > 75.5 || std::abs(p.y()) > 1.0; };
  const Vec2 first = formation_point(st, PointType::PushRest, {0, 3}, 10.0, not_middle);
  EXPECT_GT((first - Vec2{-75, 0}).norm(), 1.0);
  // Nothing reachable: the point itself, never a place behind a wall.
  auto nowhere = [](const Vec2&, const Vec2&) { return false; };
  expect_point(formation_point(st, PointType::PushRest, {2, 3}, 10.0, nowhere), -75, 0, "fallback");
}

TEST(PathMonitor, TeamsGoRoundMOneByOneOutermostFirst) {
  // Three pushers 5, 30 and 60 px behind M and a left adjuster: each team
  // sets off one member every reposition_interval_steps, outermost first
  // (the inner ones would otherwise be squeezed into M by those passing).
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  const std::vector<RobotView> robots{{1, Specialty::Pusher, {-55, 0}, false},
                                      {2, Specialty::Pusher, {-80, 0}, false},
                                      {3, Specialty::Pusher, {-110, 0}, false},
                                      {4, Specialty::LeftAdjuster, {0, 40}, false}};
  m.update(10, {0, 0, 0}, {0, 0}, robots);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  const int every = monitor_params().reposition_interval_steps;
  EXPECT_EQ(m.steps_since_turn(3, 10), 0);
  EXPECT_EQ(m.steps_since_turn(2, 10), -every);
  EXPECT_EQ(m.steps_since_turn(1, 10), -2 * every);
  EXPECT_EQ(m.steps_since_turn(4, 10), 0);                         // first of its own team
  EXPECT_EQ(m.steps_since_turn(99, 10), PathMonitor::kLongSince);  // not in this reposition
  EXPECT_FALSE(m.reposition_released(1, 10 + 2 * every - 1));
  EXPECT_TRUE(m.reposition_released(1, 10 + 2 * every));
}

TEST(Formation, WalledInRestRowsWidenAlongTheEdge) {
  // A wall 45 px behind the back edge (x = -50) leaves two rows of four
  // (x = -75, -91; y = ±8, ±24); the ninth and tenth pushers rest in the
  // columns next to the rows (y = ±40), each place its own.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  auto before_wall = [](const Vec2&, const Vec2& c) { return c.x() > -95; };
  std::vector<Vec2> slots;
  for (int r = 0; r < 10; ++r) {
    slots.push_back(formation_point(st, PointType::PushRest, {r, 10}, 10.0, before_wall));
    EXPECT_GT(slots.back().x(), -95) << r;
  }
  for (int r = 8; r < 10; ++r) {
    EXPECT_NEAR(slots[r].x(), -75, 1e-9) << r;
    EXPECT_NEAR(std::abs(slots[r].y()), 40, 1e-9) << r;
  }
  for (std::size_t i = 0; i < slots.size(); ++i) {
    for (std::size_t j = i + 1; j < slots.size(); ++j) EXPECT_GE((slots[i] - slots[j]).norm(), 16 - 1e-9);
  }
}

TEST(PathMonitor, ACoupleWaitsForBothSidesButNotForEver) {
  // A rotation: the left adjuster at its point, the right one far away (a
  // jam, a wall). The left one waits (speed 0) until the right one arrives,
  // or until the manning timeout (counted from the rotation's start at
  // step 2: the reposition there has no robot to wait for), then turns.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}}), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));  // reposition done
  m.update(2, {100, 0, 0}, {0, 0}, {});                       // push done, and the reposition with nobody to wait for
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  const Vec2 left_point = m.stabilizer().point(PointType::LeftRotCcw);
  const std::vector<RobotView> robots{{2, Specialty::LeftAdjuster, left_point, false},
                                      {3, Specialty::RightAdjuster, {500, 500}, false}};
  const RobotView left{2, Specialty::LeftAdjuster, left_point, false};
  m.update(4, {100, 0, 0}, {0, 0}, robots);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::LeftAdjuster, left), 0.0);
  m.update(2 + PathMonitor::kMannedTimeoutSteps - 1, {100, 0, 0}, {0, 0}, robots);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::LeftAdjuster, left), 0.0);
  m.update(2 + PathMonitor::kMannedTimeoutSteps, {100, 0, 0}, {0, 0}, robots);
  EXPECT_GT(m.speed_scale(Specialty::LeftAdjuster, left), 0.0);
}

TEST(PathMonitor, APathEndingInARotationIsRecentredOnTheGoal) {
  // The couple left C 2 px off the goal: a reposition and a push from where
  // C is to the goal follow, at the goal heading, and the run ends only
  // once that push is done. Within the final tolerance nothing is added.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}};
  for (const double off : {2.0, 0.5}) {
    SCOPED_TRACE(off);
    PathMonitor m(build_tasks(path), kRect, params(), monitor_params());
    m.update(0, {0, 0, 0}, {0, 0}, {});
    m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, {100, 0, 0}, {0, 0}, {});
    ASSERT_EQ(m.task().type, TaskType::Rotate);
    ASSERT_EQ(m.task_count(), 4u);
    const std::vector<RobotView> far{{1, Specialty::Pusher, {-500, 0}, false}};
    m.update(3, {100, off, 0.5}, {5, 0}, far);  // still moving: settling, not finished
    if (off < monitor_params().final_tolerance) {
      EXPECT_TRUE(m.settling());
      EXPECT_EQ(m.task_count(), 4u);
      continue;
    }
    ASSERT_EQ(m.task_count(), 6u);
    ASSERT_EQ(m.task().type, TaskType::Reposition);
    EXPECT_EQ(m.frame_task().type, TaskType::Push);
    EXPECT_NEAR(m.frame_task().axis.y(), -1.0, 1e-12);
    EXPECT_NEAR(m.frame_task().theta, 0.5, 1e-12);
    m.update(4, {100, off, 0.5}, {0, 0}, robots_at(m.stabilizer()));
    ASSERT_EQ(m.task().type, TaskType::Push);
    EXPECT_NEAR(m.deviation(), 0.0, 1e-9);
    m.update(5, {100, 0.1, 0.5}, {5, 0}, {});
    EXPECT_TRUE(m.settling());
    // Once only: a second rotation's drift is not chased for ever.
    EXPECT_EQ(m.task_count(), 6u);
  }
}

TEST(PathMonitor, AStalledReorientationLetsGoForAWhile) {
  // Turned 0.4° (inside the 0.5° threshold, outside the 0.15° release) or
  // 2°, and not gaining: the couple holds for kOrientStallSteps, then lets
  // go, and no reorientation starts for kOrientRestSteps (the push goes on),
  // after which a heading still beyond the threshold starts one afresh.
  for (const double deg : {0.4, 2.0}) {
    SCOPED_TRACE(deg);
    PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), kRect, params(), monitor_params());
    m.update(0, {0, 0, 0}, {0, 0}, {});
    m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, {50, 0, geom::deg_to_rad(0.6)}, {0, 0}, {});
    ASSERT_EQ(m.subtask(), SubTask::TurnedCcw);
    m.update(3, {50, 0, geom::deg_to_rad(deg)}, {0, 0}, {});
    // Nobody mans the couple here: it begins at the manning timeout, and
    // only from then on can it stall.
    const std::uint32_t stall = 2 + PathMonitor::kMannedTimeoutSteps + PathMonitor::kOrientStallSteps;
    for (std::uint32_t k = 4; k < stall; ++k) m.update(k, {50, 0, geom::deg_to_rad(deg)}, {0, 0}, {});
    EXPECT_EQ(m.subtask(), SubTask::TurnedCcw);
    m.update(stall, {50, 0, geom::deg_to_rad(deg)}, {0, 0}, {});
    EXPECT_EQ(m.subtask(), SubTask::None);
    m.update(stall + PathMonitor::kOrientRestSteps - 1, {60, 0, geom::deg_to_rad(deg)}, {0, 0}, {});
    EXPECT_EQ(m.subtask(), SubTask::None);
    m.update(stall + PathMonitor::kOrientRestSteps, {60, 0, geom::deg_to_rad(deg)}, {0, 0}, {});
    EXPECT_EQ(m.subtask(), deg < 0.5 ? SubTask::None : SubTask::TurnedCcw);
  }
}

TEST(PathMonitor, AReorientationWithinItsThresholdGivesWayToADrift) {
  PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {50, 0, geom::deg_to_rad(-0.6)}, {0, 0}, {});
  ASSERT_EQ(m.subtask(), SubTask::TurnedCw);
  m.update(3, {50, 0.4, geom::deg_to_rad(-0.45)}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::TurnedCw);  // inside the threshold, no drift: the hysteresis holds
  m.update(4, {50, 0.7, geom::deg_to_rad(-0.45)}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::DriftedLeft);
  m.update(5, {50, 0.7, geom::deg_to_rad(-0.6)}, {0, 0}, {});
  EXPECT_EQ(m.subtask(), SubTask::TurnedCw);  // beyond the threshold the heading comes first again
}

TEST(PathMonitor, ALastPushThatOverranTheGoalIsPushedBack) {
  // A reorientation's couple crept M 3 px past the goal: the push counts as
  // done, and a push back from there (with its reposition) follows.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  const std::vector<RobotView> far{{1, Specialty::Pusher, {-500, 0}, false}};
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  ASSERT_EQ(m.task().type, TaskType::Push);
  m.update(2, {103, 0.2, 0}, {5, 0}, far);
  ASSERT_EQ(m.task_count(), 4u);
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  EXPECT_NEAR(m.frame_task().axis.x(), -1.0, 0.01);
  EXPECT_FALSE(m.settling());
}
