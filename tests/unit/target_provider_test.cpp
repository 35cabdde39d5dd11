// The controller's side of the robot conversation (Algorithm 4.4): what one
// request is answered, query by query.
#include "rigorpush/controller/target_provider.hpp"
#include "rigorpush/controller/task_list.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;

namespace {
const geom::Pose kPose{300, 300, 0};

// Three robots dealt (1 pusher, 2 left, 3 right), M at (300, 300) about to
// be pushed east, the reposition before the push under way since step 0.
struct World {
  scenario::Scenario scenario = fleet_scenario();
  Fleet fleet{scenario};
  PathMonitor monitor{build_tasks({{300, 300, 0}, {500, 300, 0}}), kRect, params(), monitor_params()};
  Navigator nav{{}, workspace()};
  TargetProvider provider{fleet, monitor, nav, 10.0, 15};
  Polygon placed = geom::transform(kRect, kPose);
  RobotPositions positions{{1, {200, 300}}, {2, {300, 400}}, {3, {300, 150}}};

  World() {
    for (std::uint16_t id : {std::uint16_t{1}, std::uint16_t{2}, std::uint16_t{3}}) fleet.register_robot(id);
    fleet.start(1);
    std::vector<RobotView> views;
    for (const auto& [id, p] : positions) views.push_back({id, *fleet.find(id)->specialty, p, false});
    monitor.update(0, kPose, {0, 0}, views);
  }
  Answer ask(std::uint16_t id, std::uint8_t queries, std::uint32_t step = 0, std::vector<PointType> targets = {},
             PointType visibility = PointType::PushRest) const {
    Query q;
    q.robot_id = id;
    q.step = step;
    q.queries = queries;
    q.position = positions.count(id) ? positions.at(id) : Vec2{0, 0};
    q.targets = std::move(targets);
    q.visibility_target = visibility;
    return provider.answer(q, placed, kPose, positions);
  }
};
}  // namespace

TEST(TargetProvider, AnUnknownOrUndealtRobotIsToldSo) {
  World w;
  EXPECT_EQ(w.ask(99, query::kTask).status, ReplyStatus::UnknownRobot);
  w.fleet.register_robot(7);  // after the start: dealt at once
  EXPECT_EQ(w.ask(7, query::kTask).status, ReplyStatus::Ok);
  scenario::Scenario s = fleet_scenario();
  Fleet waiting(s);
  waiting.register_robot(1);
  TargetProvider p(waiting, w.monitor, w.nav, 10.0);
  Query q;
  q.robot_id = 1;
  const Answer a = p.answer(q, w.placed, kPose, {});
  EXPECT_EQ(a.status, ReplyStatus::NotRegistered);
  EXPECT_FALSE(a.specialty.has_value());
}

TEST(TargetProvider, TheTaskIsTheMonitorsAndTheSpeedShareTheAskingRobots) {
  World w;
  const Answer a = w.ask(1, query::kTask);
  EXPECT_EQ(a.status, ReplyStatus::Ok);
  EXPECT_EQ(a.task_type, TaskType::Reposition);
  EXPECT_EQ(a.task_index, 0);
  EXPECT_EQ(a.subtask, SubTask::None);
  EXPECT_DOUBLE_EQ(a.speed_scale, 1.0);
  EXPECT_NEAR(a.axis_angle, 0.0, 1e-12) << "the next push's frame: east";
}

TEST(TargetProvider, EachRobotGetsItsOwnSlotOfAPoint) {
  World w;
  const Answer a = w.ask(2, query::kTargets, 0, {PointType::LeftRest, PointType::LeftBalance});
  ASSERT_EQ(a.points.size(), 2u);
  EXPECT_EQ(a.points[0].first, PointType::LeftRest);
  EXPECT_EQ(a.points[0].second, w.monitor.point_for(PointType::LeftRest, 2, Specialty::LeftAdjuster));
  EXPECT_NEAR(a.points[1].second.y(), 333.0, 1e-6) << "l_a on M's top edge";
}

