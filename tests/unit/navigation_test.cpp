// Taxiing paths, repositioning lanes, visibility.
#include "rigorpush/controller/navigation.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

TEST(Navigation, TaxiPathGoesAroundObstacles) {
  const NavigationParams p = workspace();
  const Polygon wall{{400, 0}, {500, 0}, {500, 600}, {400, 600}};
  Navigator nav({wall}, p);
  const Polygon far_object = geom::translate(kRect, {900, 700});
  const auto path = nav.taxi_path({300, 100}, {600, 100}, far_object, {900, 700});
  ASSERT_GE(path.size(), 2u);
  Vec2 prev{300, 100};
  for (const Vec2& q : path) {
    EXPECT_GE(geom::distance_segment_convex(prev, q, wall), p.robot_radius - 1e-6);
    prev = q;
  }
  EXPECT_EQ(path.back(), Vec2(600, 100));
}

TEST(Navigation, ARobotCaughtOnAWallsCornerStepsOutAndGoesRoundIt) {
  // exp1's wall from the floor; the robot pressed against its west face
  // just below its top, inside its clearance, as a right adjuster was when
  // M went through the gap. Its slot lies east, beyond the corner: the way
  // steps out of the clearance first, then round the corner, never through
  // the wall (from inside the clearance the straight line "was clear").
  const Polygon wall{{450, 0}, {510, 0}, {510, 300}, {450, 300}};
  Navigator nav({wall}, workspace());
  const Polygon m = geom::translate(kRect, {620, 370});
  const Vec2 from{444.3, 294.8}, to{540, 370};
  EXPECT_FALSE(nav.visible(from, to, {0, 0}, m)) << "beyond the lanes, the wall hides the slot";
  const auto path = nav.taxi_path(from, to, m, {620, 370});
  ASSERT_GE(path.size(), 2u);
  Vec2 prev = from;
  for (const Vec2& q : path) {
    EXPECT_FALSE(geom::segment_crosses_interior(prev, q, wall)) << q.x() << ", " << q.y();
    prev = q;
  }
  EXPECT_EQ(path.back(), to);
}

TEST(Navigation, ATaxiPathKeepsOutOfTheDiskMSweepsTurningAndEndsWhereItEntersIt) {
  // kRect at (300, 300) reaches 59.9 px from its centre when it turns. A
  // robot crossing from behind it to in front of it goes round that disk
  // (grown by the 14 px clearance), not round M's sides; one whose slot is
  // 20 px above M's top side (inside the disk) stops on the disk's rim.
  const NavigationParams p = workspace();
  Navigator nav({}, p);
  const Vec2 c{300, 300};
  const double reach = std::hypot(50.0, 33.0), rim = reach + p.reposition_clearance;
  auto outside_sweep = [&](const std::vector<Vec2>& path, const Vec2& from) {
    Vec2 prev = from;
    for (const Vec2& q : path) {
      EXPECT_GE(geom::distance_point_segment(c, prev, q), rim - 1e-6) << q.transpose();
      prev = q;
    }
  };
  const auto across = nav.taxi_path({150, 300}, {450, 300}, kPlacedRect, c);
  ASSERT_GE(across.size(), 2u);
  outside_sweep(across, {150, 300});
  EXPECT_EQ(across.back(), Vec2(450, 300));

  const Vec2 slot{300, 353};
  const auto in = nav.taxi_path({300, 700}, slot, kPlacedRect, c);
  ASSERT_FALSE(in.empty());
  outside_sweep(in, {300, 700});
  EXPECT_NEAR((in.back() - c).norm(), rim, 0.01 * rim);  // on the rim (a 24-gon round the circle)
  EXPECT_LT((in.back() - slot).norm(), rim - 53.0 + 1.0);  // the rim point nearest the slot
}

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

