// A robot's side of the lockstep, with an injected clock.
#include "rigorpush/robot/lockstep_follower.hpp"

#include <gtest/gtest.h>

using rp::robot::LockstepFollower;
using State = LockstepFollower::State;
using std::chrono::milliseconds;

namespace {
const LockstepFollower::TimePoint t0{};
}

TEST(LockstepFollower, EachStepIsDecidedOnceARepeatResendsAnOldOneIsDropped) {
  LockstepFollower f(0.2);
  EXPECT_FALSE(f.step().has_value());
  EXPECT_EQ(f.on_state(0), State::New);
  EXPECT_EQ(f.on_state(0), State::Repeat) << "physics re-sent a stalled step";
  EXPECT_EQ(f.on_state(1), State::New);
  EXPECT_EQ(f.on_state(0), State::Old);
  EXPECT_EQ(f.on_state(5), State::New) << "a step skipped (the robot was lost and came back) is still new";
  EXPECT_EQ(*f.step(), 5u);
}

TEST(LockstepFollower, OnlyTheReplyToTheRequestInFlightAnswersIt) {
  LockstepFollower f(0.2);
  const auto first = f.send(t0);
  const auto second = f.send(t0);
  EXPECT_NE(first, second);
  EXPECT_FALSE(f.answers(first)) << "a late reply to an earlier round";
  EXPECT_TRUE(f.answers(second));
}

TEST(LockstepFollower, AnUnansweredRequestGoesAgainEachRetryInterval) {
  LockstepFollower f(0.2);
  f.send(t0);
  EXPECT_FALSE(f.resend_due(t0 + milliseconds(200)));
  EXPECT_TRUE(f.resend_due(t0 + milliseconds(201)));
  EXPECT_FALSE(f.resend_due(t0 + milliseconds(300))) << "the interval counts from the re-send";
  EXPECT_TRUE(f.resend_due(t0 + milliseconds(402)));
  f.send(t0 + milliseconds(500));
  EXPECT_FALSE(f.resend_due(t0 + milliseconds(650))) << "a new request starts its own interval";
}
