#include "rigorpush/planner/planner.hpp"
#include "rigorpush/planner/layered_grid.hpp"
#include "rigorpush/planner/ompl_planner.hpp"
#include "rigorpush/planner/plan_output.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rp;
using geom::Polygon;
using geom::Pose;
using geom::Vec2;
using planner::PlanError;

namespace {

constexpr double kDeg = geom::kPi / 180.0;

Polygon box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

scenario::Scenario make_scenario(std::vector<Polygon> obstacles, Pose start, Pose goal,
                                 Polygon object = {{-50, -33}, {50, -33}, {50, 33}, {-50, 33}}) {
  scenario::Scenario s;
  s.file = "test";
  s.name = "test";
  s.workspace = {1000, 800};
  s.obstacles = std::move(obstacles);
  s.object.vertices = std::move(object);
  s.start = start;
  s.goal = goal;
  s.robots.diameter = 10;  // default buffer: 3 diameters = 30 px per side
  s.planner.grid_spacing = 10;
  s.planner.angle_step = 10 * kDeg;
  return s;
}

planner::PlanParams params_of(const scenario::Scenario& s) { return planner::plan_params(s); }

planner::PlanResult plan(const scenario::Scenario& s, const std::string& name, planner::PlanParams p,
                         std::uint64_t iterations = 50'000'000) {
  auto pl = planner::make_planner(name, s, p, s.buffered_object());
  EXPECT_NE(pl, nullptr) << name;
  auto budget = planner::Termination::iterations(iterations);
  return pl->plan(s.start, s.goal, budget);
}
planner::PlanResult plan(const scenario::Scenario& s, const std::string& name = "dijkstra") {
  return plan(s, name, params_of(s));
}

// M' placed at p clears the workspace border and every obstacle (touching
// allowed), by the geometry core's SAT test alone.
::testing::AssertionResult placement_clear(const scenario::Scenario& s, const Polygon& shape, const Pose& p) {
  const Polygon placed = geom::transform(shape, p);
  for (const Vec2& v : placed) {
    if (v.x() < -1e-6 || v.y() < -1e-6 || v.x() > s.workspace.width + 1e-6 || v.y() > s.workspace.height + 1e-6) {
      return ::testing::AssertionFailure()
             << "leaves the workspace at (" << p.x << ", " << p.y << ", " << p.theta << ")";
    }
  }
  for (const Polygon& o : s.obstacles) {
    if (geom::convex_overlap(placed, o, 1e-6)) {
      return ::testing::AssertionFailure() << "hits an obstacle at (" << p.x << ", " << p.y << ", " << p.theta << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

// Independent re-check of a returned path, with the geometry core only and
// none of the planner's code: it starts and ends exactly at start and goal,
// each motion is a pure translation or a pure in-place rotation of less than
// 180°, every placement along it (every 0.5 px, every 0.25°) is clear, and
// the reported length, counts and cost match the poses.
void expect_path_valid(const scenario::Scenario& s, const planner::PlanResult& r, const planner::PlanParams& p) {
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(r.poses.size(), 1u);
  const Pose &first = r.poses.front(), &last = r.poses.back();
  EXPECT_NEAR(first.x, s.start.x, 1e-9);
  EXPECT_NEAR(first.y, s.start.y, 1e-9);
  EXPECT_NEAR(geom::wrap_angle(first.theta - s.start.theta), 0.0, 1e-9);
  EXPECT_NEAR(last.x, s.goal.x, 1e-9);
  EXPECT_NEAR(last.y, s.goal.y, 1e-9);
  EXPECT_NEAR(geom::wrap_angle(last.theta - s.goal.theta), 0.0, 1e-9);
  const Polygon shape = s.buffered_object();
  double length = 0.0, cost = 0.0;
  int segments = 0, rotations = 0;
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const Pose& a = r.poses[i - 1];
    const Pose& b = r.poses[i];
    const double dl = std::hypot(b.x - a.x, b.y - a.y);
    const double turn = geom::wrap_angle(b.theta - a.theta);
    ASSERT_TRUE(dl < 1e-9 || std::abs(turn) < 1e-12) << "motion " << i << " mixes translation and rotation";
    ASSERT_LT(std::abs(turn), geom::kPi - 1e-9) << "motion " << i << " turns 180° or more";
    const int n = dl > 1e-9 ? std::max(1, static_cast<int>(std::ceil(dl / 0.5)))
                            : std::max(1, static_cast<int>(std::ceil(std::abs(turn) / (0.25 * kDeg))));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Pose q =
          dl > 1e-9 ? Pose{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.theta} : Pose{a.x, a.y, a.theta + turn * t};
      ASSERT_TRUE(placement_clear(s, shape, q)) << "motion " << i;
    }
    if (dl > 1e-9) {
      ++segments;
      length += dl;
    } else {
      ++rotations;
    }
    cost += dl / p.grid_spacing + p.rotation_cost * std::abs(turn) / p.angle_step;
  }
  EXPECT_EQ(r.segments, segments);
  EXPECT_EQ(r.rotations, rotations);
  EXPECT_NEAR(r.length, length, 1e-6);
  EXPECT_NEAR(r.cost, cost, 1e-6);
}
void expect_path_valid(const scenario::Scenario& s, const planner::PlanResult& r) {
  expect_path_valid(s, r, params_of(s));
}

// A partial wall at x 480-520 with a 100 px gap at y 250-350 and open space
// above y 600; M is tall (30 x 120), so M' (90 x 180) passes the gap only
// turned by 90°.
std::vector<Polygon> gap_wall(double top = 600) { return {box(480, 0, 520, 250), box(480, 350, 520, top)}; }
const Polygon kTall{{-15, -60}, {15, -60}, {15, 60}, {-15, 60}};

}  // namespace

// ---- the graph --------------------------------------------------------------

TEST(LayeredGrid, OneLayerPerAngleStepWrappingAround) {
  const auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  planner::PolygonValidityChecker checker(s.buffered_object(), 1000, 800, {});
  const planner::LayeredGrid grid(checker, 1000, 800, params_of(s));
  EXPECT_EQ(grid.layers(), 36);
  EXPECT_EQ(grid.layout().nx, 101);
  EXPECT_EQ(grid.layout().ny, 81);
  EXPECT_NEAR(grid.heading(35), -10 * kDeg, 1e-12);  // 350°
  EXPECT_EQ(grid.layer_of(350 * kDeg), 35);
  EXPECT_EQ(grid.layer_of(-10 * kDeg), 35);
  EXPECT_EQ(grid.layer_of(5 * kDeg), -1);
  // In open space the last layer turns back into the first.
  const std::size_t centre = 40 * 101 + 50;
  EXPECT_TRUE(grid.flags(35, centre) & planner::kRotateNext);
  EXPECT_TRUE(grid.flags(0, centre) & planner::kCellFree);
  // At heading 0, M' (160 x 126) fits with C at x in [80, 920], y in [63, 737].
  const std::size_t vertex_count = 85 * 67;
  std::size_t free0 = 0;
  for (std::size_t c = 0; c < grid.layout().cells(); ++c) free0 += (grid.flags(0, c) & planner::kCellFree) ? 1 : 0;
  EXPECT_EQ(free0, vertex_count);
}

TEST(LayeredGrid, RasterizedClassificationEqualsPerVertexChecks) {
  // The fast C-obstacle rasterization must give exactly the flags the three
  // predicates give vertex by vertex, edges and rotations included.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Polygon> obstacles;
    for (int k = 0; k < 4; ++k) {
      std::vector<Vec2> pts;
      const Vec2 c{40 + 320 * u(rng), 40 + 220 * u(rng)};
      for (int q = 0; q < 5; ++q) pts.push_back(c + Vec2{60 * u(rng) - 30, 60 * u(rng) - 30});
      obstacles.push_back(geom::convex_hull(pts));
    }
    obstacles.push_back(box(200, 0, 201.5, 120));  // thin, between vertices
    std::vector<Vec2> pts;
    for (int q = 0; q < 6; ++q) pts.push_back(Vec2{50 * u(rng) - 25, 30 * u(rng) - 15});
    Polygon shape = geom::convex_hull(pts);
    const Vec2 c = geom::centroid(shape);
    shape = geom::translate(shape, -c);
    planner::PolygonValidityChecker checker(shape, 400, 300, obstacles);
    planner::GridLayout g{41, 31, 10.0};
    std::vector<std::uint8_t> fast(g.cells()), slow(g.cells());
    for (double theta : {0.0, 30 * kDeg, 135 * kDeg, -60 * kDeg}) {
      checker.classify_layer(g, theta, 30 * kDeg, fast.data());
      checker.planner::ValidityChecker::classify_layer(g, theta, 30 * kDeg, slow.data());
      std::size_t differ = 0, free = 0;
      for (std::size_t i = 0; i < g.cells(); ++i) {
        differ += fast[i] != slow[i] ? 1 : 0;
        free += (slow[i] & planner::kCellFree) ? 1 : 0;
      }
      EXPECT_EQ(differ, 0u) << "trial " << trial << " theta " << theta;
      EXPECT_GT(free, 100u);  // the comparison covered real free space
    }
  }
}