TEST(TargetProvider, APointBehindMIsNotVisible) {
  World w;
  // Pusher 1 at (200, 300), west of M: p_u on the west edge is in view...
  EXPECT_TRUE(w.ask(1, query::kVisibility, 0, {}, PointType::PushBalance).visible);
  // ...the right adjuster south of M cannot see the top edge's l_a.
  EXPECT_FALSE(w.ask(3, query::kVisibility, 0, {}, PointType::LeftBalance).visible);
}

TEST(TargetProvider, TheRepositioningPathIsEmptyUntilTheRobotsTurnComes) {
  World w;
  w.positions[4] = {210, 335};  // a second pusher in robot 1's lane: it leaves after the push's one worker
  w.fleet.register_robot(4);
  std::vector<RobotView> views;
  for (const auto& [id, p] : w.positions) views.push_back({id, *w.fleet.find(id)->specialty, p, false});
  PathMonitor m(build_tasks({{300, 300, 0}, {500, 300, 0}}), kRect, params(), monitor_params());
  m.update(0, kPose, {0, 0}, views);
  TargetProvider p(w.fleet, m, w.nav, 10.0);
  auto path_of = [&](std::uint16_t id, std::uint32_t step) {
    Query q{id, step, query::kRepositionPath, w.positions.at(id), {}, PointType::PushRest};
    return p.answer(q, w.placed, kPose, w.positions).path;
  };
  ASSERT_EQ(*w.fleet.find(4)->specialty, Specialty::Pusher);
  EXPECT_FALSE(path_of(1, 0).empty()) << "the worker first";
  EXPECT_TRUE(path_of(4, 5).empty()) << "not its turn before 12 steps";
  ASSERT_FALSE(path_of(4, 12).empty());
  EXPECT_EQ(path_of(4, 12).back(), m.point_for(PointType::PushRest, 4, Specialty::Pusher));
  EXPECT_FALSE(path_of(2, 0).empty()) << "each team has its own queue";
}

TEST(TargetProvider, ARobotInTheWayHoldsTheRepositionBackButNotForEver) {
  World w;
  Query q{3, 0, query::kRepositionPath, w.positions.at(3), {}, PointType::RightBalance};
  q.visibility_target = PointType::PushBalance;
  const auto path = w.provider.answer(q, w.placed, kPose, w.positions).path;
  ASSERT_FALSE(path.empty());
  RobotPositions blocked = w.positions;
  blocked[9] = w.positions.at(3) + (path.front() - w.positions.at(3)).normalized() * 12.0;
  EXPECT_TRUE(w.provider.answer(q, w.placed, kPose, blocked).path.empty());
  q.step = static_cast<std::uint32_t>(TargetProvider::kWayWaitSteps);
  EXPECT_FALSE(w.provider.answer(q, w.placed, kPose, blocked).path.empty()) << "two may stand in each other's way";
}

TEST(TargetProvider, TheTeamTaxisOutOneByOneNearestMFirstToItsRestSlots) {
  World w;
  std::vector<std::pair<double, std::uint16_t>> by_distance;
  for (const auto& [id, m] : w.fleet.members()) by_distance.emplace_back((m.spawn - Vec2{300, 300}).norm(), id);
  std::sort(by_distance.begin(), by_distance.end());
  for (std::size_t order = 0; order < by_distance.size(); ++order) {
    const std::uint16_t id = by_distance[order].second;
    const auto step = static_cast<std::uint32_t>(15 * order);
    if (order > 0) {
      EXPECT_TRUE(w.ask(id, query::kTaxiPath, step - 1).path.empty()) << id;
    }
    const auto path = w.ask(id, query::kTaxiPath, step).path;
    ASSERT_FALSE(path.empty()) << id;
    // To its rest slot, or where the way enters the disk M sweeps turning
    // (kRect reaches 59.9 px; grown by the 14 px clearance).
    const Specialty s = *w.fleet.find(id)->specialty;
    const Vec2 slot = w.monitor.point_for(w.monitor.rest_point(s), id, s);
    const double rim = std::hypot(50.0, 33.0) + 14.0, off = (path.back() - Vec2{300, 300}).norm();
    if (path.back() != slot) {
      EXPECT_GE(off, rim - 1e-6) << id;
      EXPECT_LE(off, 1.01 * rim) << id;
      EXPECT_LT((slot - Vec2{300, 300}).norm(), rim) << id;
    }
  }
}

