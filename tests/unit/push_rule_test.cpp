// The planner's push rule and the robots' reach (issue 12).
#include "rigorpush/common/push_rule.hpp"
#include "rigorpush/common/reachability.hpp"
#include "rigorpush/common/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

using rp::PushRule;
using rp::geom::Polygon;
using rp::geom::Vec2;

namespace {

constexpr double kDeg = rp::geom::kPi / 180.0;

Polygon rect(double w, double h) { return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}; }

PushRule rule(Polygon m) { return PushRule{std::move(m), 10.0, std::atan(0.2)}; }

}  // namespace

TEST(PushRule, ASquarePushIsNotOblique) {
  const PushRule r = rule(rect(200, 40));
  EXPECT_NEAR(r.obliquity(0.0, {1, 0}), 0.0, 1e-9);
  EXPECT_NEAR(r.obliquity(0.0, {0, 1}), 0.0, 1e-9);
  EXPECT_NEAR(r.obliquity(90 * kDeg, {0, -1}), 0.0, 1e-9);
  EXPECT_TRUE(r.allows(180 * kDeg, {-1, 0}));
}

TEST(PushRule, TheLongBarTurnedTo150DegreesCannotBePushedAlongTheGrid) {
  // The issue's stall: the bar at 150° pushed north or east meets its edges
  // 30° and 60° off their normals.
  const PushRule r = rule(rect(200, 40));
  for (const Vec2& d : {Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1}}) {
    EXPECT_FALSE(r.allows(150 * kDeg, d)) << d.transpose();
  }
  EXPECT_NEAR(r.obliquity(150 * kDeg, {0, 1}), 30 * kDeg, 1e-9);
}

TEST(PushRule, WithinTheFrictionConeIsAllowedBeyondItNot) {
  const PushRule r = rule(rect(111, 85));
  EXPECT_TRUE(r.allows(10 * kDeg, {1, 0}));   // 10° < atan(0.2) = 11.3°
  EXPECT_FALSE(r.allows(20 * kDeg, {1, 0}));  // 20°
  EXPECT_FALSE(r.allows(230 * kDeg, {0, 1}));  // the issue's 40° case
}

TEST(PushRule, APushOnACornerIsRefused) {
  // A diamond pushed at a vertex: the pusher could slide onto either edge.
  const PushRule r = rule({{0, -50}, {50, 0}, {0, 50}, {-50, 0}});
  EXPECT_FALSE(r.allows(0.0, {1, 0}));
  EXPECT_TRUE(r.allows(45 * kDeg, {1, 0}));
}

TEST(PushRule, AnEdgeWhoseFootFromCIsOffItIsRefused) {
  // An obtuse triangle: the ray from C meets the short edge, but the foot of
  // the perpendicular from C on it lies outside it, so a push there turns M.
  const Polygon tri{{-60, -10}, {60, -10}, {-50, 20}};
  const Vec2 c = rp::geom::centroid(tri);
  Polygon m;
  for (const Vec2& v : tri) m.push_back(v - c);
  const PushRule r = rule(m);
  // Pushing straight up meets the long bottom edge squarely.
  EXPECT_TRUE(r.allows(0.0, {0, 1}));
  // The slanted long edge's normal: its foot from C lies inside, allowed.
  bool some_refused = false;
  for (int deg = 0; deg < 360; deg += 10) some_refused = some_refused || !r.allows(deg * kDeg, {0, 1});
  EXPECT_TRUE(some_refused);
}

TEST(PushRule, ASmallObjectWithEdgesShorterThanARobotCanStillBePushed) {
  const PushRule r = rule(rect(10, 10));
  EXPECT_TRUE(r.allows(0.0, {1, 0}));
}

TEST(Reachability, AnEntranceWalledInByFourObstaclesCannotReachM) {
  rp::scenario::ReachQuery q;
  q.width = 1000;
  q.height = 800;
  q.obstacles = {{{10, 60}, {100, 60}, {100, 80}, {10, 80}},
                 {{80, 0}, {100, 0}, {100, 60}, {80, 60}},
                 {{0, 0}, {10, 0}, {10, 80}, {0, 80}},
                 {{10, 0}, {80, 0}, {80, 5}, {10, 5}}};
  q.object = rp::geom::transform(rect(96, 72), rp::geom::Pose{400, 400, 0});
  q.entrance = {40, 30};
  EXPECT_FALSE(rp::scenario::robots_reach_object(q));
  q.obstacles.pop_back();  // the floor strip gone: still walled in by the workspace edge below
  q.obstacles.erase(q.obstacles.begin());  // the lid gone: open
  EXPECT_TRUE(rp::scenario::robots_reach_object(q));
}

