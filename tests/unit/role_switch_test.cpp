#include "rigorpush/controller/role_switch.hpp"

#include <gtest/gtest.h>

using rp::Specialty;
using rp::SubTask;
using rp::TaskType;
using namespace rp::controller;
using rp::geom::Vec2;

namespace {
constexpr Specialty P = Specialty::Pusher, L = Specialty::LeftAdjuster, R = Specialty::RightAdjuster;
}

TEST(RoleNeeds, EachTaskNeedsTheSpecialtiesItPutsToWork) {
  const RoleNeeds push = role_needs(TaskType::Push, TaskType::Push, SubTask::None);
  EXPECT_TRUE(push.pusher);
  EXPECT_FALSE(push.left || push.right);
  const RoleNeeds right = role_needs(TaskType::Push, TaskType::Push, SubTask::DriftedRight);
  EXPECT_TRUE(right.pusher && right.right && !right.left);
  const RoleNeeds turned = role_needs(TaskType::Push, TaskType::Push, SubTask::TurnedCw);
  EXPECT_TRUE(turned.left && turned.right) << "a reorientation is a couple";
  const RoleNeeds rotate = role_needs(TaskType::Rotate, TaskType::Rotate, SubTask::None);
  EXPECT_TRUE(rotate.left && rotate.right && !rotate.pusher);
  const RoleNeeds before = role_needs(TaskType::Reposition, TaskType::Rotate, SubTask::None);
  EXPECT_TRUE(before.left && before.right) << "the reposition before a rotation stands the couple at its sides";
  const RoleNeeds recentre = role_needs(TaskType::Rotate, TaskType::Rotate, SubTask::TemporaryPush);
  EXPECT_TRUE(recentre.pusher && !recentre.left && !recentre.right);
  const RoleNeeds done = role_needs(TaskType::Done, TaskType::Done, SubTask::None);
  EXPECT_FALSE(done.pusher || done.left || done.right);
}

TEST(RoleSwitch, AFullyMannedTeamNeverSwitches) {
  const std::vector<RoleHolder> team{{1, P, P}, {2, L, L}, {3, R, R}};
  for (SubTask sub : {SubTask::None, SubTask::DriftedLeft, SubTask::DriftedRight, SubTask::TurnedCcw}) {
    EXPECT_TRUE(switch_roles(role_needs(TaskType::Push, TaskType::Push, sub), team).empty());
  }
  EXPECT_TRUE(switch_roles(role_needs(TaskType::Rotate, TaskType::Rotate, SubTask::None), team).empty());
}

TEST(RoleSwitch, TheAdjusterOfATeamOfTwoGoesWhereTheDriftIs) {
  const auto sw = switch_roles(role_needs(TaskType::Push, TaskType::Push, SubTask::DriftedRight), {{1, P, P}, {2, L, L}});
  ASSERT_EQ(sw.size(), 1u);
  EXPECT_EQ(sw[0].id, 2);
  EXPECT_EQ(sw[0].to, R);
  EXPECT_TRUE(switch_roles(role_needs(TaskType::Push, TaskType::Push, SubTask::None), {{1, P, P}, {2, L, R}}).empty())
      << "it stays where it was last needed";
}

TEST(RoleSwitch, ThePusherMansTheCoupleAndComesBackToPush) {
  const auto rot = switch_roles(role_needs(TaskType::Rotate, TaskType::Rotate, SubTask::None), {{1, P, P}, {2, L, L}});
  ASSERT_EQ(rot.size(), 1u);
  EXPECT_EQ(rot[0].id, 1);
  EXPECT_EQ(rot[0].to, R);
  const auto push = switch_roles(role_needs(TaskType::Reposition, TaskType::Push, SubTask::None), {{1, P, R}, {2, L, L}});
  ASSERT_EQ(push.size(), 1u);
  EXPECT_EQ(push[0].id, 1) << "the robot dealt the pusher's work takes it back";
  EXPECT_EQ(push[0].to, P);
}

TEST(RoleSwitch, NobodyIsTakenFromWorkTheStepNeeds) {
  // A reorientation's couple needs both sides, and the push its pusher: a
  // team of two cannot man three, so the pusher keeps pushing.
  const auto sw = switch_roles(role_needs(TaskType::Push, TaskType::Push, SubTask::TurnedCw), {{1, P, P}, {2, L, L}});
  EXPECT_TRUE(sw.empty());
}

