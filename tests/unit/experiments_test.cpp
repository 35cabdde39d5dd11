// The experiment scenarios keep their thesis experiment's defining property
// (issue 4, thesis chapter 5), checked from the files through the planner.
#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"
#include "rigorpush/planner/termination.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace rp;
using geom::Vec2;

namespace {

scenario::Scenario load(const std::string& name) {
  return scenario::load_scenario(std::string(RP_SCENARIO_DIR) + "/" + name + ".yaml");
}

planner::PlanResult plan(const scenario::Scenario& s) {
  const auto params = planner::plan_params(s);
  auto pl = planner::make_planner(s.planner.algorithm, s, params, s.buffered_object());
  EXPECT_NE(pl, nullptr);
  auto budget = planner::Termination::iterations(50'000'000);
  return pl->plan(s.start, s.goal, budget);
}

// Interior angle at each vertex, degrees.
std::vector<double> corner_angles(const geom::Polygon& p) {
  std::vector<double> out;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p[(i + n - 1) % n] - p[i], b = p[(i + 1) % n] - p[i];
    out.push_back(geom::rad_to_deg(std::acos(a.dot(b) / (a.norm() * b.norm()))));
  }
  return out;
}

}  // namespace

TEST(Experiments, Exp1RectangleOfDiameter120RotatesAtLeastOnce) {
  const auto s = load("exp1_rectangle");
  EXPECT_NEAR(s.object_diameter(), 120.0, 0.5);
  ASSERT_EQ(s.object.vertices.size(), 4u);
  for (double a : corner_angles(s.object.vertices)) EXPECT_NEAR(a, 90.0, 1e-6);
  const auto r = plan(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.rotations, 1);
}

TEST(Experiments, Exp2DiamondIsASquareAt45DegreesSoTheAxesMeetCorners) {
  const auto s = load("exp2_diamond");
  EXPECT_NEAR(s.object_diameter(), 100.0, 0.5);
  ASSERT_EQ(s.object.vertices.size(), 4u);
  for (double a : corner_angles(s.object.vertices)) EXPECT_NEAR(a, 90.0, 1e-6);
  // Every vertex lies on a stabilizer axis of the start heading (x or y
  // through C): the rays meet corners, not edges.
  for (const Vec2& v : s.object.vertices) EXPECT_NEAR(std::min(std::abs(v.x()), std::abs(v.y())), 0.0, 1e-9);
  EXPECT_NEAR(std::fmod(geom::rad_to_deg(s.start.theta), 90.0), 0.0, 1e-9);
  EXPECT_TRUE(plan(s).ok);
}

TEST(Experiments, Exp3HasNoRightAngle) {
  const auto s = load("exp3_uneven");
  EXPECT_NEAR(s.object_diameter(), 120.0, 0.5);
  for (double a : corner_angles(s.object.vertices)) EXPECT_GT(std::abs(a - 90.0), 5.0) << a;
  const auto r = plan(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.rotations, 1);
}

TEST(Experiments, Exp4IsNearCircularWithSeveralFixturesAndNeedsNoRotation) {
  const auto s = load("exp4_circle");
  EXPECT_NEAR(s.object_diameter(), 85.0, 0.5);
  EXPECT_GT(s.object.vertices.size(), 8u);  // Box2D's limit per fixture
  // Near-circular: every vertex within 2% of the enclosing radius.
  for (const Vec2& v : s.object.vertices) EXPECT_NEAR(v.norm(), 42.5, 0.85);
  const auto r = plan(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.rotations, 0);
  EXPECT_GE(r.segments, 3);
}

TEST(Experiments, Exp5CoarseGraphTakesALongerRouteThanTheFineOneWhichRotatesThroughTheGap) {
  const auto coarse = load("exp5_coarse");
  const auto fine = load("exp5_fine");
  // One workspace, one M, one start and goal: only the graph differs.
  EXPECT_EQ(coarse.obstacles, fine.obstacles);
  EXPECT_EQ(coarse.object.vertices, fine.object.vertices);
  EXPECT_EQ(coarse.start.position(), fine.start.position());
  EXPECT_EQ(coarse.goal.position(), fine.goal.position());
  EXPECT_DOUBLE_EQ(coarse.planner.grid_spacing, 40.0);
  EXPECT_NEAR(geom::rad_to_deg(coarse.planner.angle_step), 45.0, 1e-9);
  EXPECT_DOUBLE_EQ(fine.planner.grid_spacing, 10.0);
  EXPECT_NEAR(geom::rad_to_deg(fine.planner.angle_step), 10.0, 1e-9);
  const auto rc = plan(coarse), rf = plan(fine);
  ASSERT_TRUE(rc.ok) << rc.error;
  ASSERT_TRUE(rf.ok) << rf.error;
  EXPECT_GT(rc.length, rf.length + 200.0);
  EXPECT_GE(rf.rotations, 1);
  // The fine path crosses the wall (x 480-520) through the gap (y 385-535),
  // lying flat there; the coarse one goes over the wall's top (y > 640).
  bool fine_through_gap = false, coarse_over = false;
  for (std::size_t i = 0; i + 1 < rf.poses.size(); ++i) {
    const auto &a = rf.poses[i], &b = rf.poses[i + 1];
    if ((a.x - 500.0) * (b.x - 500.0) < 0 && a.y > 385 && a.y < 535) {
      fine_through_gap = std::abs(std::sin(a.theta)) < std::sin(geom::deg_to_rad(15));
    }
  }
  for (const auto& p : rc.poses) coarse_over = coarse_over || p.y > 640;
  EXPECT_TRUE(fine_through_gap);
  EXPECT_TRUE(coarse_over);
}

TEST(Experiments, Exp6MazeNeedsAtLeastFourRotations) {
  const auto s = load("exp6_maze");
  const auto r = plan(s);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.rotations, 4);
}
