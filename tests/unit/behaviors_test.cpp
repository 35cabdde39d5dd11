// One suite per behaviour of thesis §4.3.1: when it applies, what it asks
// for, what it commands.
#include "rigorpush/robot/behaviors.hpp"

#include <gtest/gtest.h>

using namespace rp;
using namespace rp::robot;
using geom::Vec2;

namespace {
struct Fixture {
  RobotParams params;
  SelfState self{7, {0, 0}, {0, 0}};
  ControllerInfo info;
  bool crowded = false;
  Situation situation(Specialty s = Specialty::Pusher) const { return {self, info, s, params, crowded}; }
  void see(PointType t, Vec2 at, bool visible = true) {
    info.points[t] = at;
    info.visibility_of = t;
    info.visible = visible;
  }
};

const Proposal& proposal(const Outcome& o) {
  EXPECT_TRUE(std::holds_alternative<Proposal>(o));
  static const Proposal none{};
  return std::holds_alternative<Proposal>(o) ? std::get<Proposal>(o) : none;
}
bool applies(const Outcome& o) { return !std::holds_alternative<std::monostate>(o); }
}  // namespace

TEST(Taxiing, HoldsItsSpawnUntilReleasedThenFollowsThePathToItsEnd) {
  Fixture f;
  f.self.position = {5, 5};
  Taxiing t;
  EXPECT_TRUE(t.needs_path(f.info));
  f.info.taxi_path = std::vector<Vec2>{};
  EXPECT_FALSE(t.needs_path(f.info));
  Proposal p = proposal(t.propose(f.situation()));
  EXPECT_EQ(p.behavior, Behavior::Waiting) << "not released: it waits at the entrance";
  EXPECT_EQ(p.motion.target, Vec2(5, 5));
  EXPECT_FALSE(p.motion.avoidable) << "a robot held at the entrance does not spin";
  f.info.taxi_path = std::vector<Vec2>{{8, 5}, {100, 5}, {100, 100}};
  p = proposal(t.propose(f.situation()));
  EXPECT_EQ(p.behavior, Behavior::Taxiing);
  EXPECT_EQ(p.motion.target, Vec2(100, 5)) << "a waypoint within a diameter is passed";
  EXPECT_FALSE(p.motion.arrive);
  EXPECT_TRUE(p.motion.avoidable);
  f.self.position = {100, 6};
  p = proposal(t.propose(f.situation()));
  EXPECT_TRUE(p.motion.arrive) << "the last waypoint is arrived at";
  f.self.position = {100, 99};
  EXPECT_FALSE(applies(t.propose(f.situation())));
  EXPECT_EQ(t.phase(), Taxiing::Phase::Done);
}

TEST(Taxiing, AsksAgainWhenARepositionMovesItsRestSlotAndKeepsItsPathUntilGivenOne) {
  // Sent in a rotation to the turn's rest slot; the turn ends while it is
  // on the way and the reposition's slots are elsewhere.
  Fixture f;
  f.info.task = TaskType::Rotate;
  f.info.taxi_path = std::vector<Vec2>{{100, 0}, {200, 0}};
  Taxiing t;
  EXPECT_EQ(proposal(t.propose(f.situation())).motion.target, Vec2(100, 0));
  f.info.taxi_path.reset();
  f.info.task = TaskType::Push;  // a push keeps its reposition's slots
  EXPECT_TRUE(std::holds_alternative<Proposal>(t.propose(f.situation())));
  f.info.task = TaskType::Reposition;
  const Outcome asked = t.propose(f.situation());
  ASSERT_TRUE(std::holds_alternative<Needs>(asked)) << "the rest slot moved: it asks for a path";
  EXPECT_EQ(std::get<Needs>(asked).queries, query::kTaxiPath);
  f.info.taxi_path = std::vector<Vec2>{};
  EXPECT_EQ(proposal(t.propose(f.situation())).motion.target, Vec2(100, 0))
      << "no path given this step: it goes on along the old one";
  f.info.taxi_path.reset();
  EXPECT_TRUE(std::holds_alternative<Needs>(t.propose(f.situation()))) << "and asks again";
  f.info.taxi_path = std::vector<Vec2>{{0, 100}, {0, 200}};
  EXPECT_EQ(proposal(t.propose(f.situation())).motion.target, Vec2(0, 100)) << "the new path";
  f.info.taxi_path.reset();
  EXPECT_TRUE(std::holds_alternative<Proposal>(t.propose(f.situation()))) << "asked once a reposition";
}

