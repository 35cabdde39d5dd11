// The path monitor of Algorithm 4.2 with 4.5 and 4.6.
#include "rigorpush/controller/path_monitor.hpp"
#include "rigorpush/controller/task_list.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

namespace {
// A monitor on `path` (a push from the origin to (100, 0), then a rotation
// there) brought to the rotation's start.
PathMonitor at_rotation(const std::vector<geom::Pose>& path, const MonitorParams& mp = monitor_params()) {
  PathMonitor m(build_tasks(path), kRect, params(), mp);
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {100, 0, 0}, {0, 0}, {});
  return m;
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

TEST(PathMonitor, TheLastPushEndsWithCWithinTheGoalsToleranceThoughOffTheLine) {
  // At the goal with C 0.54 px off the line (align_epsilon 0.5): within the
  // goal's 0.71 px it is done (a heavy M's adjusters may not slide it at
  // rest); 0.8 px off, it still waits for the adjusters.
  auto at_goal = [](double lateral) {
    PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
    m.update(0, {0, 0, 0}, {0, 0}, {});
    m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, {99.6, lateral, 0}, {0, 0}, {});
    return m.settling() || m.finished();
  };
  ASSERT_LE(monitor_params().final_tolerance, 0.71 + 1e-9);
  EXPECT_TRUE(at_goal(0.3));
  EXPECT_TRUE(at_goal(0.54));
  EXPECT_FALSE(at_goal(0.8));
}

TEST(PathMonitor, PusherSlowsNearTheSegmentEnd) {
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {10, 0, 0}, {0, 0}, {});
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::Pusher), top_cruise_share());  // cruise: a light M's pusher has the force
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

TEST(PathMonitor, APushCruisesAtWhatItsWorkersForceAllows) {
  // One pusher of 10 N against 5 N of friction on 18 kg: 5 N over 0.1 m
  // take M to 0.236 m/s, 0.47 of MAX_SPEED, not the top cruise.
  MonitorParams heavy = monitor_params();
  heavy.force.slide = 5.0;
  heavy.force.per_pusher = 10.0;
  heavy.force.mass = 18.0;
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), heavy);
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {10, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  ASSERT_EQ(m.task().type, TaskType::Push);
  EXPECT_NEAR(m.speed_scale(Specialty::Pusher), std::sqrt(2.0 * 0.1 * 5.0 / 18.0) / 0.5, 1e-9);
  EXPECT_NEAR(m.speed_scale(Specialty::Pusher), cruise_share(heavy.force, 1), 1e-12);
}

TEST(PathMonitor, AHeavyMsPushersKeepItMovingWhileASideTooWeakToSlideItRealigns) {
  // One adjuster a side, 9.8 N against 53 N of friction: at rest it never
  // slides M sideways, so the pushers never stand still for it, and the
  // last push ends within three quarters of the final-error bound (0.9 px
  // on this 120-px box) where a light M's waits for C to come within ε.
  MonitorParams heavy = monitor_params();
  heavy.force.slide = 53.0;
  heavy.force.per_pusher = 9.8;
  heavy.force.mass = 18.0;
  auto drifted = [](const MonitorParams& mp, double lateral) {
    auto m = std::make_unique<PathMonitor>(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), mp);
    m->update(0, {0, 0, 0}, {0, 0}, {});
    m->update(1, {0, 0, 0}, {0, 0}, robots_at(m->stabilizer()));
    m->update(2, {90, lateral, 0}, {0, 0}, {});
    return m;
  };
  auto light = drifted(monitor_params(), 1.6);
  ASSERT_EQ(light->subtask(), SubTask::DriftedLeft);
  EXPECT_DOUBLE_EQ(light->speed_scale(Specialty::Pusher), 0.0) << "beyond 3ε the adjuster slides M alone";
  auto weak = drifted(heavy, 1.6);
  ASSERT_EQ(weak->subtask(), SubTask::DriftedLeft);
  EXPECT_DOUBLE_EQ(weak->speed_scale(Specialty::Pusher), 0.1) << "the slowest push, never standing";
  auto at_goal = [](const MonitorParams& mp, double lateral) {
    PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), mp);
    m.update(0, {0, 0, 0}, {0, 0}, {});
    m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, {99.6, lateral, 0}, {0, 0}, {});
    m.update(3, {99.6, lateral, 0}, {0, 0}, {});
    return m.settling() || m.finished();
  };
  ASSERT_NEAR(monitor_params().final_window, 0.9, 1e-9);
  EXPECT_FALSE(at_goal(monitor_params(), 0.8));
  EXPECT_TRUE(at_goal(heavy, 0.8)) << "0.89 px off the goal";
  EXPECT_FALSE(at_goal(heavy, 0.9)) << "0.98 px: past the window";
}

