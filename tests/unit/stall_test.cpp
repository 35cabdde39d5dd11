// Stall detection, the recovery ladder and the derived step limit (issue 12).
#include "rigorpush/controller/stall.hpp"

#include <gtest/gtest.h>

using namespace rp::controller;
using rp::TaskType;

namespace {

StallParams params(std::uint32_t window) {
  StallParams p;
  p.window_steps = window;
  p.length_epsilon = 0.25;
  p.angle_epsilon = 0.001;
  p.crawl_length = 0.0;  // the crawl rule has its own tests
  p.crawl_angle = 0.0;
  return p;
}

TaskProgress push(std::size_t index, double remaining, double lateral = 0.0, double heading = 0.0) {
  TaskProgress p;
  p.task_index = index;
  p.type = TaskType::Push;
  p.remaining = remaining;
  p.lateral = lateral;
  p.heading_error = heading;
  return p;
}

}  // namespace

TEST(StallDetector, APushThatMovesIsNeverStalled) {
  StallDetector d(params(100));
  for (std::uint32_t k = 0; k < 1000; ++k) EXPECT_FALSE(d.update(k, push(1, 500.0 - 0.5 * k)));
}

TEST(StallDetector, APushThatStandsStillStallsAfterTheWindow) {
  StallDetector d(params(100));
  for (std::uint32_t k = 0; k < 100; ++k) EXPECT_FALSE(d.update(k, push(1, 300.0))) << k;
  EXPECT_TRUE(d.update(100, push(1, 300.0)));
  EXPECT_TRUE(d.stalled());
  EXPECT_EQ(d.since_progress(100), 100u);
}

TEST(StallDetector, AnyMeasureThatImprovesIsProgress) {
  StallDetector d(params(100));
  d.update(0, push(1, 300.0, 2.0, 0.05));
  // The segment's distance stands still while the realignment gains.
  for (std::uint32_t k = 1; k < 150; ++k) EXPECT_FALSE(d.update(k, push(1, 300.0, 2.0 - 0.01 * k, 0.05))) << k;
  // Then the reorientation gains.
  for (std::uint32_t k = 150; k < 250; ++k) {
    EXPECT_FALSE(d.update(k, push(1, 300.0, 0.5, 0.05 - 0.0003 * (k - 150)))) << k;
  }
}

TEST(StallDetector, AnOscillationIsNotProgress) {
  // The realignment that never ends: the lateral error swings but
  // never beats its best.
  StallDetector d(params(100));
  bool stalled = false;
  for (std::uint32_t k = 0; k < 300 && !stalled; ++k) stalled = d.update(k, push(1, 10.0, k % 20 < 10 ? 0.6 : 0.9));
  EXPECT_TRUE(stalled);
}

TEST(StallDetector, ANewTaskOrARestartStartsAFreshWatch) {
  StallDetector d(params(50));
  for (std::uint32_t k = 0; k <= 50; ++k) d.update(k, push(1, 300.0));
  EXPECT_TRUE(d.stalled());
  EXPECT_FALSE(d.update(51, push(2, 300.0)));
  for (std::uint32_t k = 52; k < 101; ++k) EXPECT_FALSE(d.update(k, push(2, 300.0)));
  EXPECT_TRUE(d.update(101, push(2, 300.0)));
  d.restart(102);
  EXPECT_FALSE(d.stalled());
  EXPECT_FALSE(d.update(103, push(2, 300.0)));
}

TEST(StallDetector, RotationsAreWatchedByTheirAngleRepositionsNot) {
  StallDetector d(params(50));
  TaskProgress rot;
  rot.task_index = 3;
  rot.type = TaskType::Rotate;
  for (std::uint32_t k = 0; k < 200; ++k) {
    rot.rotation_remaining = 1.0 - 0.002 * k;
    EXPECT_FALSE(d.update(k, rot));
  }
  TaskProgress rep;
  rep.type = TaskType::Reposition;
  for (std::uint32_t k = 200; k < 1000; ++k) EXPECT_FALSE(d.update(k, rep));
}

TEST(StallDetector, APushThatCrawlsStallsAtTheEndOfAWindow) {
  // obtuse_triangle_20 at 12 robots: every 2 px a reorientation, 7.6 px
  // per 1500 steps, and each reorientation a real gain, so no measure ever
  // stood still for a window.
  StallParams p = params(100);
  p.crawl_length = 10.0;
  StallDetector d(p);
  bool stalled = false;
  std::uint32_t k = 0;
  for (; k < 1000 && !stalled; ++k) stalled = d.update(k, push(1, 600.0 - 0.05 * k, 0.0, 0.01 * (k % 7)));
  EXPECT_TRUE(stalled);
  EXPECT_EQ(k, 101u) << "at the end of the first window";
  EXPECT_TRUE(d.crawling());
  EXPECT_NEAR(d.crawl_gain(), 5.0, 1e-9);
}