TEST(Avoiding, SpinsACrowdedRobotMovingFreelyOnly) {
  Fixture f;
  Motion free_motion;
  free_motion.avoidable = true;
  Motion at_m;
  EXPECT_FALSE(avoiding_applies(f.situation(), free_motion));
  f.crowded = true;
  EXPECT_TRUE(avoiding_applies(f.situation(), free_motion));
  EXPECT_FALSE(avoiding_applies(f.situation(), at_m)) << "pressed against M it keeps pushing";
}

TEST(Repositioning, AHiddenTargetAsksForALaneThenFollowsItClosely) {
  Fixture f;
  f.see(PointType::PushBalance, {-50, 0}, false);
  f.self.position = {80, 0};
  Repositioning r;
  const Want w = wanted_point(Specialty::Pusher, TaskType::Push, SubTask::None, 0);
  Outcome o = r.propose(f.situation(), w);
  ASSERT_TRUE(std::holds_alternative<Needs>(o));
  EXPECT_TRUE(std::get<Needs>(o).queries & query::kRepositionPath);
  EXPECT_EQ(std::get<Needs>(o).visibility_target, PointType::PushBalance);
  f.info.reposition_path = std::vector<Vec2>{{81, 1}, {80, 50}, {-80, 50}};
  const Proposal p = proposal(r.propose(f.situation(), w));
  EXPECT_EQ(p.behavior, Behavior::Repositioning);
  EXPECT_EQ(p.motion.target, Vec2(80, 50)) << "a waypoint within 0.3 diameters is passed";
  EXPECT_TRUE(p.motion.avoidable);
  EXPECT_EQ(p.motion.key.kind, DriveTarget::LaneWaypoint);
  f.info.reposition_path.reset();
  f.self.step += 10;
  EXPECT_TRUE(std::holds_alternative<Proposal>(r.propose(f.situation(), w))) << "a fresh path is kept";
}

TEST(Repositioning, AnEmptyLaneMeansHoldWhereItStandsForItsTurn) {
  Fixture f;
  f.see(PointType::LeftRest, {0, 60}, false);
  f.self.position = {30, -20};
  f.info.reposition_path = std::vector<Vec2>{};
  Repositioning r;
  const Want w{PointType::LeftRest, Behavior::Repositioning, false};
  Proposal p = proposal(r.propose(f.situation(Specialty::LeftAdjuster), w));
  EXPECT_EQ(p.motion.key.kind, DriveTarget::TurnHold);
  EXPECT_EQ(p.motion.target, Vec2(30, -20));
  f.self.position = {31, -20};  // brushed aside: it goes back to where it held
  p = proposal(r.propose(f.situation(Specialty::LeftAdjuster), w));
  EXPECT_EQ(p.motion.target, Vec2(30, -20));
}

TEST(Repositioning, ARestPointInViewIsGoneToUntilParked) {
  Fixture f;
  f.see(PointType::RightRest, {0, -58});
  Repositioning r;
  const Want w{PointType::RightRest, Behavior::Repositioning, false};
  const Proposal p = proposal(r.propose(f.situation(Specialty::RightAdjuster), w));
  EXPECT_TRUE(p.motion.arrive);
  EXPECT_EQ(p.motion.speed, f.params.max_speed);
  f.self.position = {1, -57};
  EXPECT_FALSE(applies(r.propose(f.situation(Specialty::RightAdjuster), w))) << "parked: waiting's";
  const Want push{PointType::PushBalance, Behavior::Pushing, true};
  EXPECT_FALSE(applies(r.propose(f.situation(), push))) << "in view, another behaviour's point";
}

