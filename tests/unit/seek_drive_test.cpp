// Reynolds seek (Algorithm 4.8) and the drive that turns it into a force.
#include "rigorpush/robot/drive.hpp"
#include "rigorpush/robot/robot_brain.hpp"
#include "rigorpush/robot/seek.hpp"

#include <gtest/gtest.h>

using namespace rp::robot;
using rp::geom::Vec2;

TEST(Seek, DesiredVelocityPointsAtTheTargetAtTheGivenSpeed) {
  const Seek s = seek({0, 0}, {0, 10}, {30, 40}, 50.0);
  EXPECT_NEAR(s.desired.x(), 30.0, 1e-12);
  EXPECT_NEAR(s.desired.y(), 40.0, 1e-12);
  EXPECT_NEAR(s.steer.x(), 30.0, 1e-12);  // what the velocity lacks of it
  EXPECT_NEAR(s.steer.y(), 30.0, 1e-12);
}

TEST(Seek, ArrivingSlowsInsideTheRadiusAndStopsOnTheTarget) {
  EXPECT_NEAR(seek({0, 0}, {0, 0}, {10, 0}, 50.0, 20.0).desired.x(), 25.0, 1e-12);
  EXPECT_NEAR(seek({0, 0}, {0, 0}, {40, 0}, 50.0, 20.0).desired.x(), 50.0, 1e-12);
  EXPECT_EQ(seek({5, 5}, {1, 0}, {5, 5}, 50.0).desired, Vec2(0, 0));
  EXPECT_EQ(seek({5, 5}, {1, 0}, {5, 5}, 50.0).steer, Vec2(-1, 0));
}

TEST(Seek, ACarriedTargetsVelocityAddsWithinTheSpeed) {
  // Parked on a target moving at 30 px/s: the desired velocity is its own.
  EXPECT_EQ(seek({0, 0}, {0, 0}, {0, 0}, 50.0, 20.0, {30, 0}).desired, Vec2(30, 0));
  // Behind it, the arrival's closing adds on, within the speed.
  EXPECT_NEAR(seek({0, 0}, {0, 0}, {4, 0}, 50.0, 20.0, {30, 0}).desired.x(), 40.0, 1e-12);
  EXPECT_NEAR(seek({0, 0}, {0, 0}, {40, 0}, 50.0, 20.0, {30, 0}).desired.norm(), 50.0, 1e-12);
}

TEST(Seek, ATargetsVelocityIsItsMoveOverTheStepAndAJumpIsNone) {
  EXPECT_EQ(target_velocity({0, 0}, {0.5, 0}, 0.5, 1.0), Vec2(1, 0));
  EXPECT_EQ(target_velocity({0, 0}, {2, 0}, 0.5, 1.0), Vec2(0, 0));
}

namespace {
RobotParams params() { return RobotParams{}; }  // 0.5 kg, 10 N, 100 px/m, 1/60 s
}  // namespace

TEST(Drive, ProportionalPartChangesTheVelocityInOneStepWithinTheLimit) {
  Drive d(params());
  d.retarget({DriveTarget::StabilizerPoint, 0});
  // 6 px/s short: 0.06 m/s * 0.5 kg * 60 /s = 1.8 N, plus the integral's first step.
  const Vec2 f = d.force(seek({0, 0}, {0, 0}, {100, 0}, 6.0));
  EXPECT_NEAR(f.x(), 1.8 + 240.0 * 0.06 / 60.0, 1e-9);
  EXPECT_LE(d.force(seek({0, 0}, {0, 0}, {100, 0}, 50.0)).norm(), 10.0 + 1e-12);
  EXPECT_LE(d.force(seek({0, 0}, {0, 0}, {100, 0}, 50.0), 20.0).norm(), 20.0 + 1e-12);
}

TEST(Drive, TheIntegralHoldsALoadAndANewTargetResetsIt) {
  Drive d(params());
  d.retarget({DriveTarget::LaneWaypoint, 3});
  for (int k = 0; k < 300; ++k) d.force(seek({0, 0}, {0, 0}, {100, 0}, 5.0));  // stuck against a load
  EXPECT_NEAR(d.integral().x(), 10.0, 1e-9);
  d.retarget({DriveTarget::LaneWaypoint, 3});
  EXPECT_NEAR(d.integral().x(), 10.0, 1e-9) << "the same target keeps it";
  d.retarget({DriveTarget::LaneWaypoint, 2});
  EXPECT_EQ(d.integral(), Vec2(0, 0)) << "the next waypoint starts afresh";
  d.force(seek({0, 0}, {0, 0}, {100, 0}, 5.0));
  d.retarget({DriveTarget::TaxiWaypoint, 2});
  EXPECT_EQ(d.integral(), Vec2(0, 0)) << "same index, other kind: another target";
}