// ---- translations ----------------------------------------------------------

TEST(GridPlanner, StraightLineInOpenSpaceIsOneSegment) {
  const auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_EQ(r.segments, 1);
  EXPECT_EQ(r.rotations, 0);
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

TEST(GridPlanner, OffGridOffLayerStartAndGoalJoinTheGraph) {
  const auto s = make_scenario({box(300, 0, 360, 450)}, {153.3, 147.1, 7 * kDeg}, {702.2, 161.9, 93 * kDeg});
  for (const char* name : {"dijkstra", "astar"}) {
    const auto r = plan(s, name);
    expect_path_valid(s, r);
    EXPECT_GE(r.rotations, 1) << name;
  }
}

TEST(GridPlanner, RotationTakesTheShortWayThroughZero) {
  const auto s = make_scenario({}, {200, 200, 350 * kDeg}, {700, 200, 10 * kDeg});
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_EQ(r.rotations, 1);
  EXPECT_NEAR(r.cost, 50.0 + 20.0, 1e-9);  // 50 grid steps + 2 layer changes
}

// ---- thesis figures ---------------------------------------------------------

TEST(GridPlanner, Figure9GoingAroundBeatsRotatingThroughTheGap) {
  const auto s = make_scenario(gap_wall(), {200, 300, 0}, {800, 300, 0}, kTall);
  const auto around = plan(s);  // rotation cost 10: 18 layer changes cost 180
  expect_path_valid(s, around);
  EXPECT_EQ(around.rotations, 0);
  bool above_wall = false;
  for (const Pose& p : around.poses) above_wall = above_wall || p.y > 600;
  EXPECT_TRUE(above_wall);

  auto cheap = params_of(s);
  cheap.rotation_cost = 1.0;  // now 18 layer changes cost less than the detour
  const auto through = plan(s, "dijkstra", cheap);
  expect_path_valid(s, through, cheap);
  EXPECT_EQ(through.rotations, 2);
  EXPECT_LT(through.length, around.length);
  for (const Pose& p : through.poses) EXPECT_LT(p.y, 600);
}

TEST(GridPlanner, Figure12AGapPassableOnlyAfterRotating) {
  // The wall now spans the whole height: the gap is the only way.
  const auto s = make_scenario(gap_wall(800), {200, 300, 0}, {800, 300, 0}, kTall);
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_EQ(r.rotations, 2);
  EXPECT_NEAR(r.cost, 60.0 + 18 * 10.0, 1e-9);
  // A single layer (no rotations) finds nothing.
  auto one_layer = params_of(s);
  one_layer.angle_step = 2 * geom::kPi;
  const auto none = plan(s, "dijkstra", one_layer);
  EXPECT_FALSE(none.ok);
  EXPECT_EQ(none.code, PlanError::kUnreachable);
}

TEST(GridPlanner, Figure16TheBufferChangesTheRoute) {
  // A 140 px gap: M (120 tall) passes upright, M' (180 tall) must turn.
  const std::vector<Polygon> wall{box(480, 0, 520, 230), box(480, 370, 520, 800)};
  auto s = make_scenario(wall, {200, 300, 0}, {800, 300, 0}, kTall);
  s.planner.buffer = 0.0;
  const auto bare = plan(s);
  expect_path_valid(s, bare);
  EXPECT_EQ(bare.rotations, 0);
  s.planner.buffer = -1.0;  // the default, 3 robot diameters
  const auto buffered = plan(s);
  expect_path_valid(s, buffered);
  EXPECT_EQ(buffered.rotations, 2);
}

TEST(GridPlanner, Figure14aThinObstacleBetweenVerticesBlocksTheEdge) {
  // A 2 px wall between two vertices 40 px apart: both placements are clear,
  // only the hull of the two placements hits it.
  auto s = make_scenario({box(539, 0, 541, 700)}, {160, 160, 0}, {840, 160, 0}, box(-5, -5, 5, 5));
  s.planner.buffer = 0.0;
  s.planner.grid_spacing = 40;
  planner::PolygonValidityChecker checker(s.buffered_object(), 1000, 800, s.obstacles);
  const planner::LayeredGrid grid(checker, 1000, 800, params_of(s));
  const std::size_t west = 4 * 26 + 13, east = west + 1;  // (520, 160) and (560, 160)
  EXPECT_TRUE(grid.flags(0, west) & planner::kCellFree);
  EXPECT_TRUE(grid.flags(0, east) & planner::kCellFree);
  EXPECT_FALSE(grid.flags(0, west) & planner::kEdgeEast);
  const auto r = plan(s);
  expect_path_valid(s, r);
  bool went_over = false;
  for (const auto& p : r.poses) went_over = went_over || p.y > 700.0;
  EXPECT_TRUE(went_over);
}

TEST(GridPlanner, Figure14bRotationSweepBlocksTheLayerEdge) {
  // A 100 px square turning 0° -> 45°: its corner sweeps through a post at
  // 62 px in direction 67.5° that neither end pose touches.
  auto s = make_scenario({}, {500, 400, 0}, {500, 400, 45 * kDeg}, box(-50, -50, 50, 50));
  s.planner.buffer = 0.0;
  s.planner.angle_step = 45 * kDeg;
  const Vec2 post = Vec2{500, 400} + 62.0 * Vec2{std::cos(67.5 * kDeg), std::sin(67.5 * kDeg)};
  s.obstacles = {box(post.x() - 2, post.y() - 2, post.x() + 2, post.y() + 2)};
  planner::PolygonValidityChecker checker(s.buffered_object(), 1000, 800, s.obstacles);
  const Pose a{500, 400, 0}, b{500, 400, 45 * kDeg};
  ASSERT_TRUE(checker.pose_valid(a));
  ASSERT_TRUE(checker.pose_valid(b));
  EXPECT_FALSE(checker.rotation_valid(a, b));
  EXPECT_TRUE(checker.rotation_valid(a, Pose{500, 400, -45 * kDeg}));  // turning the other way is clear
  const planner::LayeredGrid grid(checker, 1000, 800, params_of(s));
  const std::size_t c = 40 * 101 + 50;
  EXPECT_TRUE(grid.flags(0, c) & planner::kCellFree);
  EXPECT_TRUE(grid.flags(1, c) & planner::kCellFree);
  EXPECT_FALSE(grid.flags(0, c) & planner::kRotateNext);
  // So the plan either moves away to turn or turns the long way (-315°).
  const auto r = plan(s);
  expect_path_valid(s, r);
  EXPECT_GT(r.cost, 10.0);
}

TEST(GridPlanner, Experiment5CoarserGridTakesALongerRoute) {
  // The 190 px gap admits M' (180 tall) only with C at y 325-335: the 10 px
  // grid has a row there, the 40 px grid (rows 320, 360) does not and must
  // go over the wall.
  const std::vector<Polygon> wall{box(480, 0, 520, 235), box(480, 425, 520, 600)};
  auto s = make_scenario(wall, {200, 200, 0}, {800, 500, 0}, kTall);
  s.workspace.height = 840;
  const auto fine = plan(s);
  expect_path_valid(s, fine);
  auto coarse_s = s;
  coarse_s.planner.grid_spacing = 40;
  coarse_s.planner.angle_step = 45 * kDeg;
  const auto coarse = plan(coarse_s);
  expect_path_valid(coarse_s, coarse);
  EXPECT_GT(coarse.length, fine.length + 200.0);
  bool over = false;
  for (const Pose& p : coarse.poses) over = over || p.y > 600;
  EXPECT_TRUE(over);
}

// ---- failures -----------------------------------------------------------------

TEST(GridPlanner, UnreachableGoalIsAStructuredError) {
  const auto s = make_scenario({box(480, 0, 520, 800)}, {150, 150, 0}, {850, 150, 0});
  for (const char* name : {"dijkstra", "astar"}) {
    const auto r = plan(s, name);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.code, PlanError::kUnreachable) << r.error;
    EXPECT_NE(r.error.find("unreachable"), std::string::npos) << r.error;
  }
}