TEST(Reorientation, TheAdjustersFormACoupleAndThePushersStandBack) {
  EXPECT_EQ(reorientation_want(Specialty::LeftAdjuster, TaskType::Push, SubTask::TurnedCw)->point,
            PointType::LeftRotCcw);
  EXPECT_EQ(reorientation_want(Specialty::RightAdjuster, TaskType::Push, SubTask::TurnedCcw)->point,
            PointType::RightRotCw);
  EXPECT_EQ(reorientation_want(Specialty::Pusher, TaskType::Push, SubTask::TurnedCw)->point, PointType::PushRest);
  EXPECT_FALSE(reorientation_want(Specialty::LeftAdjuster, TaskType::Push, SubTask::DriftedLeft));
  EXPECT_FALSE(reorientation_want(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::TurnedCw));
}

TEST(Reorientation, AStalledCoupleRobotPressedAgainstMBoostsAMovingOneDoesNot) {
  Fixture f;
  f.see(PointType::RightRotCcw, {5, 0});
  f.info.speed_scale = 0.2;
  const Want w = *reorientation_want(Specialty::RightAdjuster, TaskType::Push, SubTask::TurnedCw);
  const Proposal p = proposal(reorientation(f.situation(Specialty::RightAdjuster), w));
  EXPECT_EQ(p.behavior, Behavior::Reorientation);
  EXPECT_EQ(p.motion.force_limit, 2.0 * f.params.max_force);
  EXPECT_FALSE(p.motion.avoidable);
  f.self.velocity = {10, 0};  // turning M at its desired speed
  EXPECT_EQ(proposal(reorientation(f.situation(Specialty::RightAdjuster), w)).motion.force_limit, 0.0);
}

TEST(Realignment, TheSideCDriftedToPushesTheOtherRests) {
  EXPECT_EQ(*realignment_want(Specialty::LeftAdjuster, TaskType::Push, SubTask::DriftedLeft),
            (Want{PointType::LeftBalance, Behavior::Realignment, true}));
  EXPECT_EQ(*realignment_want(Specialty::LeftAdjuster, TaskType::Push, SubTask::DriftedRight),
            (Want{PointType::LeftRest, Behavior::Realignment, false}));
  EXPECT_EQ(*realignment_want(Specialty::RightAdjuster, TaskType::Push, SubTask::DriftedRight),
            (Want{PointType::RightBalance, Behavior::Realignment, true}));
  EXPECT_EQ(realignment_want(Specialty::Pusher, TaskType::Push, SubTask::DriftedLeft)->point, PointType::PushBalance);
  EXPECT_FALSE(realignment_want(Specialty::Pusher, TaskType::Push, SubTask::None));
  Fixture f;
  f.see(PointType::LeftBalance, {0, 33});
  f.self.position = {0, 60};
  f.info.speed_scale = 0.5;
  const Want w = *realignment_want(Specialty::LeftAdjuster, TaskType::Push, SubTask::DriftedLeft);
  const Proposal p = proposal(realignment(f.situation(Specialty::LeftAdjuster), w));
  EXPECT_EQ(p.motion.speed, 50.0) << "27 px off its point: it closes at MAX_SPEED";
  EXPECT_FALSE(p.motion.arrive) << "a balance point is pushed against, not parked at";
  f.self.position = {0, 44};  // 11 px off: 3 px of gap to touching, at 30 px/s
  EXPECT_NEAR(proposal(realignment(f.situation(Specialty::LeftAdjuster), w)).motion.speed, 30.0, 1e-9);
  f.self.position = {0, 40};  // touching: the controller's share, however far M moves from it
  EXPECT_EQ(proposal(realignment(f.situation(Specialty::LeftAdjuster), w)).motion.speed, 25.0)
      << "a balance point is pushed at the controller's speed share";
  f.info.speed_scale = 0.0;
  f.self.position = {0, 60};
  EXPECT_EQ(proposal(realignment(f.situation(Specialty::LeftAdjuster), w)).motion.speed, 0.0)
      << "told to stand, it does not close either";
}

