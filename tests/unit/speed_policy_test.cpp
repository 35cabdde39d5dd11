// The balance-feedback speed policy, share by share.
#include "rigorpush/controller/speed_policy.hpp"

#include <gtest/gtest.h>

using namespace rp;
using namespace rp::controller;

namespace {
SpeedPolicy policy() { return SpeedPolicy(MonitorParams{}); }  // ε 0.5 px, 0.5°·, slow zone 30 px

Measure push_at(double remaining, double lateral = 0.0) {
  Measure m;
  m.remaining = remaining;
  m.lateral = lateral;
  m.deviation = std::abs(lateral);
  return m;
}
}  // namespace

TEST(SpeedPolicy, PushersCruiseThenSlowIntoTheSegmentEndAndHoldThere) {
  const SpeedPolicy p = policy();
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::None, push_at(200)), 0.954, 1e-3) << "the top cruise, √(1 − 0.3²)";
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::None, push_at(15)), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::None, push_at(1)), 0.1) << "never below the slowest push";
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::None, push_at(0.5)), 0.0) << "at the end they hold";
  EXPECT_DOUBLE_EQ(p.push(Specialty::LeftAdjuster, SubTask::None, push_at(200)), 1.0);
}

TEST(SpeedPolicy, ARobotInMsWayIsAnEndThePushersSlowIntoAndStandAt) {
  const SpeedPolicy p = policy();
  Measure m = push_at(200);
  m.clear_ahead = 15.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::None, m), 0.5, 1e-12) << "as 15 px before the end";
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, push_at(200, 0.5)), 0.3, 1e-12);
  Measure drifting = push_at(200, 0.5);
  drifting.clear_ahead = 3.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, drifting), 0.1, 1e-12) << "realigning too";
  m.clear_ahead = 0.8;
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::None, m), 0.0) << "touching: they stand";
  EXPECT_DOUBLE_EQ(p.push(Specialty::LeftAdjuster, SubTask::None, m), 1.0) << "only the pushers drive M into it";
  m.clear_ahead = 60.0;
  m.remaining = 15.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::None, m), 0.5, 1e-12) << "the nearer end rules";
}

TEST(SpeedPolicy, PushersCruiseAtWhatTheirForceAllows) {
  const SpeedPolicy p = policy();
  Measure m = push_at(200);
  m.cruise = 0.7;
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::None, m), 0.7);
  m.cruise = 0.0;  // too weak to slide M: they still push, slowest, and the physics judges
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::None, m), 0.1);
  m.cruise = 0.7;
  m.remaining = 15.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::None, m), 0.5, 1e-12) << "they still slow into the end";
}

TEST(SpeedPolicy, ARealignmentSlowsThePushersAndEasesThemOffAsTheDriftGrows) {
  const SpeedPolicy p = policy();
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::DriftedLeft, push_at(200, 0.5)), 0.3);
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, push_at(200, 1.0)), 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::DriftedRight, push_at(200, -1.5)), 0.0) << "beyond 3ε";
  EXPECT_DOUBLE_EQ(p.push(Specialty::Pusher, SubTask::DriftedLeft, push_at(0.2, 0.6)), 0.0);
  // The correcting adjusters ramp with the drift over 4ε.
  EXPECT_DOUBLE_EQ(p.push(Specialty::RightAdjuster, SubTask::DriftedRight, push_at(200, -0.7)), 0.35);
  EXPECT_DOUBLE_EQ(p.push(Specialty::RightAdjuster, SubTask::DriftedRight, push_at(200, -9)), 1.0);
}

TEST(SpeedPolicy, OnAnObliqueEdgeARealignmentsPushersReturnToTheCruiseAsMComesBack) {
  const SpeedPolicy p = policy();
  // 1 px left of the line: the adjuster pushes at 1 / 4ε = half MAX_SPEED
  // (50 px/s), so M coming back at 12.5 px/s is half of its pace.
  Measure m = push_at(200, 1.0);
  m.max_speed = 50.0;
  m.oblique_push = true;  // a diamond's back edge: the pushers drift M themselves
  m.lateral_rate = 0.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, m), 0.15, 1e-12) << "not coming back: easing";
  m.lateral_rate = 2.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, m), 0.15, 1e-12) << "drifting on: easing";
  m.lateral_rate = -6.25;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, m), 0.5 * 0.954, 1e-3) << "half way back to cruise";
  m.lateral_rate = -12.5;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, m), 0.954, 1e-3);
  m.lateral_rate = -40.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, m), 0.954, 1e-3) << "never past the cruise";
  m.remaining = 15.0;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, m), 0.5, 1e-12) << "and still slowing into the end";
  // Right of the line, coming back is moving left.
  m = push_at(200, -1.0);
  m.oblique_push = true;
  m.lateral_rate = 12.5;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedRight, m), 0.954, 1e-3);
  // On a square edge the drift is not the pushers': they ease as before.
  m.oblique_push = false;
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedRight, m), 0.15, 1e-12);
}

TEST(SpeedPolicy, TheTemporaryPushSlowsAsCNearsItsLegsEndHoweverFarOffPiItIs) {
  const SpeedPolicy p = policy();
  Measure m;
  m.deviation = 20.0;
  m.remaining = 20.0;
  EXPECT_DOUBLE_EQ(p.temporary_push(Specialty::Pusher, m), 0.3);
  m.remaining = 4.0;
  EXPECT_NEAR(p.temporary_push(Specialty::Pusher, m), 0.2, 1e-12);
  // Pushed off its leg, C is far from p_i but the leg is nearly done.
  m.remaining = -3.0;
  EXPECT_DOUBLE_EQ(p.temporary_push(Specialty::Pusher, m), 0.1);
  EXPECT_DOUBLE_EQ(p.temporary_push(Specialty::LeftAdjuster, m), 1.0);
}