TEST(GridPlanner, BufferedStartOrGoalInCollisionIsReported) {
  auto s = make_scenario({box(210, 0, 260, 800)}, {150, 150, 0}, {150, 500, 0});
  auto r = plan(s);  // M fits at the start, M' (30 px per side) does not
  EXPECT_EQ(r.code, PlanError::kStartInCollision) << r.error;
  s.start = {700, 150, 0};
  s.goal = {150, 500, 0};
  r = plan(s);
  EXPECT_EQ(r.code, PlanError::kGoalInCollision) << r.error;
}

TEST(GridPlanner, BudgetStopsTheSearch) {
  const auto s = make_scenario({box(300, 0, 360, 450)}, {150, 150, 0}, {850, 150, 0});
  const auto r = plan(s, "dijkstra", params_of(s), 10);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.code, PlanError::kBudgetExhausted);
}

TEST(GridPlanner, AGraphTooLargeIsRefusedNotAllocated) {
  auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  auto p = params_of(s);
  p.grid_spacing = 1.0;
  p.angle_step = 1 * kDeg;  // 1001 x 801 x 360 vertices
  const auto r = plan(s, "dijkstra", p);
  EXPECT_EQ(r.code, PlanError::kBadRequest);
  EXPECT_NE(r.error.find("exceeds the limit"), std::string::npos) << r.error;
}