TEST(Realignment, APusherToldToStandYieldsToM) {
  // Its share 0: it holds its point with a tenth of MAX_FORCE, not braced
  // at all of it against the adjuster's correction.
  Fixture f;
  f.see(PointType::PushBalance, {-5, 0});
  f.info.speed_scale = 0.0;
  const Want w = *realignment_want(Specialty::Pusher, TaskType::Push, SubTask::DriftedRight);
  const Proposal p = proposal(realignment(f.situation(), w));
  EXPECT_EQ(p.motion.speed, 0.0);
  EXPECT_DOUBLE_EQ(p.motion.force_limit, 0.1 * f.params.max_force);
  f.info.speed_scale = 0.3;
  EXPECT_EQ(proposal(realignment(f.situation(), w)).motion.force_limit, 0.0) << "pushing: all of MAX_FORCE";
}

TEST(Pushing, PushersPushAtTheBalancePointAlsoInTheTemporaryPush) {
  EXPECT_EQ(pushing_want(Specialty::Pusher, TaskType::Push, SubTask::None)->point, PointType::PushBalance);
  EXPECT_EQ(pushing_want(Specialty::Pusher, TaskType::Rotate, SubTask::TemporaryPush)->point, PointType::PushBalance);
  EXPECT_FALSE(pushing_want(Specialty::Pusher, TaskType::Push, SubTask::TurnedCw));
  EXPECT_FALSE(pushing_want(Specialty::LeftAdjuster, TaskType::Push, SubTask::None)) << "adjusters stand by";
  EXPECT_EQ(wanted_point(Specialty::LeftAdjuster, TaskType::Push, SubTask::None, 0),
            (Want{PointType::LeftRest, Behavior::Repositioning, false}));
  Fixture f;
  f.see(PointType::PushBalance, {100, 0});
  f.info.speed_scale = 7.0;  // out of range: clamped
  const Proposal p = proposal(pushing(f.situation(), *pushing_want(Specialty::Pusher, TaskType::Push, SubTask::None)));
  EXPECT_EQ(p.behavior, Behavior::Pushing);
  EXPECT_EQ(p.motion.speed, f.params.max_speed);
  EXPECT_EQ(p.motion.force_limit, 0.0) << "no boost for a pusher";
}

TEST(Rotating, AdjustersTurnMByACoupleInTheRotationsDirection) {
  EXPECT_EQ(rotating_want(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::None, +1)->point, PointType::LeftRotCcw);
  EXPECT_EQ(rotating_want(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::None, -1)->point, PointType::LeftRotCw);
  EXPECT_EQ(rotating_want(Specialty::RightAdjuster, TaskType::Rotate, SubTask::None, +1)->point,
            PointType::RightRotCcw);
  EXPECT_EQ(rotating_want(Specialty::Pusher, TaskType::Rotate, SubTask::None, +1)->point, PointType::PushRest);
  EXPECT_FALSE(rotating_want(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::TemporaryPush, +1));
  Fixture f;
  f.see(PointType::LeftRotCcw, {5, 0});
  const Want w = *rotating_want(Specialty::LeftAdjuster, TaskType::Rotate, SubTask::None, +1);
  EXPECT_EQ(proposal(rotating(f.situation(Specialty::LeftAdjuster), w)).motion.force_limit, 2.0 * f.params.max_force)
      << "a rotation's couple boosts whenever pressed against M";
  f.see(PointType::LeftRotCcw, {50, 0});
  EXPECT_EQ(proposal(rotating(f.situation(Specialty::LeftAdjuster), w)).motion.force_limit, 0.0);
}

TEST(Waiting, AppliesOnlyWhenParkedAtARestPoint) {
  Fixture f;
  const Want rest{PointType::PushRest, Behavior::Rotating, false};
  f.see(PointType::PushRest, {14, 0});
  EXPECT_TRUE(applies(waiting(f.situation(), rest)));
  EXPECT_EQ(proposal(waiting(f.situation(), rest)).behavior, Behavior::Waiting);
  EXPECT_FALSE(applies(rotating(f.situation(), rest))) << "a parked robot has no work";
  f.see(PointType::PushRest, {16, 0});
  EXPECT_FALSE(applies(waiting(f.situation(), rest)));
  EXPECT_TRUE(applies(rotating(f.situation(), rest)));
  const Want balance{PointType::PushBalance, Behavior::Pushing, true};
  f.see(PointType::PushBalance, {1, 0});
  EXPECT_FALSE(applies(waiting(f.situation(), balance))) << "a balance point is never parked at";
}
