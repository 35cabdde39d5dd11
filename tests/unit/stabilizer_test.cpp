// The stabilizer tool of section 4.2 (Figures 18-21).
#include "rigorpush/controller/stabilizer.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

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

// ---- the vertex couple ----------------------------------------------------------
namespace {
// The generated acute triangle whose rotations crawled at 12 and 48 robots
// (campaign seed 1, scenario 10).
const Polygon kAcute{{-48.6, -26.05}, {46.87, -26.05}, {1.73, 52.1}};
constexpr double kDiameter = 10.0;

bool is_vertex(const Polygon& shape, const Vec2& p) {
  return std::any_of(shape.begin(), shape.end(), [&](const Vec2& v) { return (v - p).norm() < 1e-9; });
}
}  // namespace

TEST(Stabilizer, TriangleRotationPushesCancelAtTheOppositeVertex) {
  Stabilizer st(kAcute, StabilizerParams{});
  st.update({0, 0, 0}, Vec2{1, 0}, true);  // L3 (left, +y) ... the base's outward normal is -y: L4
  ASSERT_TRUE(st.vertex_couple());
  for (const bool ccw : {true, false}) {
    const PointType l = couple_point_of(Specialty::LeftAdjuster, ccw);
    const PointType r = couple_point_of(Specialty::RightAdjuster, ccw);
    const Vec2 net = st.world_normal(l) + st.world_normal(r);
    EXPECT_LT(net.norm(), 1e-9) << "ccw " << ccw;
    ASSERT_NE(st.at_vertex(l), st.at_vertex(r)) << "one side at a vertex";
    const PointType v = st.at_vertex(l) ? l : r;
    const PointType e = st.at_vertex(l) ? r : l;
    EXPECT_TRUE(is_vertex(kAcute, st.body_point(v)));
    // The base (y = -26.05) keeps its side: the right ray L4 points along its normal.
    EXPECT_EQ(e, r);
    EXPECT_NEAR(st.body_point(e).y(), -26.05, 1e-9);
    EXPECT_NEAR(st.body_point(v).y(), 52.1, 1e-9) << "the apex, farthest from the base";
    // A robot diameter from the base's end that turns M the wanted way.
    EXPECT_NEAR(st.body_point(e).x(), ccw ? 46.87 - kDiameter : -48.6 + kDiameter, 1e-9);
    double torque = 0.0;
    for (const PointType t : {l, r}) torque += geom::cross(st.body_point(t), -st.world_normal(t));
    EXPECT_NEAR(torque, ccw ? 46.87 - kDiameter - 1.73 : -(1.73 + 48.6 - kDiameter), 1e-9);
  }
}

TEST(Stabilizer, OppositeEdgesAndPushFramesKeepTheEdgeCouple) {
  // A rectangle's rays meet opposite edges: the thesis's couple, point for point.
  Stabilizer plain(kRect, StabilizerParams{});
  Stabilizer rotating(kRect, StabilizerParams{});
  plain.update({0, 0, 0}, Vec2{1, 0});
  rotating.update({0, 0, 0}, Vec2{1, 0}, true);
  EXPECT_FALSE(rotating.vertex_couple());
  for (std::size_t i = 0; i < static_cast<std::size_t>(PointType::Count); ++i) {
    const auto t = static_cast<PointType>(i);
    EXPECT_LT((plain.body_point(t) - rotating.body_point(t)).norm(), 1e-12) << to_string(t);
    EXPECT_FALSE(rotating.at_vertex(t));
  }
  // A push's reorientation keeps the edges' couple on a triangle too.
  Stabilizer push(kAcute, StabilizerParams{});
  push.update({0, 0, 0}, Vec2{1, 0});
  EXPECT_FALSE(push.vertex_couple());
}