TEST(GridPlanner, AnAbsurdRotationCostIsABadRequestNotACrash) {
  auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  for (double rc : {1e-12, 1e12}) {
    auto p = params_of(s);
    p.rotation_cost = rc;
    const auto r = plan(s, "dijkstra", p);
    EXPECT_EQ(r.code, PlanError::kBadRequest) << r.error;
  }
}

TEST(GridPlanner, UnknownPlannerName) {
  const auto s = make_scenario({}, {150, 150, 0}, {850, 150, 0});
  EXPECT_EQ(planner::make_planner("nope", s, {}, s.buffered_object()), nullptr);
  EXPECT_EQ(planner::make_planner("ompl:nope", s, {}, s.buffered_object()), nullptr);
  for (const auto& name : planner::planner_names())
    EXPECT_NE(planner::make_planner(name, s, {}, s.buffered_object()), nullptr);
}

// ---- Dijkstra and A* --------------------------------------------------------------

TEST(GridPlanner, DijkstraAndAStarFindTheSameCostOnRandomScenarios) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int solved = 0, compared = 0;
  std::uint64_t dijkstra_expanded = 0, astar_expanded = 0;
  for (int trial = 0; trial < 40; ++trial) {
    scenario::Scenario s = make_scenario({}, {}, {}, box(-15, -10, 15, 10));
    s.workspace = {400, 300};
    s.planner.buffer = 5.0 * u(rng);
    s.planner.angle_step = (trial % 2 == 0 ? 30 : 45) * kDeg;
    for (int k = 0; k < 6; ++k) {
      std::vector<Vec2> pts;
      const Vec2 c{400 * u(rng), 300 * u(rng)};
      for (int q = 0; q < 4; ++q) pts.push_back(c + Vec2{70 * u(rng) - 35, 70 * u(rng) - 35});
      s.obstacles.push_back(geom::convex_hull(pts));
    }
    planner::PolygonValidityChecker checker(s.buffered_object(), 400, 300, s.obstacles);
    auto random_pose = [&] {
      for (int tries = 0; tries < 1000; ++tries) {
        const Pose p{400 * u(rng), 300 * u(rng), geom::wrap_angle(2 * geom::kPi * u(rng))};
        if (checker.pose_valid(p)) return p;
      }
      return Pose{-1, -1, 0};
    };
    s.start = random_pose();
    s.goal = random_pose();
    if (s.start.x < 0 || s.goal.x < 0) continue;
    const auto d = plan(s, "dijkstra");
    const auto a = plan(s, "astar");
    ++compared;
    ASSERT_EQ(d.ok, a.ok) << "trial " << trial << ": " << d.error << " / " << a.error;
    if (!d.ok) {
      EXPECT_EQ(d.code, PlanError::kUnreachable);
      continue;
    }
    ++solved;
    EXPECT_NEAR(d.cost, a.cost, 1e-6) << "trial " << trial;
    expect_path_valid(s, d);
    expect_path_valid(s, a);
    dijkstra_expanded += d.expanded;
    astar_expanded += a.expanded;
  }
  EXPECT_GE(compared, 30);
  EXPECT_GE(solved, 15);
  EXPECT_LT(astar_expanded, dijkstra_expanded);  // the heuristic does prune
}