TEST(StallDetector, APushThatAdvancesACrawlPerWindowAndItsEndAreNotCrawls) {
  StallParams p = params(100);
  p.crawl_length = 10.0;
  StallDetector d(p);
  // 12 px per window is slow but honest progress.
  for (std::uint32_t k = 0; k < 1000; ++k) ASSERT_FALSE(d.update(k, push(1, 200.0 - 0.12 * k))) << k;
  // The last 15 px (less than two crawls): only the no-progress rule applies.
  StallDetector end(p);
  for (std::uint32_t k = 0; k < 90; ++k) ASSERT_FALSE(end.update(k, push(2, 15.0, 3.0 - 0.01 * k))) << k;
  for (std::uint32_t k = 90; k < 190; ++k) ASSERT_FALSE(end.update(k, push(2, 15.0, 2.1 - 0.01 * (k - 90)))) << k;
}

TEST(StallDetector, ARotationThatCrawlsStalls) {
  StallParams p = params(100);
  p.crawl_angle = 0.1;
  StallDetector d(p);
  TaskProgress r;
  r.task_index = 3;
  r.type = TaskType::Rotate;
  bool stalled = false;
  for (std::uint32_t k = 0; k < 300 && !stalled; ++k) {
    r.rotation_remaining = 1.0 - 0.0005 * k;  // 0.05 rad per window
    stalled = d.update(k, r);
  }
  EXPECT_TRUE(stalled);
  EXPECT_TRUE(d.crawling());
}

TEST(StallParams, TheWindowScalesWithMAndTheRobotsSpeed) {
  rp::scenario::Scenario s;
  s.object.vertices = {{-48, -36}, {48, -36}, {48, 36}, {-48, 36}};  // 120 px across
  s.robots.diameter = 10;
  s.robots.max_speed = 50;
  const std::uint32_t base = StallParams::from_scenario(s).window_steps;
  // 3 rounds of a ring 120 + 2*30 px across at 50 px/s, 60 steps/s.
  EXPECT_EQ(base, static_cast<std::uint32_t>(std::ceil(3 * rp::geom::kPi * 180 / (50.0 / 60.0))));
  s.robots.max_speed = 100;
  EXPECT_NEAR(StallParams::from_scenario(s).window_steps, base / 2.0, 1.0);
  s.controller.stall_steps = 777;
  EXPECT_EQ(StallParams::from_scenario(s).window_steps, 777u);
  // A crawl: a robot diameter along, or the turn that moves M's farthest
  // point (60 px out) a diameter.
  EXPECT_DOUBLE_EQ(StallParams::from_scenario(s).crawl_length, 10.0);
  EXPECT_NEAR(StallParams::from_scenario(s).crawl_angle, 10.0 / 60.0, 1e-12);
}

TEST(RecoveryLadder, ReissueThenReplanThenFail) {
  RecoveryLadder l;
  EXPECT_EQ(l.next(), Rung::kReissueTask);
  EXPECT_EQ(l.next(), Rung::kReplan);
  EXPECT_EQ(l.next(), Rung::kFail);
  EXPECT_EQ(l.recoveries(), 2);
}

TEST(RecoveryLadder, ACompletedTaskPutsItBackOnTheFirstRungButReplansAreCapped) {
  RecoveryLadder l;
  for (int i = 0; i < RecoveryLadder::kMaxReplans; ++i) {
    EXPECT_EQ(l.next(), Rung::kReissueTask);
    EXPECT_EQ(l.next(), Rung::kReplan);
    l.task_completed();
  }
  EXPECT_EQ(l.next(), Rung::kReissueTask);
  EXPECT_EQ(l.next(), Rung::kFail);  // no re-plan left
  EXPECT_EQ(l.replans(), RecoveryLadder::kMaxReplans);
}

TEST(PlanStepLimit, TwentyTimesThePhysicalLowerBound) {
  rp::scenario::Scenario s;
  s.object.vertices = {{-48, -36}, {48, -36}, {48, 36}, {-48, 36}};  // radius 60
  s.robots.max_speed = 50;
  s.robots.diameter = 10;
  s.robots.entrance = {30, 30};
  s.start = {30, 130, 0};  // M's near edge at y = 94: 64 px off, a robot touches it after 59
  // 1000 px of pushes, a quarter turn (60 px · π/2 of arc), the shortest taxi.
  const double px = 1000 + 60 * rp::geom::kPi / 2 + 59;
  EXPECT_NEAR(physical_bound_steps(s, 1000, rp::geom::kPi / 2), px / (50.0 / 60.0), 1e-9);
  EXPECT_EQ(plan_step_limit(s, 1000, rp::geom::kPi / 2), static_cast<std::uint32_t>(std::ceil(20 * px / (50.0 / 60.0))));
  EXPECT_LT(plan_step_limit(s, 1000, 0.0), plan_step_limit(s, 2000, 0.0));
}

TEST(PlanStepLimit, NoTaxiWhenTheEntranceTouchesM) {
  rp::scenario::Scenario s;
  s.object.vertices = {{-48, -36}, {48, -36}, {48, 36}, {-48, 36}};
  s.robots.max_speed = 50;
  s.robots.diameter = 10;
  s.start = {30, 130, 0};
  s.robots.entrance = {30, 91};  // 3 px off M's edge, under a robot radius
  EXPECT_NEAR(physical_bound_steps(s, 600, 0.0), 600 / (50.0 / 60.0), 1e-9);
}