TEST(Navigation, APathAroundAKeepOutGoesRoundItStepsOutOfItAndIsEmptyWithoutAWay) {
  // A push's way from (300, 300) to (300, 500), kRect grown by the lane: a
  // robot east of it goes to a slot north-west of its end round it, never
  // through it; shoved into it, it steps out first; walled in, no way.
  const NavigationParams p = workspace();
  Navigator nav({}, p);
  const Polygon way = geom::offset_convex(
      geom::convex_hull({{250, 267}, {350, 267}, {350, 533}, {250, 533}}), 14.0);
  const Vec2 to{280, 580};
  for (const Vec2& from : {Vec2{400, 320}, Vec2{360, 320}}) {
    const auto path = nav.path_around(from, to, way);
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.back(), to);
    Vec2 prev = path.front();
    EXPECT_FALSE(geom::point_strictly_in_convex(prev, way, 1e-6)) << "out of it first";
    for (const Vec2& q : path) {
      EXPECT_FALSE(geom::segment_crosses_interior(prev, q, way, 1e-6)) << q.x() << ", " << q.y();
      prev = q;
    }
  }
  // Walls close the gaps both sides of the way: no way round.
  const Polygon north{{0, 540}, {1000, 540}, {1000, 560}, {0, 560}};
  const Polygon south{{0, 240}, {1000, 240}, {1000, 250}, {0, 250}};
  Navigator walled({north, south}, p);
  EXPECT_TRUE(walled.path_around({400, 320}, {200, 320}, way).empty());
}

TEST(Navigation, WhileMIsPushedARobotGoesRoundItsBackNotAcrossItsFront) {
  // East of M a little north of C, its slot west: the shorter way runs
  // round M's north side. Pushed north, M would meet it there; it goes
  // round the south (M's back) instead. Pushed south, the north is the back.
  Navigator nav({}, workspace());
  const Vec2 from{375, 310}, to{225, 310};
  double front = -1e9;
  for (const Vec2& v : kPlacedRect) front = std::max(front, v.y());
  auto northmost = [](const std::vector<Vec2>& path) {
    double y = -1e9;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) y = std::max(y, path[i].y());
    return y;
  };
  EXPECT_GT(northmost(nav.reposition_path(from, to, kPlacedRect)), front) << "the shorter way, north";
  EXPECT_LT(northmost(nav.reposition_path(from, to, kPlacedRect, Vec2{0, 1})), front) << "round the back";
  EXPECT_GT(northmost(nav.reposition_path(from, to, kPlacedRect, Vec2{0, -1})), front);
}

TEST(Navigation, AheadOfAPushAnInnerLanesWayRoundTheBackBeatsAnOuterLanesAcrossTheFront) {
  // exp1's last push, east past the block beyond the gap: a spare 78 px
  // ahead of M's front and south of its flank, its slot on the north side.
  // In its own (outermost) lane the way round M's back runs into the block;
  // across the front, the lane moves with M and M catches it. An inner
  // lane's way round the back is free.
  const Polygon block{{700, 520}, {780, 520}, {780, 600}, {700, 600}};
  Navigator nav({block}, workspace());
  const Polygon m = geom::translate(Polygon{{-48, -36}, {48, -36}, {48, 36}, {-48, 36}}, {660, 680});
  const auto path = nav.reposition_path({786, 591}, {650, 735}, m, Vec2{1, 0});
  ASSERT_GE(path.size(), 3u);
  double westmost = 1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    westmost = std::min(westmost, path[i].x());
    const bool ahead = path[i].x() > 708.0 && path[i].y() > 639.0 && path[i].y() < 721.0;
    EXPECT_FALSE(ahead) << "waypoint " << i << " (" << path[i].x() << ", " << path[i].y() << ") in front of M";
  }
  EXPECT_LT(westmost, 612.0) << "round M's back";
  // (The step into the lane brushes the block's corner, as any entry
  // from beside it would: the lane itself clears it.)
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_GE(geom::distance_segment_convex(path[i - 1], path[i], block), 5.0 - 1e-6) << "leg " << i;
  }
}

TEST(Navigation, ARobotAheadOfMsFrontCornerLeavesByItsSideNotAcrossTheFront) {
  // Just north of M's north-west corner, already ahead of the front, its
  // slot on the east side: across the front is the shorter way and the one
  // M runs into; down the west side it is out of M's way at once.
  Navigator nav({}, workspace());
  const auto path = nav.reposition_path({246, 345}, {375, 300}, kPlacedRect, Vec2{0, 1});
  ASSERT_GE(path.size(), 3u);
  double southmost = 1e9, eastmost_ahead = -1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    southmost = std::min(southmost, path[i].y());
    if (path[i].y() > 333.0) eastmost_ahead = std::max(eastmost_ahead, path[i].x());
  }
  EXPECT_LT(southmost, 267.0) << "round M's back";
  EXPECT_LT(eastmost_ahead, 250.0) << "never ahead of the front between M's flanks";
  // Not pushed, the shorter way across the front.
  const auto idle = nav.reposition_path({246, 345}, {375, 300}, kPlacedRect);
  EXPECT_GT(std::max_element(idle.begin(), idle.end(), [](auto& a, auto& b) { return a.x() < b.x(); })->x(), 340.0);
}