TEST(PathMonitor, AnEdgeSquareWithinTheHeadingToleranceDoesNotHoldThePushers) {
  // M tilted 0.3° (within the 0.5° reorientation threshold): its left side
  // leans back along the push by sin 0.3°, which is square. The pushers
  // ease off with the drift as for a square side instead of standing.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {90, 0.7, -0.3 * geom::kPi / 180.0}, {0, 0}, {});
  ASSERT_EQ(m.subtask(), SubTask::DriftedLeft);
  EXPECT_NEAR(m.speed_scale(Specialty::Pusher), 0.3 * 0.8, 1e-9);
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

TEST(PathMonitor, TeamsGoRoundMOneByOneInALaneWorkersFirstThenOutermost) {
  // Three pushers in a row 5 px behind M, a fourth 60 px behind, and a
  // left adjuster. The row shares M's innermost lane: it sets off one
  // member every reposition_interval_steps, the push's worker first (a
  // light M's one pusher: rank 0, robot 1), then outermost first (the
  // inner ones would otherwise be squeezed into M by those passing). The
  // fourth goes round in a lane of its own at once.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  const std::vector<RobotView> robots{{1, Specialty::Pusher, {-55, 0}, false},
                                      {2, Specialty::Pusher, {-55, 12}, false},
                                      {3, Specialty::Pusher, {-56, -12}, false},
                                      {5, Specialty::Pusher, {-110, 0}, false},
                                      {4, Specialty::LeftAdjuster, {0, 40}, false}};
  m.update(10, {0, 0, 0}, {0, 0}, robots);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  ASSERT_TRUE(m.works_next(robots[0]));
  ASSERT_FALSE(m.works_next(robots[2]));
  const int every = monitor_params().reposition_interval_steps;
  EXPECT_EQ(m.steps_since_turn(1, 10), 0) << "the worker first";
  EXPECT_EQ(m.steps_since_turn(3, 10), -every) << "then the outermost";
  EXPECT_EQ(m.steps_since_turn(2, 10), -2 * every);
  EXPECT_EQ(m.steps_since_turn(5, 10), 0) << "a lane of its own";
  EXPECT_EQ(m.steps_since_turn(4, 10), 0);                         // first of its own team
  EXPECT_EQ(m.steps_since_turn(99, 10), PathMonitor::kLongSince);  // not in this reposition
  EXPECT_FALSE(m.reposition_released(2, 10 + 2 * every - 1));
  EXPECT_TRUE(m.reposition_released(2, 10 + 2 * every));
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
  MonitorParams mp = monitor_params();
  mp.rotation_end_offset = 5.0;  // the rotation itself lets C end 2 px off
  for (const double off : {2.0, 0.5}) {
    SCOPED_TRACE(off);
    PathMonitor m(build_tasks(path), kRect, params(), mp);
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

TEST(PathMonitor, AReorientationsCoupleMayNotSlideMBackDownItsSegment) {
  // The triangle's side edges both lean back: its couple pushes M back
  // along -x as it turns it. Slid 4 px back from the furthest point reached,
  // both sides stop (1.4 px along each push is past the 1 px stop), as they
  // would for a drift off the line.
  const Polygon tri{{-40, -45}, {80, 0}, {-40, 45}};
  PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), tri, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {50, 0, geom::deg_to_rad(2.0)}, {0, 0}, {});
  ASSERT_EQ(m.subtask(), SubTask::TurnedCcw);
  const std::uint32_t manned = 2 + PathMonitor::kMannedTimeoutSteps;
  for (std::uint32_t k = 3; k <= manned; ++k) m.update(k, {50, 0, geom::deg_to_rad(2.0)}, {0, 0}, {});
  EXPECT_GT(m.speed_scale(Specialty::LeftAdjuster), 0.0);
  EXPECT_GT(m.speed_scale(Specialty::RightAdjuster), 0.0);
  m.update(manned + 1, {46, 0, geom::deg_to_rad(1.9)}, {0, 0}, {});
  ASSERT_EQ(m.subtask(), SubTask::TurnedCcw);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::LeftAdjuster), 0.0);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::RightAdjuster), 0.0);
}

// A generated 10-gon's final re-centre, pushed west-north-west at -159.8°,
// turned 2° counter-clockwise at step 2 (TurnedCcw): its left edge's foot
// lies off its middle, so its clockwise point is clamped onto the
// counter-clockwise side of it.
struct HullRecentre {
  static geom::Pose turned() {
    const Vec2 dir = Vec2{-0.966, 0.257}.normalized();
    return {10 * dir.x(), 10 * dir.y(), heading() + geom::deg_to_rad(2.0)};
  }
  static double heading() { return geom::deg_to_rad(-159.8); }
  static PathMonitor monitor() {
    const Polygon hull{{33.98, -87.39}, {49.18, -41.05}, {36.3, 46.25}, {29.37, 74.7}, {11.33, 83.68},
                       {-29.4, 81.27}, {-50.19, 55.73}, {-35.58, -66.83}, {-23.61, -71.5}, {18.81, -86.81}};
    const Vec2 dir = Vec2{-0.966, 0.257}.normalized();
    PathMonitor m(build_tasks({{0, 0, heading()}, {100 * dir.x(), 100 * dir.y(), heading()}}), hull, params(),
                  monitor_params());
    m.update(0, {0, 0, heading()}, {0, 0}, {});
    m.update(1, {0, 0, heading()}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, turned(), {0, 0}, {});
    return m;
  }
};

TEST(PathMonitor, ACoupleSideThatWouldTurnMTheWrongWayStands) {
  // Reorienting M clockwise, the left side would turn it further off; only
  // the right side pushes.
  PathMonitor m = HullRecentre::monitor();
  ASSERT_EQ(m.subtask(), SubTask::TurnedCcw);
  const std::uint32_t manned = 2 + PathMonitor::kMannedTimeoutSteps;
  for (std::uint32_t k = 3; k <= manned; ++k) m.update(k, HullRecentre::turned(), {0, 0}, {});
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::LeftAdjuster), 0.0);
  EXPECT_GT(m.speed_scale(Specialty::RightAdjuster), 0.0);
}

TEST(PathMonitor, ACoupleWhoseOtherSideStandsIsMannedByTheSideThatTurns) {
  // The left side stands, so the right side, at its point, starts turning M
  // at once instead of waiting the manning timeout for a side that will
  // never come.
  PathMonitor m = HullRecentre::monitor();
  ASSERT_EQ(m.subtask(), SubTask::TurnedCcw);
  const RobotView right{3, Specialty::RightAdjuster, m.point_for(PointType::RightRotCw, 3, Specialty::RightAdjuster),
                        false};
  const RobotView left{2, Specialty::LeftAdjuster, {-400, 0}, false};
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::RightAdjuster, right), 0.0);  // not manned yet: it waits
  m.update(3, HullRecentre::turned(), {0, 0}, {right, left});
  EXPECT_GT(m.speed_scale(Specialty::RightAdjuster, right), 0.0);
  EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::LeftAdjuster, left), 0.0);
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

TEST(PathMonitor, PushersStandWhileARealignmentPushesMBackIntoThem) {
  // The triangle's side edges' inward normals lean back (-x): a realignment
  // there presses M into the pushers, who stand once the correcting
  // adjuster is at its point; while it is still on its way they go on
  // (standing then, exp3's third push stood still for every one of its
  // adjuster's trips from the rest slot: 1662 steps for 189 px at 3
  // robots). A rectangle's side push is square to the path: its pushers
  // ease on as the drift says.
  const Polygon tri{{-40, -45}, {80, 0}, {-40, 45}};
  for (const bool triangle : {true, false}) {
    SCOPED_TRACE(triangle ? "triangle" : "rectangle");
    PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), triangle ? tri : kRect, params(), monitor_params());
    m.update(0, {0, 0, 0}, {0, 0}, {});
    m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, {50, 0.7, 0}, {0, 0}, robots_at(m.stabilizer()));
    ASSERT_EQ(m.subtask(), SubTask::DriftedLeft);
    EXPECT_GT(m.speed_scale(Specialty::Pusher), 0.0) << "the adjuster is still at its rest slot";
    std::vector<RobotView> at_m = robots_at(m.stabilizer());
    at_m[1].position = m.point_for(PointType::LeftBalance, 2, Specialty::LeftAdjuster);
    m.update(3, {50, 0.7, 0}, {0, 0}, at_m);
    ASSERT_EQ(m.subtask(), SubTask::DriftedLeft);
    if (triangle) {
      EXPECT_DOUBLE_EQ(m.speed_scale(Specialty::Pusher), 0.0);
    } else {
      EXPECT_GT(m.speed_scale(Specialty::Pusher), 0.0);
    }
    EXPECT_GT(m.speed_scale(Specialty::LeftAdjuster), 0.0);
  }
}