// ---- path bookkeeping --------------------------------------------------------------

TEST(PlanPath, FinalizeMergesCollinearMovesAndSameWayRotations) {
  planner::PlanResult r;
  r.poses = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {20, 0, 0}, {20, 0, 0.1}, {20, 0, 0.2}, {20, 10, 0.2}};
  planner::PlanParams p{10.0, 0.1, 10.0};
  planner::finalize_path(r, p);
  ASSERT_EQ(r.poses.size(), 4u);
  EXPECT_EQ(r.segments, 2);
  EXPECT_EQ(r.rotations, 1);
  EXPECT_NEAR(r.length, 30.0, 1e-12);
  EXPECT_NEAR(r.cost, 3.0 + 20.0, 1e-9);
}

TEST(PlanPath, AMergedRotationStaysUnderHalfATurn) {
  // 27 steps of 10° counter-clockwise: one pose pair cannot say 270°.
  planner::PlanResult r;
  for (int k = 0; k <= 27; ++k) r.poses.push_back(Pose{5, 5, k * 10 * kDeg});
  planner::finalize_path(r, planner::PlanParams{10.0, 10 * kDeg, 10.0});
  EXPECT_EQ(r.rotations, 2);
  double total = 0.0;
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const double turn = geom::wrap_angle(r.poses[i].theta - r.poses[i - 1].theta);
    EXPECT_GT(turn, 0.0);
    total += turn;
  }
  EXPECT_NEAR(total, 270 * kDeg, 1e-9);
  EXPECT_NEAR(r.cost, 270.0, 1e-9);
}