TEST(TargetProvider, TheCollisionCheckIsAnyOtherRobotWithinADiameter) {
  World w;
  EXPECT_FALSE(w.ask(1, query::kCollision).collision);
  w.positions[8] = w.positions.at(1) + Vec2{10.4, 0};
  EXPECT_TRUE(w.ask(1, query::kCollision).collision);
  w.positions[8] = w.positions.at(1) + Vec2{10.6, 0};
  EXPECT_FALSE(w.ask(1, query::kCollision).collision);
}

TEST(TargetProvider, ARobotTouchingMIsNeverToldToSpin) {
  // M spans x 250..350: robot 1 6 px off its left side, robot 2 10.4 px
  // behind it. Robot 1 touches M and would drive it like a wheel; robot 2
  // is 16.4 px out and slips past.
  World w;
  w.positions[1] = {244, 300};
  w.positions[2] = {233.6, 300};
  EXPECT_FALSE(w.ask(1, query::kCollision).collision);
  EXPECT_TRUE(w.ask(2, query::kCollision).collision);
}

TEST(TargetProvider, ARobotInThePushsWayLeavesAtOnceThroughAnotherInItsWay) {
  // A second pusher against M's front face (the push goes east): another
  // robot stands in its way out, yet it goes at once, for the push waits
  // for it. The same robot beside M, out of the push's way, waits for its
  // way to clear as every robot does.
  World w;
  w.fleet.register_robot(4);
  PathMonitor m(build_tasks({{300, 300, 0}, {500, 300, 0}}), kRect, params(), monitor_params());
  TargetProvider p(w.fleet, m, w.nav, 10.0);
  RobotPositions pos;
  auto place = [&](const Vec2& at, const Vec2& blocker) {
    pos = w.positions;
    pos[4] = at;
    pos[9] = blocker;
    std::vector<RobotView> views;
    for (const auto& [id, q] : pos) {
      if (const Member* mem = w.fleet.find(id); mem && mem->specialty) views.push_back({id, *mem->specialty, q, false});
    }
    m.update(0, kPose, {0, 0}, views);
  };
  auto path_of_4 = [&]() {
    Query q{4, 0, query::kRepositionPath, pos.at(4), {}, PointType::PushRest};
    return p.answer(q, w.placed, kPose, pos).path;
  };
  ASSERT_EQ(*w.fleet.find(4)->specialty, Specialty::Pusher);
  const Vec2 front{356, 300}, beside{300, 339};
  place(front, front + Vec2{11, 0});
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  ASSERT_TRUE(m.in_push_way(front));
  EXPECT_FALSE(path_of_4().empty()) << "in the way: it goes";
  place(beside, beside + Vec2{0, 11});
  ASSERT_FALSE(m.in_push_way(beside));
  EXPECT_TRUE(path_of_4().empty()) << "beside M: it waits for its way";
}