TEST(PathMonitor, ThroughARotationThoseStandingByWaitBeyondMsSweep) {
  // kRect reaches 59.9 px from C. A rest slot 2.5 diameters off an edge's
  // middle is nearer than that on its long sides. In the reposition before
  // a rotation and in the rotation, those standing by wait on the ray from
  // C through their slot, at the sweep plus 1.4 diameters (73.9 px) if
  // nearer; points on M stay where they are, and so do rest slots in a push.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 1.0}};
  PathMonitor m(build_tasks(path), kRect, params(), monitor_params());
  const double rim = std::hypot(50.0, 33.0) + 14.0;
  m.update(0, {0, 0, 0}, {0, 0}, {});
  ASSERT_EQ(m.frame_task().type, TaskType::Push);
  for (PointType t : {PointType::LeftRest, PointType::RightRest, PointType::PushRest}) {
    EXPECT_EQ(m.point_for(t, 1, Specialty::LeftAdjuster), formation_point(m.stabilizer(), t, TeamSlot{}, 10.0));
  }
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {100, 0, 0}, {0, 0}, {});
  ASSERT_EQ(m.frame_task().type, TaskType::Rotate);
  const Vec2 c{100, 0};
  bool moved = false;
  for (const auto& [t, s] : {std::pair{PointType::LeftRest, Specialty::LeftAdjuster},
                             std::pair{PointType::RightRest, Specialty::RightAdjuster},
                             std::pair{PointType::PushRest, Specialty::Pusher}}) {
    const Vec2 slot = formation_point(m.stabilizer(), t, TeamSlot{}, 10.0);
    const Vec2 rest = m.point_for(t, 1, s);
    EXPECT_NEAR((rest - c).norm(), std::max(rim, (slot - c).norm()), 1e-6);
    EXPECT_NEAR(geom::cross((rest - c).normalized(), (slot - c).normalized()), 0.0, 1e-9);
    moved = moved || (rest - slot).norm() > 1.0;
  }
  EXPECT_TRUE(moved);
  const Vec2 balance = m.point_for(PointType::LeftBalance, 1, Specialty::LeftAdjuster);
  EXPECT_EQ(balance, formation_point(m.stabilizer(), PointType::LeftBalance, TeamSlot{}, 10.0));
}

TEST(PathMonitor, ThroughARotationASpareMemberOnlyStepsClearOfTheSweep) {
  // Eight left adjusters: the couple needs its first column, the others
  // stand by. One standing by inside the sweep steps straight out to its
  // edge (73.9 px from C); one already clear of it and within the lanes
  // (121.9 px) stays where it is; one farther out (taxiing in) goes on to
  // its slot. The
  // couple's own members keep their slots.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 1.0}};
  PathMonitor m(build_tasks(path), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  const Vec2 c{100, 0};
  const double rim = std::hypot(50.0, 33.0) + 14.0;
  std::vector<RobotView> team{{1, Specialty::Pusher, {-100, 0}, false}, {2, Specialty::RightAdjuster, {100, -200}, false}};
  const std::vector<Vec2> at{{130, 40}, {60, 40}, {70, 45}, {140, 45}, {100, 45}, {100, 50}, {95, 76}, {100, 400}};
  for (std::size_t i = 0; i < at.size(); ++i) {
    team.push_back({static_cast<std::uint16_t>(11 + i), Specialty::LeftAdjuster, at[i], false});
  }
  m.update(2, {100, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.frame_task().type, TaskType::Rotate);
  const PointType couple = couple_point_of(Specialty::LeftAdjuster, true);
  int spares = 0, members = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    SCOPED_TRACE(i);
    const auto id = static_cast<std::uint16_t>(11 + i);
    const TeamSlot sl = m.slot(id, Specialty::LeftAdjuster);
    const Vec2 rest = m.point_for(PointType::LeftRest, id, Specialty::LeftAdjuster);
    const Vec2 slot = formation_point(m.stabilizer(), PointType::LeftRest, sl, 10.0);
    const Vec2 beyond = c + (slot - c).normalized() * std::max(rim, (slot - c).norm());
    if (!formation_standby(m.stabilizer(), couple, sl, 10.0)) {
      ++members;
      EXPECT_NEAR((rest - beyond).norm(), 0.0, 1e-6);
      continue;
    }
    const double here = (at[i] - c).norm();
    const double lanes = std::max((slot - c).norm(), std::hypot(50.0, 33.0) + 62.0);
    const int kind = here < rim ? 0 : here <= lanes ? 1 : 2;
    const Vec2 want = kind == 0 ? Vec2(c + (at[i] - c) / here * rim) : kind == 1 ? at[i] : beyond;
    EXPECT_NEAR((rest - want).norm(), 0.0, 1e-6);
    spares |= 1 << kind;
  }
  EXPECT_GT(members, 0);
  EXPECT_EQ(spares, 7) << "each case met: inside, clear, beyond its slot";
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
  // The re-centres overrun in turn, 3.5 px each way: each is followed by
  // another, up to three in all.
  std::uint32_t step = 3;
  geom::Pose at{103, 0.2, 0};
  for (const double x : {96.5, 103.5, 96.5}) {
    m.update(step++, at, {0, 0}, robots_at(m.stabilizer()));
    ASSERT_EQ(m.task().type, TaskType::Push);
    at = {x, 0, 0};
    m.update(step++, at, {0, 0}, far);
  }
  EXPECT_EQ(m.task_count(), 8u);
  EXPECT_GE(m.task_index(), m.task_count()) << "no fourth: done, C left where it is";
}

TEST(PathMonitor, ATriangleTurnsOnAVertexCoupleThatTakesADriftBackItself) {
  // A triangle pointing along the frame: its left and right edges' inward
  // normals both lean back (-x), and on them a couple could not take back a
  // drift that way (both its pushes carry C further). Its vertex couple
  // pushes along one normal and its opposite: C drifted 5 px back (half the
  // recentre threshold) is the couple's own to take back; the side whose
  // push carries C further eases off, the other pushes on.
  const Polygon tri{{-40, -45}, {80, 0}, {-40, 45}};
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}};
  PathMonitor m(build_tasks(path), tri, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  m.update(2, {100, 0, 0}, {0, 0}, {});
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  m.update(3, {95, 0, 0.1}, {0, 0}, {});
  ASSERT_TRUE(m.stabilizer().vertex_couple());
  EXPECT_EQ(m.subtask(), SubTask::None);
  const PointType l = couple_point_of(Specialty::LeftAdjuster, true);
  const PointType r = couple_point_of(Specialty::RightAdjuster, true);
  const std::vector<RobotView> couple{{2, Specialty::LeftAdjuster, m.point_for(l, 2, Specialty::LeftAdjuster), false},
                                      {3, Specialty::RightAdjuster, m.point_for(r, 3, Specialty::RightAdjuster), false}};
  m.update(4, {95, 0, 0.1}, {0, 0}, couple);
  const Vec2 back{-1, 0};
  const bool left_carries = back.dot(-m.stabilizer().world_normal(l)) > 0.0;
  const double carrier = m.speed_scale(left_carries ? Specialty::LeftAdjuster : Specialty::RightAdjuster,
                                       couple[left_carries ? 0 : 1]);
  const double other = m.speed_scale(left_carries ? Specialty::RightAdjuster : Specialty::LeftAdjuster,
                                     couple[left_carries ? 1 : 0]);
  EXPECT_LT(carrier, other);
  EXPECT_GT(other, 0.0);
  // Beyond the threshold the temporary push takes it, as on any shape.
  m.update(5, {89, 0, 0.1}, {0, 0}, couple);
  EXPECT_EQ(m.subtask(), SubTask::TemporaryPush);
}

