#include "rigorpush/robot/robot_brain.hpp"

#include <gtest/gtest.h>

using namespace rp;
using namespace rp::robot;
using geom::Vec2;

namespace {
RobotParams params() {
  RobotParams p;
  p.diameter = 10;
  p.mass = 0.5;
  p.max_speed = 50;
  p.max_force = 10;
  return p;
}

ControllerInfo working_info(TaskType task, SubTask sub = SubTask::None) {
  ControllerInfo i;
  i.have_task = true;
  i.task = task;
  i.subtask = sub;
  i.collision = false;
  return i;
}

// The controller told the robot where point `t` is and whether it sees it.
void see(ControllerInfo& i, PointType t, Vec2 at, bool visible) {
  i.points[t] = at;
  i.visibility_of = t;
  i.visible = visible;
}

// Walks a fresh brain through a taxi path that ends where it stands, so it
// is working (an empty path would mean "not released yet").
RobotBrain working_brain(Specialty s, const RobotParams& p = params()) {
  RobotBrain b(s, p);
  ControllerInfo i = working_info(TaskType::Reposition);
  i.taxi_path = std::vector<Vec2>{{0, 0}};
  auto out = b.decide({0, {0, 0}, {0, 0}}, i);
  EXPECT_TRUE(std::holds_alternative<Needs>(out));  // it now needs its target
  return b;
}
// A pusher at (80, 0) whose balance point M hides, told its way round M
// to its rest point; the controller says whether it is crowded.
ControllerInfo going_round(RobotBrain& b, bool crowded) {
  ControllerInfo r = working_info(TaskType::Push);
  r.collision = crowded;
  see(r, PointType::PushBalance, {-50, 0}, false);
  EXPECT_TRUE(std::holds_alternative<Needs>(b.decide({5, {80, 0}, {0, 0}}, r)));
  see(r, PointType::PushRest, {-75, 0}, false);
  r.reposition_path = std::vector<Vec2>{{80, 50}, {-80, 50}};
  return r;
}
// A pusher 130 px from its balance point, which M hides: it has asked
// where its rest point is, to go round to it first.
RobotBrain detouring_pusher(ControllerInfo& i) {
  RobotBrain b = working_brain(Specialty::Pusher);
  i = working_info(TaskType::Push);
  see(i, PointType::PushBalance, {-50, 0}, false);
  EXPECT_TRUE(std::holds_alternative<Needs>(b.decide({5, {80, 0}, {0, 0}}, i)));
  return b;
}
}  // namespace

TEST(RobotBrain, WantedPointsFollowTheThesisBehaviours) {
  EXPECT_EQ(wanted_point(Specialty::Pusher, TaskType::Push, SubTask::None, 0).point, PointType::PushBalance);
  EXPECT_EQ(wanted_point(Specialty::Pusher, TaskType::Push, SubTask::TurnedCw, 0).point, PointType::PushRest);
  EXPECT_EQ(wanted_point(Specialty::Pusher, TaskType::Push, SubTask::DriftedLeft, 0).point, PointType::PushBalance);
  // Behaviour 4.13: drifted right -> right adjusters push at r_a, left ones rest.
  EXPECT_EQ(wanted_point(Specialty::RightAdjuster, TaskType::Push, SubTask::DriftedRight, 0).point,
            PointType::RightBalance);
  EXPECT_EQ(wanted_point(Specialty::LeftAdjuster, TaskType::Push, SubTask::DriftedRight, 0).point, PointType::LeftRest);
  EXPECT_EQ(wanted_point(Specialty::LeftAdjuster, TaskType::Push, SubTask::DriftedLeft, 0).point,
            PointType::LeftBalance);
  // Behaviour 4.12, as a couple: turned clockwise -> both adjusters push at
  // the counter-clockwise rotation points (docs/controller.md).
  EXPECT_EQ(wanted_point(Specialty::LeftAdjuster, TaskType::Push, SubTask::TurnedCw, 0).point, PointType::LeftRotCcw);
  EXPECT_EQ(wanted_point(Specialty::RightAdjuster, TaskType::Push, SubTask::TurnedCw, 0).point, PointType::RightRotCcw);
  EXPECT_EQ(wanted_point(Specialty::LeftAdjuster, TaskType::Push, SubTask::TurnedCcw, 0).point, PointType::LeftRotCw);
  EXPECT_EQ(wanted_point(Specialty::RightAdjuster, TaskType::Push, SubTask::TurnedCcw, 0).point, PointType::RightRotCw);
  // Behaviour 4.15.
  EXPECT_EQ(wanted_point(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::None, +1).point, PointType::LeftRotCcw);
  EXPECT_EQ(wanted_point(Specialty::RightAdjuster, TaskType::Rotate, SubTask::None, -1).point, PointType::RightRotCw);
  EXPECT_EQ(wanted_point(Specialty::Pusher, TaskType::Rotate, SubTask::None, +1).point, PointType::PushRest);
  EXPECT_EQ(wanted_point(Specialty::RightAdjuster, TaskType::Reposition, SubTask::None, 0).point, PointType::RightRest);
  EXPECT_TRUE(wanted_point(Specialty::Pusher, TaskType::Push, SubTask::None, 0).balance);
  EXPECT_FALSE(wanted_point(Specialty::Pusher, TaskType::Reposition, SubTask::None, 0).balance);
}