TEST(TargetProvider, ARobotStagedAheadTaxisRoundTheWayMGoes) {
  // 36 robots, a push north from (300, 300) then one east. A spare staged
  // ahead that is still to taxi from behind M goes to its slot at the
  // push's end round the way M goes, never across it: taxiing round only
  // where M stood, two were caught by M coming up the same way.
  scenario::Scenario sc = fleet_scenario();
  Fleet fleet{sc};
  for (std::uint16_t id = 1; id <= 36; ++id) fleet.register_robot(id);
  fleet.start(1);
  PathMonitor monitor{build_tasks({{300, 300, 0}, {300, 600, 0}, {600, 600, 0}}), kRect, params(), monitor_params()};
  Navigator nav{{}, workspace()};
  TargetProvider provider{fleet, monitor, nav, 10.0, 15};
  std::vector<RobotView> views;
  for (const auto& [id, m] : fleet.members()) views.push_back({id, *m.specialty, {30, 30}, false});
  monitor.update(0, kPose, {0, 0}, views);
  for (RobotView& r : views) r.position = monitor.point_for(monitor.rest_point(r.specialty), r.id, r.specialty);
  monitor.rank_teams(views);
  monitor.update(1, kPose, {0, 0}, views);
  ASSERT_EQ(monitor.task().type, TaskType::Push);
  const Polygon keep_out = monitor.staging_keep_out();
  const Polygon placed = geom::transform(kRect, kPose);
  int staged = 0;
  for (const RobotView& r : views) {
    if (!monitor.staged(r.id)) continue;
    ++staged;
    Query q;
    q.robot_id = r.id;
    q.step = 100000;
    q.queries = query::kTaxiPath;
    q.position = {300, 150};  // behind M: the straight way north runs up M's
    RobotPositions none;
    const auto path = provider.answer(q, placed, kPose, none).path;
    ASSERT_FALSE(path.empty()) << r.id;
    EXPECT_EQ(path.back(), *monitor.staged(r.id)) << "to its staged slot";
    Vec2 prev = q.position;
    for (const Vec2& w : path) {
      for (double u = 0.0; u <= 1.0; u += 0.01) {
        EXPECT_FALSE(geom::point_strictly_in_convex(prev + (w - prev) * u, keep_out, 0.5))
            << "robot " << r.id << " crosses the way at " << (prev + (w - prev) * u).transpose();
      }
      prev = w;
    }
  }
  EXPECT_GT(staged, 0);
}

TEST(TargetProvider, APushsSpareFarAheadGoesRoundWhereMIsAboutToGo) {
  // The reposition before a push east from (300, 300) to (500, 300); a
  // left adjuster's spare 350 px ahead of M and right of its way, beyond
  // the lanes. A taxi would see only the disk M sweeps turning where it
  // stands and run straight across the band M is about to sweep; its way
  // goes round that band instead.
  scenario::Scenario sc = fleet_scenario();
  Fleet fleet{sc};
  for (std::uint16_t id = 1; id <= 6; ++id) fleet.register_robot(id);
  fleet.start(1);
  PathMonitor monitor{build_tasks({{300, 300, 0}, {500, 300, 0}}), kRect, params(), monitor_params()};
  Navigator nav{{}, workspace()};
  TargetProvider provider{fleet, monitor, nav, 10.0, 15};
  const Vec2 at{650, 250};
  std::vector<RobotView> views;
  RobotPositions positions;
  for (const auto& [id, m] : fleet.members()) {
    views.push_back({id, *m.specialty, at, false});
    positions[id] = at;
  }
  monitor.update(0, kPose, {0, 0}, views);
  const Polygon placed = geom::transform(kRect, kPose);
  const Polygon keep_out = monitor.staging_keep_out();
  int checked = 0;
  for (const auto& [id, m] : fleet.members()) {
    if (*m.specialty != Specialty::LeftAdjuster || !monitor.push_spare(id, *m.specialty)) continue;
    const Vec2 slot = monitor.point_for(PointType::LeftRest, id, *m.specialty);
    ASSERT_TRUE(geom::segment_intersects_convex(at, slot, keep_out)) << "the straight way crosses M's way";
    Query q;
    q.robot_id = id;
    q.queries = query::kRepositionPath;
    q.step = kNoStep;  // its turn come
    q.position = at;
    q.visibility_target = PointType::LeftRest;
    const auto path = provider.answer(q, placed, kPose, positions).path;
    ASSERT_FALSE(path.empty());
    EXPECT_LT((path.back() - slot).norm(), 1e-6);
    Vec2 from = at;
    for (const Vec2& w : path) {
      EXPECT_FALSE(geom::segment_crosses_interior(from, w, keep_out, 1e-3))
          << "robot " << id << ": (" << from.transpose() << ") -> (" << w.transpose() << ")";
      from = w;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}