TEST(PathMonitor, ATemporaryPushIsSquareToTheEdgeNearestTheWayAndOnlyNearsPi) {
  // The generated obtuse triangle at 48 robots, at 122.4° and 8.3 px off
  // p_i towards its obtuse corner: no edge's normal lies within 60° of the
  // way. Pushed along the way itself, its long edge carried C 27 px off.
  // The square push nearest the way (75° off) takes C to p_i's foot on it;
  // from there the next leg is square to another edge; every leg leaves C
  // nearer p_i.
  const Polygon obtuse{{-8, -17.97}, {44.07, -17.97}, {-36.07, 35.94}};
  const double theta = geom::deg_to_rad(122.39);
  const Vec2 p_i{290, 110};
  auto is_square = [&](const Vec2& axis) {
    const Vec2 body = geom::rotate(axis, -theta);
    for (std::size_t i = 0; i < obtuse.size(); ++i) {
      const Vec2 e = obtuse[(i + 1) % obtuse.size()] - obtuse[i];
      if (body.dot(Vec2{-e.y(), e.x()}.normalized()) > 1.0 - 1e-9) return true;
    }
    return false;
  };
  Vec2 c{287.74, 101.98};
  double off = (p_i - c).norm();
  for (int leg_no = 0; leg_no < 6; ++leg_no) {
    SCOPED_TRACE(leg_no);
    const TemporaryLeg leg = temporary_leg(obtuse, {c.x(), c.y(), theta}, p_i, 10.0);
    EXPECT_EQ(leg.target, p_i);
    EXPECT_TRUE(is_square(leg.axis));
    ASSERT_GT(leg.axis.dot(p_i - c), 0.0);
    c += leg.axis * leg.axis.dot(p_i - c);  // to the foot
    EXPECT_LT((p_i - c).norm(), off);
    off = (p_i - c).norm();
  }
  EXPECT_LT(off, 0.6 * 8.33);  // slowly: 8.33 -> 4.22 px in six legs
}

TEST(PathMonitor, ATemporaryLegThatWouldEndAsItStartsGoesAlongTheWay) {
  // A square's inward normals lie 40° and 50° off a way to p_i at 40°.
  const Polygon square{{-50, -50}, {50, -50}, {50, 50}, {-50, 50}};
  const Vec2 dir{std::cos(geom::deg_to_rad(40.0)), std::sin(geom::deg_to_rad(40.0))};
  const Vec2 p_i{500, 500};
  // 10 px off: the square push nearest the way gains 7.7 px.
  const TemporaryLeg far = temporary_leg(square, {500 - 10 * dir.x(), 500 - 10 * dir.y(), 0.0}, p_i, 10.0, 0.5);
  EXPECT_NEAR(far.axis.x(), 1.0, 1e-9);
  // 0.6 px off it would gain 0.46 px, less than the push's end tolerance.
  const TemporaryLeg near = temporary_leg(square, {500 - 0.6 * dir.x(), 500 - 0.6 * dir.y(), 0.0}, p_i, 10.0, 0.5);
  EXPECT_NEAR(near.axis.dot(dir), 1.0, 1e-9);
  EXPECT_EQ(near.target, p_i);
  EXPECT_TRUE(far.square);
  EXPECT_FALSE(near.square);
}

TEST(PathMonitor, ARotationAtItsHeadingEndsOffCentreOnlyWhereNoSquarePushCouldGain) {
  // kRect at its target heading, C 0.6 px off p_i, beyond an end offset of
  // 0.4 px: along its long axis a square push takes it back; 40° off both
  // normals none gains the 0.5 px a push needs, and pushing along the way
  // meets an edge obliquely. The next push's realignment is left with it.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}, {100, 100, 0.5}};
  MonitorParams mp = monitor_params();
  mp.rotation_end_offset = 0.4;
  for (const double deg : {0.0, 40.0}) {
    SCOPED_TRACE(deg);
    PathMonitor m(build_tasks(path), kRect, params(), mp);
    m.update(0, {0, 0, 0}, {0, 0}, {});
    m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
    m.update(2, {100, 0, 0}, {0, 0}, {});
    ASSERT_EQ(m.task().type, TaskType::Rotate);
    const std::size_t rotation = m.task_index();
    const double a = geom::deg_to_rad(deg) + 0.5 + geom::kPi;
    const Vec2 c = Vec2{100, 0} + 0.6 * Vec2{std::cos(a), std::sin(a)};
    m.update(3, {c.x(), c.y(), 0.5}, {0, 0}, {});
    m.update(4, {c.x(), c.y(), 0.5}, {0, 0}, {});
    if (deg == 0.0) {
      EXPECT_EQ(m.subtask(), SubTask::TemporaryPush);
      EXPECT_EQ(m.task_index(), rotation);
    } else {
      EXPECT_NE(m.task_index(), rotation);
    }
  }
}