TEST(PlanPath, DecompositionTriesBothOrders) {
  // Turning at the start is blocked by a post; moving first then turning is not.
  const Polygon m{{-50, -10}, {50, -10}, {50, 10}, {-50, 10}};
  planner::PolygonValidityChecker checker(m, 1000, 800, {box(130, 130, 134, 134)});
  const auto pieces = planner::decompose_motion(checker, Pose{100, 100, 0}, Pose{400, 100, geom::kPi / 2});
  ASSERT_TRUE(pieces.has_value());
  ASSERT_EQ(pieces->size(), 3u);
  EXPECT_NEAR((*pieces)[1].x, 400, 1e-12);  // translated first
  EXPECT_FALSE(planner::decompose_motion(checker, Pose{100, 100, 0}, Pose{100, 100, geom::kPi / 2}).has_value());
}

TEST(PlanOutput, TextJsonAndSvgDescribeThePath) {
  const auto s = make_scenario(gap_wall(800), {200, 300, 0}, {800, 300, 0}, kTall);
  const auto r = plan(s);
  expect_path_valid(s, r);
  const std::string text = planner::plan_text(r);
  EXPECT_NE(text.find("rotate"), std::string::npos);
  EXPECT_NE(text.find("2 rotations"), std::string::npos);
  const std::string json = planner::plan_json(s, r, params_of(s));
  EXPECT_NE(json.find("\"rotations\": 2"), std::string::npos);
  EXPECT_NE(json.find("\"type\": \"rotate\""), std::string::npos);
  const std::string svg = planner::plan_svg(s, r, s.buffered_object());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

// ---- OMPL ------------------------------------------------------------------------

TEST(OmplPlanners, EachPlansTheGapScenarioWithPureMovesOnly) {
  const auto s = make_scenario(gap_wall(), {200, 300, 0}, {800, 300, 0}, kTall);
  for (const char* name : {"ompl:rrtconnect", "ompl:rrtstar", "ompl:prmstar"}) {
    const std::uint64_t iterations = std::string(name) == "ompl:rrtconnect" ? 20000 : 3000;
    const auto r = plan(s, name, params_of(s), iterations);
    expect_path_valid(s, r);
    EXPECT_EQ(r.planner, name);
    EXPECT_GT(r.vertices, 2u);
  }
}

TEST(OmplPlanners, RrtPlannersAreReproducibleForASeed) {
  const auto s = make_scenario(gap_wall(), {200, 300, 0}, {800, 300, 0}, kTall);
  for (const char* name : {"ompl:rrtconnect", "ompl:rrtstar"}) {
    auto p = params_of(s);
    p.seed = 42;
    const auto a = plan(s, name, p, 2000);
    const auto b = plan(s, name, p, 2000);
    ASSERT_TRUE(a.ok) << a.error;
    ASSERT_TRUE(b.ok) << b.error;
    ASSERT_EQ(a.poses.size(), b.poses.size()) << name;
    for (std::size_t i = 0; i < a.poses.size(); ++i) {
      EXPECT_EQ(a.poses[i].x, b.poses[i].x) << name;
      EXPECT_EQ(a.poses[i].y, b.poses[i].y) << name;
      EXPECT_EQ(a.poses[i].theta, b.poses[i].theta) << name;
    }
  }
}

TEST(OmplPlanners, StartInCollisionAndSpentBudgetAreStructuredErrors) {
  auto s = make_scenario(gap_wall(800), {200, 300, 0}, {800, 300, 0}, kTall);
  auto r = plan(s, "ompl:rrtconnect", params_of(s), 1);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.code, PlanError::kBudgetExhausted) << r.error;
  s.start = {500, 100, 0};
  r = plan(s, "ompl:rrtstar", params_of(s), 100);
  EXPECT_EQ(r.code, PlanError::kStartInCollision) << r.error;
}

TEST(OmplPlanners, EverySeedsPathDecomposesIntoCheckedPureMoves) {
  // OMPL's own shortcutting would cut checked motions at SE(2)-interpolated
  // points nobody checked (seeds 2 and 11 did on this workspace); the planner
  // must never return such a path.
  const auto s = scenario::load_scenario(std::string(RP_SOURCE_DIR) + "/planner/bench/bench_1000x800.yaml");
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    auto p = params_of(s);
    p.seed = seed;
    const auto r = plan(s, "ompl:rrtconnect", p, 20000);
    expect_path_valid(s, r);
  }
}