TEST(Reachability, AGapNarrowerThanARobotClosesTheWay) {
  rp::scenario::ReachQuery q;
  q.width = 1000;
  q.height = 800;
  // A wall across the workspace with an 8 px gap: a 10 px robot cannot pass.
  q.obstacles = {{{500, 0}, {520, 0}, {520, 396}, {500, 396}}, {{500, 404}, {520, 404}, {520, 800}, {500, 800}}};
  q.object = rp::geom::transform(rect(96, 72), rp::geom::Pose{800, 400, 0});
  q.entrance = {30, 30};
  EXPECT_FALSE(rp::scenario::robots_reach_object(q));
  q.obstacles[1] = {{500, 420}, {520, 420}, {520, 800}, {500, 800}};  // 24 px: passes
  EXPECT_TRUE(rp::scenario::robots_reach_object(q));
}

TEST(Reachability, TheLoaderRefusesAWalledInEntranceInOneLine) {
  const std::string yaml = R"(name: walled
workspace: {width: 1000, height: 800}
obstacles:
  - [[10, 60], [100, 60], [100, 80], [10, 80]]
  - [[80, 0], [100, 0], [100, 60], [80, 60]]
  - [[0, 0], [10, 0], [10, 80], [0, 80]]
  - [[10, 0], [80, 0], [80, 5], [10, 5]]
object: {vertices: [[-48, -36], [48, -36], [48, 36], [-48, 36]]}
start: {x: 400, y: 400, theta: 0}
goal: {x: 800, y: 400, theta: 0}
robots: {count: 3, diameter: 10, entrance: {x: 40, y: 30}}
planner: {grid_spacing: 10, angle_step: 10}
)";
  try {
    rp::scenario::parse_scenario(yaml, "walled.yaml");
    FAIL() << "accepted";
  } catch (const rp::scenario::ScenarioError& e) {
    EXPECT_EQ(e.field(), "robots.entrance");
    EXPECT_NE(std::string(e.what()).find("walled.yaml: robots.entrance: no way for a 10-px robot"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(PushRule, AnAdjusterThatCannotSlideMSidewaysRefusesThePush) {
  // exp3's uneven pentagon at 70° pushed east: the pusher's edge is within
  // the friction cone, but the right adjuster's edge (the stabilizer's
  // Figure 19 choice) is 59° off the lateral: 10 N · cos 59° = 5.1 N
  // against 0.3 · 2 kg · 9.81 = 5.9 N of floor friction.
  const Polygon pentagon{{-58.38, -23.23}, {34.74, -39.55}, {56.82, 10.37}, {20.34, 39.17}, {-42.06, 29.57}};
  PushRule r = rule(pentagon);
  r.adjuster_min_cos = 0.3 * 2.0 * 9.81 / 10.0;
  EXPECT_LE(r.obliquity(70 * kDeg, {1, 0}), std::atan(0.2) + 1e-9);
  EXPECT_NEAR(r.adjuster_cos(70 * kDeg, {1, 0}, -1), std::cos(59.0 * kDeg), 0.02);
  EXPECT_FALSE(r.allows(70 * kDeg, {10, 0}));
  r.adjuster_min_cos = 0.0;
  EXPECT_TRUE(r.allows(70 * kDeg, {10, 0}));
  // A rectangle's adjusters push square.
  PushRule box = rule(rect(96, 72));
  box.adjuster_min_cos = 0.9;
  EXPECT_NEAR(box.adjuster_cos(0.0, {1, 0}, 1), 1.0, 1e-9);
  EXPECT_TRUE(box.allows(0.0, {10, 0}));
}

TEST(PushRule, TheScenarioDerivesTheAdjusterBoundFromFriction) {
  rp::scenario::Scenario s;
  s.object.vertices = rect(96, 72);
  EXPECT_NEAR(s.push_rule().adjuster_min_cos, 0.3 * 2.0 * 9.81 / 10.0, 1e-12);
  s.object.mass = 15.0;  // no single robot slides it: the team decides, not the rule
  EXPECT_EQ(s.push_rule().adjuster_min_cos, 0.0);
  s.object.mass = 2.0;
  s.planner.push_obliquity = rp::geom::kPi;  // the rule turned off
  EXPECT_EQ(s.push_rule().adjuster_min_cos, 0.0);
}

TEST(PushRule, JudgesTheEdgeTheStabilizerGivesThePusher) {
  // The obtuse triangle's short side: the foot from C lies 7.5 px from its
  // end vertex, within a robot diameter, so the stabilizer (Figure 19) puts
  // the pusher on the next edge, 73° off a push along the short side's
  // normal. That push is not square, though its ray leaves through the
  // short side at its foot.
  PushRule rule;
  rule.shape = {{-30.53, -17.33}, {77.21, -17.33}, {-46.69, 34.67}};
  rule.robot_diameter = 10;
  const Vec2 e = rule.shape[0] - rule.shape[2];
  const Vec2 inward = Vec2{-e.y(), e.x()}.normalized();
  EXPECT_GT(rule.obliquity(0.0, inward), 1.2);
  // The bottom edge's own normal is square: its foot is 30 px from a corner.
  EXPECT_NEAR(rule.obliquity(0.0, Vec2{0, 1}), 0.0, 1e-9);
}