TEST(RoleSwitch, TheLargestIdleTeamLendsItsLowestId) {
  const std::vector<RoleHolder> team{{1, P, P}, {4, P, P}, {7, P, P}, {2, L, L}};
  const auto sw = switch_roles(role_needs(TaskType::Rotate, TaskType::Rotate, SubTask::None), team);
  ASSERT_EQ(sw.size(), 1u);
  EXPECT_EQ(sw[0].id, 1);
  EXPECT_EQ(sw[0].to, R);
}

TEST(NearestDeal, AfterATurnTheTeamBesideTheNewBackEdgePushes) {
  // M at the origin, pushed east until now: pushers west, left adjusters
  // north, right adjusters south. The next push goes north: its pushers'
  // rest point is south, its left adjusters' west, its right adjusters'
  // east. The old right adjusters push, the old pushers adjust on the
  // left, and only the old left adjusters go round (north to east).
  const std::array<std::vector<rp::geom::Vec2>, 3> teams{
      std::vector<rp::geom::Vec2>{{-80, 0}, {-80, 10}}, std::vector<rp::geom::Vec2>{{0, 70}}, std::vector<rp::geom::Vec2>{{0, -70}}};
  const std::array<rp::geom::Vec2, 3> rest{rp::geom::Vec2{0, -70}, rp::geom::Vec2{-80, 0}, rp::geom::Vec2{80, 0}};
  const auto to = nearest_deal(teams, rest, 1);
  EXPECT_EQ(to[0], L);
  EXPECT_EQ(to[1], R);
  EXPECT_EQ(to[2], P);
}

TEST(NearestDeal, TiesKeepTheDealAndThePushersKeepTheirForce) {
  const std::array<std::vector<rp::geom::Vec2>, 3> same{std::vector<rp::geom::Vec2>{{0, 0}}, std::vector<rp::geom::Vec2>{{0, 0}},
                                                        std::vector<rp::geom::Vec2>{{0, 0}}};
  const std::array<rp::geom::Vec2, 3> rest{rp::geom::Vec2{10, 0}, rp::geom::Vec2{0, 10}, rp::geom::Vec2{-10, 0}};
  EXPECT_EQ(nearest_deal(same, rest, 1), (std::array<Specialty, 3>{P, L, R}));
  // The south team is nearest the pushers' rest point but has one robot,
  // and M needs two pushers: the two-robot team keeps pushing.
  const std::array<std::vector<rp::geom::Vec2>, 3> teams{
      std::vector<rp::geom::Vec2>{{-80, 0}, {-80, 10}}, std::vector<rp::geom::Vec2>{{0, 70}}, std::vector<rp::geom::Vec2>{{0, -70}}};
  const std::array<rp::geom::Vec2, 3> north{rp::geom::Vec2{0, -70}, rp::geom::Vec2{-80, 0}, rp::geom::Vec2{80, 0}};
  EXPECT_EQ(nearest_deal(teams, north, 2)[0], P);
}

TEST(ReinforceCouple, TheNearestPushersJoinTheSidesInTurnAndEnoughStayToPush) {
  // Left point at (0, 50), right at (0, -50). Pushers 1..5 stand at
  // y = 40, 30, -45, -10, 20: the left side takes 1 then 2, the right 3.
  const std::vector<FreePusher> pushers{{1, {0, 40}}, {2, {0, 30}}, {3, {0, -45}}, {4, {0, -10}}, {5, {0, 20}}};
  const auto calls = reinforce_couple({2, 1}, pushers, {Vec2(0, 50), Vec2(0, -50)}, 1);
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0].id, 1);
  EXPECT_EQ(calls[0].to, L);
  EXPECT_EQ(calls[1].id, 3);
  EXPECT_EQ(calls[1].to, R);
  EXPECT_EQ(calls[2].id, 2);
  EXPECT_EQ(calls[2].to, L);
  // Keeping four of the five pushers, only one goes, to the left first.
  const auto few = reinforce_couple({2, 1}, pushers, {Vec2(0, 50), Vec2(0, -50)}, 4);
  ASSERT_EQ(few.size(), 1u);
  EXPECT_EQ(few[0].id, 1);
  EXPECT_TRUE(reinforce_couple({0, 0}, pushers, {Vec2(0, 50), Vec2(0, -50)}, 0).empty()) << "a light M's couple";
}
