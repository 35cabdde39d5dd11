// The rotation couple's frame: least drift per radian, then the larger torque.
#include "rigorpush/controller/couple_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rp;
using namespace rp::controller;
using geom::Polygon;
using geom::Vec2;

namespace {

StabilizerParams params() { return StabilizerParams{}; }

// The generated trapezoid that stalled in its first rotation: 161 px long,
// 32 px tall, ends slanted 25° and 41° off square.
const Polygon kTrapezoid{{-77.64, -15.38}, {83.89, -15.38}, {55.41, 17.08}, {-62.36, 17.08}};
const Polygon kBar{{-100, -20}, {100, -20}, {100, 20}, {-100, 20}};

double parallel(const Vec2& a, const Vec2& b) { return std::abs(a.normalized().dot(b.normalized())); }

}  // namespace

TEST(CoupleAxis, BarTurnsOnItsLongSides) {
  for (bool ccw : {true, false}) {
    // The push frame along the bar's width puts the couple on the 40-px ends.
    const Vec2 axis = best_couple_axis(kBar, params(), ccw, Vec2{0, 1});
    EXPECT_NEAR(parallel(axis, Vec2{1, 0}), 1.0, 1e-9) << "ccw " << ccw;
    const CoupleQuality long_sides = couple_quality(kBar, params(), axis, ccw);
    const CoupleQuality ends = couple_quality(kBar, params(), Vec2{0, 1}, ccw);
    EXPECT_TRUE(long_sides.turns);
    EXPECT_NEAR(long_sides.net_force, 0.0, 1e-9);
    EXPECT_GT(long_sides.torque, 3.0 * ends.torque);
  }
}

TEST(CoupleAxis, ThinTrapezoidLeavesItsSlantedEnds) {
  // On its slanted ends (not parallel) the couple is a vertex couple, one
  // side on a short end and the other at the far corner: levers of a few px.
  const CoupleQuality ends = couple_quality(kTrapezoid, params(), Vec2{0, 1}, false);
  const Vec2 axis = best_couple_axis(kTrapezoid, params(), false, Vec2{0, 1});
  const CoupleQuality best = couple_quality(kTrapezoid, params(), axis, false);
  EXPECT_NEAR(best.net_force, 0.0, 1e-9) << "the long sides are parallel";
  EXPECT_GT(best.torque, 2.0 * ends.torque);
}

TEST(CoupleAxis, TriangleBestIsNoWorseThanAnyEdgeFrame) {
  const Polygon tri{{-60, -30}, {70, -20}, {-10, 45}};
  for (bool ccw : {true, false}) {
    const Vec2 best = best_couple_axis(tri, params(), ccw, Vec2{1, 0});
    const double r = couple_quality(tri, params(), best, ccw).drift_ratio();
    ASSERT_TRUE(std::isfinite(r));
    for (int deg = 0; deg < 360; deg += 5) {
      const double a = deg * geom::kPi / 180.0;
      const CoupleQuality q = couple_quality(tri, params(), Vec2{std::cos(a), std::sin(a)}, ccw);
      // Edge-normal frames are the candidates; a frame between them moves
      // the rays' feet off the edges' middles and can only lose lever.
      EXPECT_LE(r, q.drift_ratio() + 2e-3) << deg << "° ccw " << ccw;
    }
  }
}

TEST(CoupleAxis, TrianglesTurnOnAVertexCoupleThatPushesCNowhere) {
  // The generated acute triangle whose rotations crawled 0.5° a cycle at 12
  // robots: on two of its edges every couple left 0.8 of a push unbalanced.
  // The vertex couple cancels.
  const Polygon acute{{-45.65, -28.39}, {33.24, -28.39}, {12.41, 56.79}};
  const Polygon obtuse{{-8, -17.97}, {44.07, -17.97}, {-36.07, 35.94}};
  for (const Polygon& tri : {acute, obtuse}) {
    for (bool ccw : {true, false}) {
      const Vec2 axis = best_couple_axis(tri, params(), ccw, Vec2{1, 0});
      const CoupleQuality q = couple_quality(tri, params(), axis, ccw);
      EXPECT_TRUE(q.turns) << "ccw " << ccw;
      EXPECT_LT(q.net_force, 1e-9) << "ccw " << ccw;
      EXPECT_GT(q.torque, 2.0 * params().robot_diameter) << "ccw " << ccw;
    }
  }
}

TEST(CoupleAxis, KeepsThePreferredFrameOnATie) {
  const Polygon square{{-50, -50}, {50, -50}, {50, 50}, {-50, 50}};
  const Vec2 axis = best_couple_axis(square, params(), true, Vec2{0, -1});
  EXPECT_NEAR(axis.y(), -1.0, 1e-9);
}

TEST(CoupleAxis, RotationsAndTheirRepositionsTakeTheFrame) {
  // Push the bar north (axis across it), turn it 30° clockwise, push east.
  const std::vector<geom::Pose> path{{0, 0, 0}, {0, 100, 0}, {0, 100, -0.5236}, {100, 100, -0.5236}};
  const auto tasks = with_couple_axes(build_tasks(path), kBar, params());
  ASSERT_EQ(tasks.size(), 6u);
  EXPECT_EQ(tasks[1].type, TaskType::Push);
  EXPECT_NEAR(tasks[1].axis.y(), 1.0, 1e-12) << "a push keeps its direction";
  ASSERT_EQ(tasks[3].type, TaskType::Rotate);
  EXPECT_NEAR(parallel(tasks[3].axis, Vec2{1, 0}), 1.0, 1e-9);
  EXPECT_NEAR(parallel(tasks[2].axis, tasks[3].axis), 1.0, 1e-12) << "the reposition stands in the couple's frame";
  EXPECT_NEAR(tasks[5].axis.x(), 1.0, 1e-12);
}