TEST(SpeedPolicy, ACoupleSlowsTowardsItsHeadingAndEachSideEasesWithTheDriftAlongIt) {
  const SpeedPolicy p = policy();
  Measure m;
  m.rotation_remaining = 1.0;
  EXPECT_DOUBLE_EQ(p.couple(true, m, 0.0), 0.5) << "a rotation's top speed";
  m.rotation_remaining = 0.07;
  EXPECT_NEAR(p.couple(true, m, 0.0), 0.2, 1e-12) << "0.07 of the 0.35 rad slow angle";
  m.rotation_remaining = 1.0;
  EXPECT_DOUBLE_EQ(p.couple(true, m, 0.5), 0.25) << "half eased at a drift of ε";
  EXPECT_DOUBLE_EQ(p.couple(true, m, 1.0), 0.0) << "stopped at 2ε";
  EXPECT_DOUBLE_EQ(p.couple(true, m, -5.0), 1.0) << "the other side: at most twice the base";
  m.heading_error = -MonitorParams{}.orient_epsilon;
  EXPECT_NEAR(p.couple(false, m, 0.0), 0.25, 1e-12) << "a reorientation ramps over 4 × its threshold";
}

TEST(SpeedPolicy, AStandingByCoupleMemberParksAtItsSlot) {
  const SpeedPolicy p = policy();
  EXPECT_DOUBLE_EQ(p.standby(3.0), 0.0);
  EXPECT_DOUBLE_EQ(p.standby(30.0), 0.3);
}

TEST(SpeedPolicy, OnASmallMTheRealigningPushersStandStillWithinThePushBound) {
  scenario::Scenario s;
  s.object.vertices = {{-21.2, -21.2}, {21.2, -21.2}, {21.2, 21.2}, {-21.2, 21.2}};  // 60 px across
  const MonitorParams small = MonitorParams::from_scenario(s);
  const double bound = scenario::kPushDeviationBound * s.object_diameter();  // 1.2 px
  EXPECT_NEAR(small.push_stop_lateral, 0.75 * bound, 1e-9) << "3ε (1.5 px) is past the bound";
  const SpeedPolicy p(small);
  EXPECT_NEAR(p.push(Specialty::Pusher, SubTask::DriftedLeft, push_at(200, 0.75 * bound)), 0.0, 1e-12);
  EXPECT_GT(p.push(Specialty::Pusher, SubTask::DriftedLeft, push_at(200, 0.6)), 0.0);
  // A 120-px M keeps the thesis's 3ε.
  for (auto& v : s.object.vertices) v *= 2.0;
  EXPECT_DOUBLE_EQ(MonitorParams::from_scenario(s).push_stop_lateral, 1.5);
}

TEST(SpeedPolicy, OnASmallMTheLastPushMayEndOnlyWithinTheFinalErrorBound) {
  scenario::Scenario s;
  s.object.vertices = {{-21.2, -21.2}, {21.2, -21.2}, {21.2, 21.2}, {-21.2, 21.2}};  // 60 px across
  const double bound = scenario::kFinalErrorBound * s.object_diameter();              // 0.6 px
  EXPECT_NEAR(MonitorParams::from_scenario(s).final_tolerance, 0.75 * bound, 1e-9)
      << "the last push's own window, hypot(0.5, 0.5) px, is past the bound";
  for (auto& v : s.object.vertices) v *= 2.0;
  EXPECT_NEAR(MonitorParams::from_scenario(s).final_tolerance, std::hypot(0.5, 0.5), 1e-12);
}

TEST(SpeedPolicy, ACoupleLetsGoOnceMsSpinAloneCarriesItToItsHeading) {
  const SpeedPolicy p = policy();
  Measure m;
  m.rotation_remaining = 0.2;
  m.coast = 0.19;
  EXPECT_GT(p.couple(true, m, 0.0), 0.0) << "it would stop short: push on";
  m.coast = 0.2;
  EXPECT_DOUBLE_EQ(p.couple(true, m, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.couple(true, m, -5.0), 0.0) << "whatever the drift";
  m.heading_error = 0.05;
  m.coast = 0.06;
  EXPECT_DOUBLE_EQ(p.couple(false, m, 0.0), 0.0) << "a reorientation lets go the same way";
  m.coast = 0.0;
  EXPECT_GT(p.couple(false, m, 0.0), 0.0);
}

TEST(SpeedPolicy, MsSpinDecaysAtTheFloorsFrictionTorqueOverItsMoment) {
  // A square of half-size h: mean radius h (√2 + asinh 1) / 3, k² = 2h²/3.
  scenario::Scenario s;
  const double h = 50.0;
  s.object.vertices = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  const double r = h * (std::sqrt(2.0) + std::asinh(1.0)) / 3.0;
  const double expected = s.object.floor_friction * s.physics.gravity * s.physics.px_per_metre * r / (2.0 * h * h / 3.0);
  EXPECT_NEAR(MonitorParams::from_scenario(s).spin_decel, expected, 1e-3 * expected);
  s.object.mass *= 5.0;  // mass cancels
  EXPECT_NEAR(MonitorParams::from_scenario(s).spin_decel, expected, 1e-3 * expected);
}
