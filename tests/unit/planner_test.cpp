#include "rigorpush/planner/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rp;
using geom::Polygon;
using geom::Pose;
using geom::Vec2;

namespace {

scenario::Scenario make_scenario(std::vector<Polygon> obstacles, Pose start, Pose goal) {
  scenario::Scenario s;
  s.file = "test";
  s.name = "test";
  s.workspace = {1000, 800};
  s.obstacles = std::move(obstacles);
  s.object.vertices = {{-50, -33}, {50, -33}, {50, 33}, {-50, 33}};
  s.start = start;
  s.goal = goal;
  s.robots.diameter = 10;
  s.planner.grid_spacing = 10;
  s.planner.angle_step = geom::deg_to_rad(10);
  return s;
}

Polygon box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

planner::PlanResult plan(const scenario::Scenario& s, double spacing = 10.0) {
  planner::PlanParams p{spacing, s.planner.angle_step, 10.0};
  auto pl = planner::make_planner("grid", s, p, s.buffered_object());
  auto budget = planner::Termination::iterations(50'000'000);
  return pl->plan(s.start, s.goal, budget);
}

// Independent re-check of a returned path with the geometry core only: every
// pose along every motion, sampled at 0.5 px, places M' inside the workspace
// clear of every obstacle, and each motion is a pure translation or rotation.
void expect_path_valid(const scenario::Scenario& s, const planner::PlanResult& r) {
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(r.poses.size(), 2u);
  EXPECT_NEAR(r.poses.front().x, s.start.x, 1e-9);
  EXPECT_NEAR(r.poses.back().y, s.goal.y, 1e-9);
  const Polygon shape = s.buffered_object();
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const Pose& a = r.poses[i - 1];
    const Pose& b = r.poses[i];
    const double dl = std::hypot(b.x - a.x, b.y - a.y);
    const double da = std::abs(geom::wrap_angle(b.theta - a.theta));
    EXPECT_TRUE(dl < 1e-9 || da < 1e-12) << "motion " << i << " mixes translation and rotation";
    const int n = std::max(1, static_cast<int>(std::ceil(dl / 0.5)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Pose p{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.theta};
      const Polygon placed = geom::transform(shape, p);
      for (const Vec2& v : placed) {
        ASSERT_TRUE(v.x() >= -1e-9 && v.y() >= -1e-9 && v.x() <= s.workspace.width + 1e-9 &&
                    v.y() <= s.workspace.height + 1e-9)
            << "pose leaves the workspace on motion " << i;
      }
      for (const Polygon& o : s.obstacles) ASSERT_FALSE(geom::convex_overlap(placed, o)) << "collision on motion " << i;
    }
  }
}

}  // namespace

TEST(GridPlanner, StraightLineInOpenSpaceIsOneSegment) {
  const auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_EQ(r.segments, 1);
  EXPECT_NEAR(r.length, 700.0, 1e-9);
  EXPECT_NEAR(r.cost, 70.0, 1e-9);
}

TEST(GridPlanner, TiesGoToFewerTurns) {
  const auto s = make_scenario({}, {150, 150, 0}, {450, 550, 0});
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_NEAR(r.cost, 70.0, 1e-9);  // 30 + 40 grid steps, Manhattan optimal
  EXPECT_EQ(r.segments, 2);         // not a staircase
}

TEST(GridPlanner, GoesAroundWalls) {
  const auto s = make_scenario({box(300, 0, 360, 450), box(600, 350, 660, 800)}, {150, 150, 0}, {850, 150, 0});
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_GE(r.segments, 3);
  EXPECT_GT(r.length, 700.0);
}

TEST(GridPlanner, ThinObstacleBetweenVerticesBlocksTheEdge) {
  // A 2 px wall would fall between vertices 40 px apart: only the swept-hull
  // test of each edge stops the path from jumping over it.
  auto s = make_scenario({box(499, 0, 501, 700)}, {160, 160, 0}, {840, 160, 0});
  s.object.vertices = {{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};  // narrower than the grid spacing
  s.planner.buffer = 0.0;
  const auto r = plan(s, 40.0);
  expect_path_valid(s, r);
  bool went_over = false;
  for (const auto& p : r.poses) went_over = went_over || p.y > 700.0;
  EXPECT_TRUE(went_over);
}

TEST(GridPlanner, OffGridStartAndGoalAreJoinedByStraightMoves) {
  const auto s = make_scenario({box(300, 0, 360, 450)}, {153.3, 147.1, 0}, {702.2, 161.9, 0});
  const auto r = plan(s);
  expect_path_valid(s, r);
}

TEST(GridPlanner, UnreachableGoalIsAnErrorNotACrash) {
  const auto s = make_scenario({box(480, 0, 520, 800)}, {150, 150, 0}, {850, 150, 0});
  const auto r = plan(s);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("unreachable"), std::string::npos) << r.error;
}

TEST(GridPlanner, BufferedStartInCollisionIsReported) {
  const auto s = make_scenario({box(210, 0, 260, 800)}, {150, 150, 0}, {150, 500, 0});
  const auto r = plan(s);  // M fits at the start, M' (30 px per side) does not
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("start pose"), std::string::npos) << r.error;
}

TEST(GridPlanner, HeadingChangeNeedsTheFullPlanner) {
  const auto s = make_scenario({}, {150, 150, 0}, {850, 150, 1.0});
  EXPECT_FALSE(plan(s).ok);
}

TEST(GridPlanner, BudgetStopsTheSearch) {
  const auto s = make_scenario({box(300, 0, 360, 450)}, {150, 150, 0}, {850, 150, 0});
  planner::PlanParams p{10, s.planner.angle_step, 10};
  auto pl = planner::make_planner("grid", s, p, s.buffered_object());
  auto budget = planner::Termination::iterations(10);
  const auto r = pl->plan(s.start, s.goal, budget);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("budget"), std::string::npos);
}

TEST(GridPlanner, UnknownPlannerName) {
  const auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  EXPECT_EQ(planner::make_planner("nope", s, {}, s.buffered_object()), nullptr);
}

TEST(PlanPath, FinalizeMergesCollinearMovesAndRotations) {
  planner::PlanResult r;
  r.poses = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {20, 0, 0}, {20, 0, 0.1}, {20, 0, 0.2}, {20, 10, 0.2}};
  planner::finalize_path(r);
  ASSERT_EQ(r.poses.size(), 4u);
  EXPECT_EQ(r.segments, 2);
  EXPECT_EQ(r.rotations, 1);
  EXPECT_NEAR(r.length, 30.0, 1e-12);
}

TEST(Validity, RotationSweepCatchesObstacleBetweenEndPoses) {
  // A small obstacle the rectangle's corner sweeps over while turning 90°,
  // though both end poses are clear.
  const Polygon m{{-50, -10}, {50, -10}, {50, 10}, {-50, 10}};
  const Polygon post = box(30, 30, 34, 34);
  planner::PolygonValidityChecker checker(m, 1000, 800, std::vector<Polygon>{geom::translate(post, Vec2{500, 400})});
  const Pose a{500, 400, 0}, b{500, 400, geom::kPi / 2};
  ASSERT_TRUE(checker.pose_valid(a));
  ASSERT_TRUE(checker.pose_valid(b));
  EXPECT_FALSE(checker.rotation_valid(a, b));
  EXPECT_TRUE(checker.rotation_valid(a, Pose{500, 400, -geom::kPi / 2}));  // the other way round is free
}