TEST(PathMonitor, ARotationAtItsHeadingButOffCentreTakesTheOffsetBackFirst) {
  // The next push would start as far off its line as C is off p_i.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}, {100, 100, 0.5}};
  PathMonitor m = at_rotation(path);
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  const std::size_t rotation = m.task_index();
  m.update(3, {101.5, 0, 0.5}, {0, 0}, {});
  EXPECT_EQ(m.task_index(), rotation) << "1.5 px off: not done";
  EXPECT_EQ(m.subtask(), SubTask::TemporaryPush);
  m.update(4, {100.2, 0, 0.5}, {0, 0}, {});  // the temporary push ends
  EXPECT_EQ(m.subtask(), SubTask::None);
  m.update(5, {100.2, 0, 0.5}, {0, 0}, {});
  EXPECT_NE(m.task_index(), rotation) << "back within the end offset";
}

TEST(PathMonitor, AReissuedTaskRepositionsFirstAndAReplanReplacesTheRest) {
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}};
  PathMonitor m(build_tasks(path), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  ASSERT_EQ(m.task().type, TaskType::Push);
  const std::size_t n = m.task_count();
  m.reissue_task(2, {});
  EXPECT_EQ(m.task_count(), n + 1);
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  EXPECT_EQ(m.frame_task().type, TaskType::Push);
  const std::vector<RobotView> far{{1, Specialty::Pusher, {-500, 0}, false}};
  m.update(3, {40, 0, 0}, {0, 0}, far);  // M stalled 40 px along; the teams not back yet
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  m.update(4, {40, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  EXPECT_EQ(m.task().type, TaskType::Push) << "the same push again";
  EXPECT_NEAR(m.task().to.x(), 100.0, 1e-9);
  m.replace_rest(build_tasks({{40, 0, 0}, {40, 100, 0}, {100, 100, 0}}), 5, {});
  EXPECT_EQ(m.task().type, TaskType::Reposition);
  EXPECT_NEAR(m.frame_task().axis.y(), 1.0, 1e-12) << "the new plan's first push, north";
  EXPECT_FALSE(m.stalled());
}

TEST(PathMonitor, ARotationThatWentTheWrongWayIsNotDone) {
  // Planned: clockwise 60° from 0 to -60°. M turned counter-clockwise to
  // +120° instead: the wrapped error reads 180° "past" the target, which
  // must not count as an overshoot.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, -geom::kPi / 3}};
  PathMonitor m = at_rotation(path);
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  m.update(3, {100, 0, 2 * geom::kPi / 3}, {0, 0}, {});
  EXPECT_EQ(m.task().type, TaskType::Rotate);
  m.update(4, {100, 0, -geom::kPi / 3 - 0.05}, {0, 0}, {});  // a small overshoot is done
  EXPECT_GE(m.task_index(), 4u);
}

TEST(PathMonitor, ALastRotationRunPastItsTargetIsTurnedBackInPlace) {
  // Clockwise to -60°, ended 1.5° past it with C on the goal: a reposition
  // and a counter-clockwise turn back to -60° about the goal follow, in the
  // frame the robots stood in, turned with M.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, -geom::kPi / 3}};
  PathMonitor m = at_rotation(path);
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  ASSERT_EQ(m.task_count(), 4u);
  const double past = geom::deg_to_rad(1.5);
  // A couple's side far off: the turn waits for it (a pusher so far off
  // stands by outside the sweep and is not waited for).
  const std::vector<RobotView> far{{1, Specialty::LeftAdjuster, {-500, 0}, false}};
  m.update(3, {100, 0, -geom::kPi / 3 - past}, {0, 0}, far);
  ASSERT_EQ(m.task_count(), 6u);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  const Task& turn = m.frame_task();
  ASSERT_EQ(turn.type, TaskType::Rotate);
  EXPECT_EQ(turn.rotation_dir, 1);
  EXPECT_NEAR(turn.target_theta, -geom::kPi / 3, 1e-12);
  EXPECT_NEAR((turn.from - Vec2(100, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(turn.axis.x(), std::cos(-geom::kPi / 3 - past), 1e-12);
  EXPECT_NEAR(turn.axis.y(), std::sin(-geom::kPi / 3 - past), 1e-12);
  // Turned back within the tolerance: the run settles, nothing more added.
  std::vector<RobotView> ready;
  for (const RobotView& r : robots_at(m.stabilizer())) {
    ready.push_back({r.id, r.specialty, m.point_for(m.rest_point(r.specialty), r.id, r.specialty), false});
  }
  m.update(4, {100, 0, -geom::kPi / 3 - past}, {0, 0}, ready);
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  m.update(5, {100, 0, -geom::kPi / 3 - 0.001}, {0, 0}, far);
  EXPECT_TRUE(m.settling() || m.finished());
  EXPECT_EQ(m.task_count(), 6u);
}

TEST(PathMonitor, ARotationStillSpinningPastItsTargetEndsOnlyOnceAtRest) {
  // At its target heading but spinning on at 0.5 rad/s against a floor that
  // stops it at 2 rad/s² (it would coast 3.6° further): not done until it
  // comes to rest; a spin that ends within the tolerance is done at once.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}, {200, 0, 0.5}};
  MonitorParams mp = monitor_params();
  mp.spin_decel = 2.0;
  PathMonitor m = at_rotation(path, mp);
  ASSERT_EQ(m.task().type, TaskType::Rotate);
  const std::vector<RobotView> far{{1, Specialty::Pusher, {-500, 0}, false}};
  m.update(3, {100, 0, 0.5}, {0, 0}, far, 0.5);
  EXPECT_EQ(m.task().type, TaskType::Rotate);
  m.update(4, {100, 0, 0.56}, {0, 0}, far, 0.0);
  EXPECT_NE(m.task().type, TaskType::Rotate);
  PathMonitor slow = at_rotation(path, mp);
  slow.update(3, {100, 0, 0.5}, {0, 0}, far, 0.1);  // coasts 0.14°
  EXPECT_NE(slow.task().type, TaskType::Rotate);
}

TEST(PathMonitor, APushsSparePushersStandByAtTheirRestSlots) {
  // 12 pushers on kRect's 66-px back edge: one row of 5 columns gives a
  // light M (one pusher's force) all the push it needs; the 7 behind are
  // spares, sent to their rest slots, told to stand by, and not waited for.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  std::vector<RobotView> team;
  for (std::uint16_t id = 1; id <= 12; ++id) team.push_back({id, Specialty::Pusher, {-500, 0}, false});
  m.update(0, {0, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  EXPECT_FALSE(m.push_spare(1, Specialty::Pusher));
  EXPECT_TRUE(m.push_spare(12, Specialty::Pusher));
  EXPECT_TRUE(m.standing_by(12, Specialty::Pusher));
  EXPECT_FALSE(m.standing_by(1, Specialty::Pusher));
  EXPECT_EQ(m.point_for(PointType::PushBalance, 12, Specialty::Pusher),
            m.point_for(PointType::PushRest, 12, Specialty::Pusher));
  EXPECT_NE(m.point_for(PointType::PushBalance, 1, Specialty::Pusher),
            m.point_for(PointType::PushRest, 1, Specialty::Pusher));
  EXPECT_FALSE(m.works_next(team[11])) << "a spare is not waited for";
  EXPECT_TRUE(m.works_next(team[0]));
  MonitorParams heavy = monitor_params();
  heavy.force.cruise_pushers = 7;  // two whole rows of 5
  PathMonitor h(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), heavy);
  h.update(0, {0, 0, 0}, {0, 0}, team);
  EXPECT_FALSE(h.push_spare(9, Specialty::Pusher));
  EXPECT_TRUE(h.push_spare(12, Specialty::Pusher));
}

TEST(PathMonitor, AHeavyPushsWorkersTakeTheColumnsInTheOrderTheyStandAcross) {
  // Five pushers of a heavy M (five a row on kRect's 66-px back edge) wait
  // in rest rows of four: the fifth stands behind the first. Ranked as
  // their rest slots, the fifth would walk to the outermost column across
  // the third's way; at the push's start the columns go in the order the
  // workers stand across the push, so no two cross.
  MonitorParams heavy = monitor_params();
  heavy.force.cruise_pushers = 5;
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), heavy);
  std::vector<RobotView> team;
  for (std::uint16_t id = 1; id <= 5; ++id) team.push_back({id, Specialty::Pusher, {-500, 0}, false});
  m.update(0, {0, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  for (auto& r : team) r.position = m.point_for(PointType::PushRest, r.id, Specialty::Pusher);
  for (std::uint32_t k = 1; k < 400 && m.task().type != TaskType::Push; ++k) m.update(k, {0, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.task().type, TaskType::Push);
  for (const auto& a : team) {
    for (const auto& b : team) {
      if (a.position.y() >= b.position.y() - 1e-9) continue;
      EXPECT_LE(m.point_for(PointType::PushBalance, a.id, Specialty::Pusher).y(),
                m.point_for(PointType::PushBalance, b.id, Specialty::Pusher).y())
          << a.id << " stands below " << b.id;
    }
  }
}

TEST(PathMonitor, AnAdjusterTeamWorksWithTheForcesCountCentredOnItsPoint) {
  // 12 left adjusters, a light M: one robot slides it, so one works, at the
  // balance point itself; the other 11 stand by at their rest slots and the
  // reposition does not wait for them. An 18-kg M's 7 work.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  std::vector<RobotView> team;
  for (std::uint16_t id = 1; id <= 12; ++id) team.push_back({id, Specialty::LeftAdjuster, {-500, 0}, false});
  m.update(0, {0, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  EXPECT_EQ(m.push_workers(Specialty::LeftAdjuster, 12), 1);
  EXPECT_EQ(m.point_for(PointType::LeftBalance, 1, Specialty::LeftAdjuster), m.stabilizer().point(PointType::LeftBalance));
  EXPECT_TRUE(m.push_spare(2, Specialty::LeftAdjuster));
  EXPECT_EQ(m.point_for(PointType::LeftBalance, 2, Specialty::LeftAdjuster),
            m.point_for(PointType::LeftRest, 2, Specialty::LeftAdjuster));
  EXPECT_TRUE(m.works_next(team[0]));
  EXPECT_FALSE(m.works_next(team[1])) << "a spare is not waited for";
  MonitorParams heavy = monitor_params();
  heavy.force.cruise_pushers = 7;
  PathMonitor h(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), heavy);
  h.update(0, {0, 0, 0}, {0, 0}, team);
  EXPECT_EQ(h.push_workers(Specialty::LeftAdjuster, 12), 7);
  EXPECT_EQ(h.push_workers(Specialty::LeftAdjuster, 3), 3) << "never more than the team";
  EXPECT_FALSE(h.push_spare(7, Specialty::LeftAdjuster));
  EXPECT_TRUE(h.push_spare(8, Specialty::LeftAdjuster));
}

TEST(PathMonitor, EachRepositionRanksATeamByNearnessToItsSlots) {
  // By id, robot 1 takes the front row's middle however far it stands.
  // Ranked at the reposition, a team standing at its slots keeps them in
  // any id order, and a team coming from afar fills its front row with the
  // members nearest it.
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  std::vector<RobotView> team;
  for (std::uint16_t id = 1; id <= 6; ++id) team.push_back({id, Specialty::Pusher, {-500, 0}, false});
  m.update(0, {0, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  // Stand them at the slots of ranks 5, 4, ..., 0 (id 1 at rank 5's slot).
  std::vector<RobotView> placed = team;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    placed[i].position = formation_point(m.stabilizer(), PointType::PushRest, {static_cast<int>(5 - i), 6}, 10.0);
  }
  m.rank_teams(placed);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    EXPECT_EQ(m.slot(placed[i].id, Specialty::Pusher).rank, static_cast<int>(5 - i)) << "robot " << placed[i].id;
  }
  // Robot 6 alone near the front row's middle, the rest far off: it ranks 0.
  std::vector<RobotView> coming = team;
  coming[5].position = m.stabilizer().point(PointType::PushRest) + Vec2{-3, 0};
  m.rank_teams(coming);
  EXPECT_EQ(m.slot(6, Specialty::Pusher).rank, 0);
  EXPECT_EQ(m.slot(1, Specialty::Pusher).rank, 1) << "equally far: by id";
}

TEST(PathMonitor, ANewlyDealtTeamsWorkerSetsOffFirst) {
  // Six robots in a row behind M (one lane) were pushers at the last
  // update; the new deal makes them left adjusters. The one nearest the
  // left rest row's front works the push and leaves first, the others
  // after it (ranked by the old teams, every newly dealt member counted as
  // rank 0 and the worker left by the order of the rest).
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  std::vector<RobotView> team;
  for (std::uint16_t id = 1; id <= 6; ++id) {
    team.push_back({id, Specialty::Pusher, {-56.0 + 0.1 * id, 12.0 * id - 36.0}, false});
  }
  m.update(0, {0, 0, 0}, {0, 0}, team);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  std::vector<RobotView> dealt = team;
  for (RobotView& r : dealt) r.specialty = Specialty::LeftAdjuster;
  // Robot 6 is the nearest the left rest row (above M), robot 1 the outermost.
  m.rank_teams(dealt);
  EXPECT_EQ(m.slot(6, Specialty::LeftAdjuster).rank, 0);
  EXPECT_EQ(m.slot(6, Specialty::LeftAdjuster).size, 6);
  EXPECT_TRUE(m.works_next(dealt[5]));
  EXPECT_FALSE(m.works_next(dealt[0]));
  EXPECT_EQ(m.steps_since_turn(6, 0), 0) << "the worker leaves first";
  EXPECT_EQ(m.steps_since_turn(1, 0), -monitor_params().reposition_interval_steps) << "then the outermost";
}

TEST(PathMonitor, APushWaitsForASpareInItsWayNotForOneBesideM) {
  // Two pushers: robot 1 works the push from its slot, robot 2 is a spare
  // on its way. Ahead of M's front face within the innermost lane it holds
  // the push (M would run into it); beside M or far ahead it does not.
  PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), kRect, params(), monitor_params());
  const RobotView far1{1, Specialty::Pusher, {-500, 0}, false}, far2{2, Specialty::Pusher, {-500, 10}, false};
  m.update(0, {0, 0, 0}, {0, 0}, {far1, far2});
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  const RobotView worker{1, Specialty::Pusher, m.point_for(PointType::PushRest, 1, Specialty::Pusher), false};
  ASSERT_TRUE(m.works_next(worker));
  const RobotView ahead{2, Specialty::Pusher, {65, 20}, false};    // 15 px off the front face
  const RobotView beside{2, Specialty::Pusher, {20, 50}, false};   // in the lane along the top edge
  const RobotView far_on{2, Specialty::Pusher, {120, 0}, false};   // 70 px ahead
  EXPECT_TRUE(m.in_push_way(ahead.position));
  EXPECT_FALSE(m.in_push_way(beside.position));
  EXPECT_FALSE(m.in_push_way(far_on.position));
  m.update(1, {0, 0, 0}, {0, 0}, {worker, ahead});
  EXPECT_EQ(m.task().type, TaskType::Reposition) << "a spare in M's way holds the push";
  m.update(2, {0, 0, 0}, {0, 0}, {worker, beside});
  EXPECT_EQ(m.task().type, TaskType::Push) << "a spare beside M does not";
}

TEST(PathMonitor, PushersSlowForASpareInMsWayAndStandWhenItTouches) {
  // Four robots at their rest slots begin the push along +x; then the
  // spare left adjuster (robot 4, rank 1: a light M's side needs one)
  // crosses in front of M, as a crowded spare did in the maze at 48 robots.
  // The pushers slow into it as into the segment's end and stand once M
  // would touch it; beside M it is not in the way. The side's worker
  // there is on its way to work at M and does not slow them.
  PathMonitor m(build_tasks({{0, 0, 0}, {300, 0, 0}}), kRect, params(), monitor_params());
  const Stabilizer st(kRect, params());
  std::vector<RobotView> dealt = robots_at(st);
  dealt.push_back({4, Specialty::LeftAdjuster, {-500, 0}, false});
  const std::vector<RobotView> team = start_push_at_rest(m, dealt);
  ASSERT_EQ(m.task().type, TaskType::Push);
  ASSERT_TRUE(m.push_spare(4, Specialty::LeftAdjuster));
  ASSERT_FALSE(m.push_spare(2, Specialty::LeftAdjuster));
  const RobotView& pusher = team[0];
  EXPECT_NEAR(m.speed_scale(Specialty::Pusher, pusher), top_cruise_share(), 1e-9) << "nobody in the way";
  const auto with_at = [&](std::size_t k, Vec2 p) {
    std::vector<RobotView> now = team;
    now[k].position = p;
    m.update(2, {0, 0, 0}, {0, 0}, now);
    return m.speed_scale(Specialty::Pusher, pusher);
  };
  EXPECT_NEAR(with_at(3, {70, 10}), 0.5, 1e-6) << "15 px ahead of the front face: half the 30-px slow zone";
  EXPECT_NEAR(with_at(3, {60, -30}), 5.0 / 30.0, 1e-6) << "5 px ahead of the front face, by its corner";
  EXPECT_DOUBLE_EQ(with_at(3, {55.5, 0}), 0.0) << "touching M's front: they stand";
  EXPECT_NEAR(with_at(3, {20, 50}), top_cruise_share(), 1e-9) << "beside M, in the lane along its top edge";
  EXPECT_NEAR(with_at(3, {120, 0}), top_cruise_share(), 1e-9) << "65 px ahead: farther than the slow zone";
  EXPECT_NEAR(with_at(1, {70, 10}), top_cruise_share(), 1e-9) << "the side's worker";
}

TEST(PathMonitor, ARotationWaitsForItsCoupleAndForWhoeverIsNearItsSweep) {
  // Before a rotation the couple's first rows must be at their slots, and
  // every other robot near M too (on its way round M it would be struck),
  // but a pusher still taxiing from afar is not waited for.
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}, {200, 0, 0.5}};
  PathMonitor m(build_tasks(path), kRect, params(), monitor_params());
  m.update(0, {0, 0, 0}, {0, 0}, {});
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  const RobotView left_afar{2, Specialty::LeftAdjuster, {100, 400}, false};
  m.update(2, {100, 0, 0}, {0, 0}, {left_afar});
  ASSERT_EQ(m.task().type, TaskType::Reposition) << "a couple's side afar holds the turn";
  ASSERT_EQ(m.frame_task().type, TaskType::Rotate);
  auto at_rest = [&](std::uint16_t id, Specialty s) {
    return RobotView{id, s, m.point_for(m.rest_point(s), id, s), false};
  };
  const RobotView left = at_rest(2, Specialty::LeftAdjuster), right = at_rest(3, Specialty::RightAdjuster);
  const RobotView pusher_afar{1, Specialty::Pusher, {100, -400}, false};
  const RobotView pusher_near{1, Specialty::Pusher, {100, -60}, false};
  EXPECT_TRUE(m.works_next(left));
  EXPECT_FALSE(m.works_next(pusher_afar));
  m.update(3, {100, 0, 0}, {0, 0}, {pusher_near, left, right});
  EXPECT_EQ(m.task().type, TaskType::Reposition) << "a pusher on its way near M holds the turn";
  m.update(5, {100, 0, 0}, {0, 0}, {pusher_afar, left, right});
  EXPECT_EQ(m.task().type, TaskType::Rotate) << "a pusher still taxiing from afar does not";
}

TEST(PathMonitor, InAReorientationAnAdjusterStandsByByTheCouplesRowsNotThePushs) {
  // 6 left adjusters: a push works with one, the other 5 stand by. In a
  // reorientation the couple's first row turns M, and a push's spare in
  // it is not standing by (its reply must not count it as waiting).
  PathMonitor m(build_tasks({{0, 0, 0}, {100, 0, 0}}), kRect, params(), monitor_params());
  std::vector<RobotView> team;
  for (std::uint16_t id = 1; id <= 6; ++id) team.push_back({id, Specialty::LeftAdjuster, {-500, 0}, false});
  m.update(0, {0, 0, 0}, {0, 0}, team);
  m.update(1, {0, 0, 0}, {0, 0}, robots_at(m.stabilizer()));
  ASSERT_EQ(m.task().type, TaskType::Push);
  m.update(2, {50, 0, 0}, {0, 0}, team);
  EXPECT_TRUE(m.standing_by(2, Specialty::LeftAdjuster)) << "a push's spare";
  m.update(3, {50, 0, geom::deg_to_rad(-1)}, {0, 0}, team);
  ASSERT_EQ(m.subtask(), SubTask::TurnedCw);
  const PointType couple = PointType::LeftRotCcw;
  ASSERT_FALSE(formation_standby(m.stabilizer(), couple, m.slot(2, Specialty::LeftAdjuster), 10.0));
  EXPECT_FALSE(m.standing_by(2, Specialty::LeftAdjuster)) << "in the couple's first row: it turns M";
  EXPECT_TRUE(m.push_spare(2, Specialty::LeftAdjuster));
}

TEST(PathMonitor, APushSendsItsSparesAheadToTheNextPushsRestSlotsOutOfMsWay) {
  // A push north, then one east. Twelve robots a team at their rest slots.
  // The next push's deal (nearest_deal): the left team (west) pushes, the
  // right team (east) becomes its left adjusters (north of M at the end),
  // the pushers (south) its right adjusters. Only spares go ahead, never
  // into the way M still goes: the right team's spares stage north of the
  // end, the pushers' stay behind M (their slots are in M's way).
  PathMonitor m(build_tasks({{0, 0, 0}, {0, 300, 0}, {300, 300, 0}}), kRect, params(), monitor_params());
  const std::vector<RobotView> placed = teams_of_twelve_at_rest(m);
  ASSERT_EQ(m.task().type, TaskType::Push);
  const geom::Polygon keep_out = m.staging_keep_out();
  int right_staged = 0;
  for (const RobotView& r : placed) {
    const auto st = m.staged(r.id);
    if (!st) continue;
    EXPECT_FALSE(geom::point_in_convex(*st, keep_out)) << "robot " << r.id;
    EXPECT_NE(r.specialty, Specialty::Pusher) << "robot " << r.id << ": its slot is in M's way";
    EXPECT_FALSE(m.works_next(r) && m.slot(r.id, r.specialty).rank == 0) << "a worker stays at work";
    EXPECT_TRUE(m.standing_by(r.id, r.specialty));
    EXPECT_EQ(m.point_for(balance_point_of(r.specialty), r.id, r.specialty), *st);
    if (r.specialty == Specialty::RightAdjuster) {
      ++right_staged;
      EXPECT_GT(st->y(), 300.0 + 33.0) << "north of M at the push's end";
    }
  }
  EXPECT_GT(right_staged, 0);
  EXPECT_FALSE(m.staged(placed[0].id)) << "the pushers' worker";
  // The push done, nobody is staged in the reposition.
  m.update(2, {0, 299.9, 0}, {0, 0}, placed);
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  for (const RobotView& r : placed) EXPECT_FALSE(m.staged(r.id)) << "robot " << r.id;
}

TEST(PathMonitor, A12GonsSideTeamGoesAheadToo) {
  // The same two pushes with experiment 4's 12-gon, whose edges are too
  // short for a couple's row: the side team's spares are not a
  // reorientation's couple, so they go ahead (all of them queued at the
  // couple's point before, and none could: exp4 at 48 robots held each
  // push 84-138 steps while a side team of 16 went round M's front).
  PathMonitor m(build_tasks({{0, 0, 0}, {0, 300, 0}, {300, 300, 0}}), kGon12, params(), monitor_params());
  const std::vector<RobotView> placed = teams_of_twelve_at_rest(m);
  ASSERT_EQ(m.task().type, TaskType::Push);
  int right_staged = 0;
  for (const RobotView& r : placed) {
    if (r.specialty != Specialty::RightAdjuster || !m.staged(r.id)) continue;
    ++right_staged;
    EXPECT_GT(m.staged(r.id)->y(), 300.0 + 41.0) << "north of M at the push's end";
  }
  EXPECT_EQ(right_staged, 11) << "every spare of the side team but its worker";
}

TEST(PathMonitor, TheFirstRotationDoesNotWaitForARobotStillTaxiingOutsideItsSweep) {
  // The plan begins with a turn in place. Its couple stands at its slots;
  // a pusher coming in from the entrance is just outside the sweep. On its
  // taxi (planned round the sweep, M not moved since) the turn begins; the
  // same robot walking round M's lanes there holds it.
  const std::vector<geom::Pose> path{{0, 0, 0}, {0, 0, 0.5}, {100, 0, 0.5}};
  PathMonitor m(build_tasks(path), kRect, params(), monitor_params());
  const RobotView left_far{2, Specialty::LeftAdjuster, {0, 500}, false},
      right_far{3, Specialty::RightAdjuster, {0, -500}, false}, pusher_far{1, Specialty::Pusher, {-500, 0}, false};
  m.update(0, {0, 0, 0}, {0, 0}, {pusher_far, left_far, right_far});
  ASSERT_EQ(m.task().type, TaskType::Reposition);
  ASSERT_EQ(m.frame_task().type, TaskType::Rotate);
  auto at_rest = [&](std::uint16_t id, Specialty s) {
    return RobotView{id, s, m.point_for(m.rest_point(s), id, s), false};
  };
  const RobotView left = at_rest(2, Specialty::LeftAdjuster), right = at_rest(3, Specialty::RightAdjuster);
  const Vec2 slot = m.point_for(m.rest_point(Specialty::Pusher), 1, Specialty::Pusher);
  // Outside the sweep but well inside the outermost lane, 40 px off its slot.
  const Vec2 near = slot + (slot - Vec2{0, 0}).normalized() * 40.0;
  const RobotView walking{1, Specialty::Pusher, near, false};
  RobotView taxiing = walking;
  taxiing.taxiing = true;
  m.update(1, {0, 0, 0}, {0, 0}, {walking, left, right});
  EXPECT_EQ(m.task().type, TaskType::Reposition) << "walking round M's lanes, it holds the turn";
  m.update(2, {0, 0, 0}, {0, 0}, {taxiing, left, right});
  EXPECT_EQ(m.task().type, TaskType::Rotate) << "on its taxi round the sweep, it does not";
}