TEST(RobotBrain, FirstAsksForTheTaxiPathThenTaxis) {
  RobotBrain b(Specialty::Pusher, params());
  EXPECT_TRUE(b.initial_needs().queries & query::kTaxiPath);
  ControllerInfo i = working_info(TaskType::Reposition);
  auto out = b.decide({0, {0, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  EXPECT_TRUE(std::get<Needs>(out).queries & query::kTaxiPath);
  i.taxi_path = std::vector<Vec2>{{100, 0}, {100, 100}};
  out = b.decide({0, {0, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  const Decision d = std::get<Decision>(out);
  EXPECT_EQ(d.behavior, Behavior::Taxiing);
  EXPECT_GT(d.force.x(), 0.0);
  EXPECT_NEAR(d.force.y(), 0.0, 1e-9);
  EXPECT_LE(d.force.norm(), 10.0 + 1e-9);  // MAX_FORCE
  EXPECT_TRUE(b.taxiing());
  EXPECT_FALSE(b.initial_needs().queries & query::kTaxiPath);  // it keeps its path
}

TEST(RobotBrain, AsksAgainWhenTheTaskNeedsAnotherPoint) {
  RobotBrain b = working_brain(Specialty::LeftAdjuster);
  ControllerInfo i = working_info(TaskType::Push, SubTask::DriftedLeft);
  i.points[PointType::LeftRest] = {0, 58};  // predicted from last step, now the wrong point
  i.visibility_of = PointType::LeftRest;
  i.visible = true;
  auto out = b.decide({1, {0, 60}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  const Needs n = std::get<Needs>(out);
  ASSERT_EQ(n.targets.size(), 1u);
  EXPECT_EQ(n.targets[0], PointType::LeftBalance);
  EXPECT_EQ(n.visibility_target, PointType::LeftBalance);
  i.points[PointType::LeftBalance] = {0, 33};
  i.visibility_of = PointType::LeftBalance;
  out = b.decide({1, {0, 60}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Realignment);
  EXPECT_LT(std::get<Decision>(out).force.y(), 0.0);                // towards M
  EXPECT_EQ(b.initial_needs().targets[0], PointType::LeftBalance);  // predicted next step
}

TEST(RobotBrain, HiddenTargetMeansRepositioningAlongTheControllersPath) {
  RobotBrain b = working_brain(Specialty::Pusher);
  ControllerInfo i = working_info(TaskType::Push);
  see(i, PointType::PushBalance, {-50, 0}, false);
  // M hides its balance point: it goes to the rest point behind it first.
  auto out = b.decide({5, {80, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  ASSERT_EQ(std::get<Needs>(out).targets.size(), 1u);
  EXPECT_EQ(std::get<Needs>(out).targets[0], PointType::PushRest);
  see(i, PointType::PushRest, {-75, 0}, false);
  out = b.decide({5, {80, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  EXPECT_TRUE(std::get<Needs>(out).queries & query::kRepositionPath);
  i.reposition_path = std::vector<Vec2>{{80, 50}, {-80, 50}, {-75, 0}};
  out = b.decide({5, {80, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  const Decision d = std::get<Decision>(out);
  EXPECT_EQ(d.behavior, Behavior::Repositioning);
  ASSERT_TRUE(d.target);
  EXPECT_EQ(*d.target, Vec2(80, 50));
  EXPECT_EQ(b.initial_needs().targets[0], PointType::PushRest) << "still on its way round";
}

TEST(RobotBrain, FromItsRestPointTheRobotGoesInAlongThePush) {
  ControllerInfo i;
  RobotBrain b = detouring_pusher(i);
  // Parked at the rest point: in to the balance point, however it is seen
  // (the detour is made once per point, never twice).
  see(i, PointType::PushRest, {-75, 0}, true);
  auto out = b.decide({6, {-74, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  EXPECT_EQ(std::get<Needs>(out).visibility_target, PointType::PushBalance);
  see(i, PointType::PushBalance, {-50, 0}, true);
  out = b.decide({6, {-74, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Pushing);
  EXPECT_GT(std::get<Decision>(out).force.x(), 0.0) << "along the push, towards M";
  // A point in view from the start is pushed at straight away.
  RobotBrain seen = working_brain(Specialty::Pusher);
  ControllerInfo j = working_info(TaskType::Push);
  see(j, PointType::PushBalance, {-50, 0}, true);
  out = seen.decide({5, {-70, 0}, {0, 0}}, j);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Pushing);
}

TEST(RobotBrain, ParkedAtItsRestPointIsWaitingAndACrowdMakesItAvoidBySpinning) {
  RobotBrain b = working_brain(Specialty::RightAdjuster);
  ControllerInfo i = working_info(TaskType::Push);
  see(i, PointType::RightRest, {0, -58}, true);
  i.collision = false;
  auto out = b.decide({9, {1, -57}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Waiting);
  EXPECT_FALSE(std::get<Decision>(out).flags & command_flags::kSpin);
  i.collision = true;
  out = b.decide({10, {1, -57}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Avoiding);
  EXPECT_TRUE(std::get<Decision>(out).flags & command_flags::kSpin);
}

TEST(RobotBrain, DriveHoldsSpeedAgainstALoad) {
  // Pressed against M (velocity stays 0), the integral term raises the force
  // step by step up to MAX_FORCE instead of settling at the proportional part.
  RobotBrain b = working_brain(Specialty::Pusher);
  ControllerInfo i = working_info(TaskType::Push);
  see(i, PointType::PushBalance, {100, 0}, true);
  i.speed_scale = 0.1;  // 5 px/s: a slow, precise push
  double last = 0.0;
  for (std::uint32_t k = 10; k < 200; ++k) {
    auto out = b.decide({k, {0, 0}, {0, 0}}, i);
    ASSERT_TRUE(std::holds_alternative<Decision>(out));
    const double f = std::get<Decision>(out).force.x();
    EXPECT_GE(f, last - 1e-9);
    last = f;
  }
  EXPECT_NEAR(last, 10.0, 1e-6);
}

TEST(RobotBrain, ACoupleRobotPressedAgainstMBoostsAndOnlyThen) {
  // An adjuster of a stalled couple (velocity 0, touching M at its rotation
  // point) raises its force past MAX_FORCE up to the boost and says so; the
  // same robot still on its way there, and a stalled pusher, stay within
  // MAX_FORCE.
  auto final_force = [](Specialty s, TaskType task, SubTask sub, PointType p, Vec2 at, Vec2 velocity = {0, 0}) {
    RobotBrain b = working_brain(s);
    ControllerInfo i = working_info(task, sub);
    i.rotation_dir = 1;
    see(i, p, {100, 0}, true);
    i.speed_scale = 0.2;
    Decision d;
    for (std::uint32_t k = 10; k < 300; ++k) {
      auto out = b.decide({k, at, velocity}, i);
      EXPECT_TRUE(std::holds_alternative<Decision>(out));
      if (std::holds_alternative<Decision>(out)) d = std::get<Decision>(out);
    }
    return d;
  };
  const Decision rotating =
      final_force(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::None, PointType::LeftRotCcw, {95, 0});
  EXPECT_NEAR(rotating.force.norm(), 20.0, 1e-6);
  EXPECT_TRUE(rotating.flags & command_flags::kBoost);
  const Decision reorienting =
      final_force(Specialty::RightAdjuster, TaskType::Push, SubTask::TurnedCw, PointType::RightRotCcw, {95, 0});
  EXPECT_NEAR(reorienting.force.norm(), 20.0, 1e-6);  // stalled
  EXPECT_TRUE(reorienting.flags & command_flags::kBoost);
  // Turning M (moving at its desired 10 px/s), a reorientation's couple
  // does not boost.
  const Decision turning = final_force(Specialty::RightAdjuster, TaskType::Push, SubTask::TurnedCw,
                                       PointType::RightRotCcw, {95, 0}, {10, 0});
  EXPECT_FALSE(turning.flags & command_flags::kBoost);
  EXPECT_LE(turning.force.norm(), 10.0 + 1e-9);
  const Decision travelling =
      final_force(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::None, PointType::LeftRotCcw, {50, 0});
  EXPECT_LE(travelling.force.norm(), 10.0 + 1e-9);
  EXPECT_FALSE(travelling.flags & command_flags::kBoost);
  const Decision pushing =
      final_force(Specialty::Pusher, TaskType::Push, SubTask::None, PointType::PushBalance, {95, 0});
  EXPECT_NEAR(pushing.force.norm(), 10.0, 1e-6);
  EXPECT_FALSE(pushing.flags & command_flags::kBoost);
}

TEST(RobotBrain, ACrowdSpinsRobotsMovingFreelyAndOnlyTaxiingOutranksAvoiding) {
  // Taxiing in a crowd: it spins, and the report stays taxiing (Figure 30
  // ranks taxiing above avoiding).
  RobotBrain taxi(Specialty::Pusher, params());
  ControllerInfo i = working_info(TaskType::Reposition);
  i.collision = true;
  i.taxi_path = std::vector<Vec2>{{100, 0}, {100, 100}};
  auto out = taxi.decide({0, {0, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Taxiing);
  EXPECT_TRUE(std::get<Decision>(out).flags & command_flags::kSpin);

  // Held at the entrance (not released yet) it neither spins nor avoids.
  RobotBrain held(Specialty::Pusher, params());
  i.taxi_path = std::vector<Vec2>{};
  out = held.decide({0, {0, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Waiting);
  EXPECT_FALSE(std::get<Decision>(out).flags & command_flags::kSpin);

  // Going round M in a crowd: avoiding wins the report, the lane the force.
  RobotBrain round = working_brain(Specialty::Pusher);
  const ControllerInfo r = going_round(round, true);
  out = round.decide({5, {80, 0}, {0, 0}}, r);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Avoiding);
  EXPECT_EQ(*std::get<Decision>(out).target, Vec2(80, 50));

  // Pushing at M's balance point in a crowd: it keeps pushing, no spin.
  RobotBrain pusher = working_brain(Specialty::Pusher);
  ControllerInfo p = working_info(TaskType::Push);
  p.collision = true;
  see(p, PointType::PushBalance, {-50, 0}, true);
  out = pusher.decide({5, {-56, 0}, {0, 0}}, p);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Pushing);
  EXPECT_FALSE(std::get<Decision>(out).flags & command_flags::kSpin);
}

TEST(RobotBrain, ACrowdedRobotMovingFreelyPushesAtMostItsCrowdForce) {
  // Blocked on its lane (velocity 0) in a crowd, a robot going round M
  // presses its neighbours with at most crowd_force; out of the crowd, or
  // pushing at its balance point, the same robot gives MAX_FORCE.
  RobotParams cp = params();
  cp.crowd_force = 2.9;
  auto blocked_force = [&](bool crowded) {
    RobotBrain b = working_brain(Specialty::Pusher, cp);
    const ControllerInfo r = going_round(b, crowded);
    Decision d;
    for (std::uint32_t k = 5; k < 60; ++k) {
      auto out = b.decide({k, {80, 0}, {0, 0}}, r);
      EXPECT_TRUE(std::holds_alternative<Decision>(out));
      if (std::holds_alternative<Decision>(out)) d = std::get<Decision>(out);
    }
    return d;
  };
  const Decision crowded = blocked_force(true);
  EXPECT_EQ(crowded.behavior, Behavior::Avoiding);
  EXPECT_NEAR(crowded.force.norm(), 2.9, 1e-6);
  EXPECT_NEAR(blocked_force(false).force.norm(), 10.0, 1e-6);

  RobotBrain pusher = working_brain(Specialty::Pusher, cp);
  ControllerInfo p = working_info(TaskType::Push);
  p.collision = true;
  see(p, PointType::PushBalance, {-50, 0}, true);
  Decision d;
  for (std::uint32_t k = 5; k < 200; ++k) d = std::get<Decision>(pusher.decide({k, {-56, 0}, {0, 0}}, p));
  EXPECT_EQ(d.behavior, Behavior::Pushing);
  EXPECT_NEAR(d.force.norm(), 10.0, 1e-6);
}

TEST(RobotBrain, TheCrowdForceIsHalfMsSlideForceAtMostMaxForce) {
  EXPECT_NEAR(avoiding_crowd_force(5.886, 10.0), 2.943, 1e-9);
  EXPECT_NEAR(avoiding_crowd_force(44.1, 10.0), 10.0, 1e-9);  // a heavy M: no limit below MAX_FORCE
  scenario::Scenario s;
  s.object.mass = 2.0;
  s.object.floor_friction = 0.3;
  s.robots.max_force = 10.0;
  EXPECT_NEAR(RobotParams::from_scenario(s).crowd_force, 0.5 * 0.3 * 2.0 * 9.81, 1e-9);
  RobotParams p = params();
  EXPECT_DOUBLE_EQ(avoiding_force_limit(p, 0.0), 0.0);  // no crowd force: the motion's own limit
  p.crowd_force = 3.0;
  EXPECT_DOUBLE_EQ(avoiding_force_limit(p, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(avoiding_force_limit(p, 1.0), 1.0);
}

TEST(RobotBrain, TheDriveIntegralStartsAfreshOnEachNewTarget) {
  // Stuck against a load on its way to the first waypoint, the integral
  // builds up to MAX_FORCE; the next waypoint, straight on, is a new target:
  // moving at the desired speed already, the robot then needs next to no
  // force, where a carried-over integral would still push with 10 N.
  ControllerInfo i;
  RobotBrain b = detouring_pusher(i);
  see(i, PointType::PushRest, {-75, 0}, false);
  i.reposition_path = std::vector<Vec2>{{80, 50}, {80, 100}};
  double built = 0.0;
  for (std::uint32_t k = 5; k < 60; ++k) {
    auto out = b.decide({k, {80, 0}, {0, 0}}, i);
    ASSERT_TRUE(std::holds_alternative<Decision>(out));
    built = std::get<Decision>(out).force.norm();
  }
  EXPECT_NEAR(built, 10.0, 1e-6) << "stuck: up to MAX_FORCE";
  auto out = b.decide({60, {80, 48}, {0, 50}}, i);  // the first waypoint reached, at full speed
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(*std::get<Decision>(out).target, Vec2(80, 100));
  EXPECT_LT(std::get<Decision>(out).force.norm(), 0.1) << "no integral carried over from the last waypoint";
}

TEST(RobotBrain, ARobotSwitchedOnTheFlyWorksAtItsNewSpecialtysPoint) {
  // Dealt a pusher; the controller now has it hold the right adjusters'
  // work during a realignment to the right: it asks for r_a, not p_u.
  RobotBrain b = working_brain(Specialty::Pusher);
  ControllerInfo i = working_info(TaskType::Push, SubTask::DriftedRight);
  i.specialty = Specialty::RightAdjuster;
  const auto out = b.decide({1, {0, 0}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  EXPECT_EQ(std::get<Needs>(out).targets, std::vector<PointType>{PointType::RightBalance});
  EXPECT_EQ(b.specialty(), Specialty::RightAdjuster);
}

TEST(RobotBrain, ASpareStandingByCountsAsWaitingNotPushing) {
  RobotBrain b = working_brain(Specialty::Pusher);
  ControllerInfo i = working_info(TaskType::Push);
  i.standby = true;
  i.speed_scale = 0.0;  // at its place
  see(i, PointType::PushBalance, {0, -25}, true);
  const auto out = b.decide({1, {0, -24}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Waiting);
  i.standby = false;
  i.speed_scale = 0.6;
  const auto working = b.decide({2, {0, -24}, {0, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(working));
  EXPECT_EQ(std::get<Decision>(working).behavior, Behavior::Pushing);
}

TEST(RobotBrain, ARobotParkedOnARestSlotRidingWithMKeepsItsPace) {
  // The slot rides beside M at 45 px/s (0.75 px a step). Carried, the robot
  // on it at the slot's speed is told to keep that speed; uncarried it
  // would brake to a stop on the slot and trail it by the arrival radius
  // × its share (18 px) at that cruise.
  RobotBrain b = working_brain(Specialty::RightAdjuster);
  ControllerInfo i = working_info(TaskType::Push);
  const auto at = [](std::uint32_t k) { return Vec2(0.75 * k, -58); };
  for (std::uint32_t k = 10; k < 20; ++k) {
    see(i, PointType::RightRest, at(k), true);
    auto out = b.decide({k, at(k), {45, 0}}, i);
    ASSERT_TRUE(std::holds_alternative<Decision>(out));
    EXPECT_EQ(std::get<Decision>(out).behavior, Behavior::Waiting);
    if (k == 10) {
      EXPECT_LT(std::get<Decision>(out).force.x(), -1.0) << "no motion seen yet: it brakes";
    } else {
      EXPECT_NEAR(std::get<Decision>(out).force.norm(), 0.0, 1e-9) << k;
    }
  }
  // A slot 30 px on in one step is a new slot, not motion: nothing carried.
  see(i, PointType::RightRest, at(19) + Vec2(30, 0), true);
  auto out = b.decide({20, at(19) + Vec2(30, 0), {45, 0}}, i);
  ASSERT_TRUE(std::holds_alternative<Decision>(out));
  EXPECT_LT(std::get<Decision>(out).force.x(), -1.0);
}

TEST(RobotBrain, ARestSlotSwungRoundByARotationIsNotCarried) {
  // During a rotation the pusher's rest slot swings round M's centre; the
  // pusher parked on it holds it as a point (brakes onto it) instead of
  // riding the swing.
  RobotBrain b = working_brain(Specialty::Pusher);
  ControllerInfo i = working_info(TaskType::Rotate);
  i.rotation_dir = 1;
  const auto at = [](std::uint32_t k) { return Vec2(0.75 * k, -58); };
  for (std::uint32_t k = 10; k < 14; ++k) {
    see(i, PointType::PushRest, at(k), true);
    auto out = b.decide({k, at(k), {45, 0}}, i);
    ASSERT_TRUE(std::holds_alternative<Decision>(out));
    EXPECT_LT(std::get<Decision>(out).force.x(), -1.0) << k;
  }
}
