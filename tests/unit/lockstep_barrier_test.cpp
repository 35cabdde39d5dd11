// The lockstep protocol's rules, with an injected clock.
#include "rigorpush/physics/lockstep_barrier.hpp"

#include <gtest/gtest.h>

using namespace rp::physics;
using Kind = LockstepBarrier::Decision::Kind;
using V = LockstepBarrier::Verdict;
using std::chrono::milliseconds;

namespace {
const LockstepBarrier::TimePoint t0{};

LockstepParams params() {
  LockstepParams p;
  p.robot_timeout_s = 1.0;
  p.resend_s = 0.2;
  p.first_resend_s = 0.02;
  return p;
}

LockstepBarrier with_members(std::initializer_list<std::uint16_t> ids) {
  LockstepBarrier b(params());
  for (auto id : ids) b.join(id);
  return b;
}
}  // namespace

TEST(LockstepBarrier, StepsOnceEveryMemberAnswered) {
  LockstepBarrier b = with_members({1, 2, 3});
  b.begin_step(0, t0);
  EXPECT_EQ(b.offer(1, 0), V::Answer);
  EXPECT_EQ(b.offer(3, 0), V::Answer);
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.poll(t0 + milliseconds(1)).kind, Kind::Wait);
  EXPECT_EQ(b.offer(2, 0), V::Answer);
  EXPECT_TRUE(b.complete());
  const auto d = b.poll(t0 + milliseconds(2));
  EXPECT_EQ(d.kind, Kind::Step);
  EXPECT_TRUE(d.lost.empty());
}

TEST(LockstepBarrier, RepeatsAreIdempotentAndNoFault) {
  LockstepBarrier b = with_members({1, 2});
  b.begin_step(4, t0);
  EXPECT_EQ(b.offer(1, 4), V::Answer);
  EXPECT_EQ(b.offer(1, 4), V::Repeat);  // a second answer after a re-sent state
  EXPECT_EQ(b.offer(2, 4), V::Answer);
  b.begin_step(5, t0 + milliseconds(16));
  // Member 1 answers step 4's re-send once more after step 5 is out.
  EXPECT_EQ(b.offer(1, 4), V::Repeat);
  EXPECT_FALSE(b.complete()) << "a repeat of step 4 is no answer to step 5";
}

TEST(LockstepBarrier, PastFutureAndUnknownSamplesAreRefused) {
  LockstepBarrier b = with_members({1});
  EXPECT_EQ(b.offer(1, 0), V::Unknown) << "before the first step nobody is a member yet";
  b.begin_step(0, t0);
  EXPECT_EQ(b.offer(9, 0), V::Unknown);
  EXPECT_EQ(b.offer(1, 1), V::Future);
  b.offer(1, 0);
  b.begin_step(1, t0);
  b.offer(1, 1);
  b.begin_step(2, t0);
  b.begin_step(3, t0);  // member 1 never answered step 2
  EXPECT_EQ(b.offer(1, 2), V::Past);
  EXPECT_EQ(b.offer(1, 0), V::Past) << "only the last answered step repeats";
  EXPECT_EQ(b.offer(1, 1), V::Repeat);
}

TEST(LockstepBarrier, ResendsToTheSilentOnScheduleAndSoonerForStepZero) {
  LockstepBarrier b = with_members({1, 2});
  b.begin_step(0, t0);
  b.offer(1, 0);
  EXPECT_EQ(b.poll(t0 + milliseconds(15)).kind, Kind::Wait);
  const auto d = b.poll(t0 + milliseconds(25));  // step 0: 20 ms
  ASSERT_EQ(d.kind, Kind::Resend);
  EXPECT_EQ(d.silent, std::vector<std::uint16_t>{2});
  EXPECT_EQ(b.poll(t0 + milliseconds(40)).kind, Kind::Wait) << "the interval counts from the re-send";
  EXPECT_EQ(b.poll(t0 + milliseconds(50)).kind, Kind::Resend);
  EXPECT_EQ(b.resends(), 2u);

  b.offer(2, 0);
  b.begin_step(1, t0 + milliseconds(60));
  EXPECT_EQ(b.poll(t0 + milliseconds(100)).kind, Kind::Wait) << "later steps: 200 ms";
  EXPECT_EQ(b.poll(t0 + milliseconds(261)).kind, Kind::Resend);
}

TEST(LockstepBarrier, ASilentMemberIsLostAfterTheTimeoutAndTheStepGoesOn) {
  LockstepBarrier b = with_members({1, 2, 3});
  b.begin_step(7, t0);
  b.offer(2, 7);
  EXPECT_NE(b.poll(t0 + milliseconds(999)).kind, Kind::Step);
  const auto d = b.poll(t0 + milliseconds(1001));
  ASSERT_EQ(d.kind, Kind::Step);
  EXPECT_EQ(d.lost, (std::vector<std::uint16_t>{1, 3}));
  EXPECT_TRUE(b.is_lost(1));
  EXPECT_EQ(b.active(), std::vector<std::uint16_t>{2});
  b.begin_step(8, t0 + milliseconds(1002));
  EXPECT_EQ(b.offer(1, 8), V::Lost);
  EXPECT_EQ(b.offer(2, 8), V::Answer);
  EXPECT_EQ(b.poll(t0 + milliseconds(1003)).kind, Kind::Step) << "the lost are not waited for";
}

TEST(LockstepBarrier, AJoinerEntersAtTheNextStepBoundary) {
  LockstepBarrier b = with_members({1});
  b.begin_step(10, t0);
  b.join(5);
  EXPECT_TRUE(b.is_member(5));
  EXPECT_EQ(b.offer(5, 10), V::Unknown) << "not a member of the step under way";
  b.offer(1, 10);
  EXPECT_EQ(b.poll(t0).kind, Kind::Step) << "the step under way does not wait for the joiner";
  b.begin_step(11, t0);
  EXPECT_EQ(b.active(), (std::vector<std::uint16_t>{1, 5}));
  b.offer(1, 11);
  EXPECT_FALSE(b.complete()) << "from step 11 on the joiner is waited for";
  EXPECT_EQ(b.offer(5, 11), V::Answer);
  EXPECT_TRUE(b.complete());
}

TEST(LockstepBarrier, NothingToDoBeforeTheFirstStep) {
  LockstepBarrier b = with_members({1});
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.poll(t0 + std::chrono::seconds(60)).kind, Kind::Wait);
  EXPECT_FALSE(b.step().has_value());
}

TEST(StartGate, OpensWhenAllMatchedOrAfterTheTimeout) {
  StartGate g(1.0);
  EXPECT_FALSE(g.open(true, t0)) << "not before the fleet is dealt";
  g.request(t0);
  g.request(t0 + milliseconds(500));  // the first request counts
  EXPECT_FALSE(g.open(false, t0 + milliseconds(900)));
  EXPECT_TRUE(g.open(true, t0 + milliseconds(10)));
  EXPECT_TRUE(g.open(false, t0 + milliseconds(1001)));
}

TEST(LockstepBarrier, StepZeroWaitsLongerForMembersThatNeverAnsweredThanALaterStep) {
  LockstepParams p = params();
  p.first_answer_timeout_s = 3.0;
  LockstepBarrier b(p);
  for (int id : {1, 2, 3}) b.join(static_cast<std::uint16_t>(id));
  b.begin_step(0, t0);
  b.offer(2, 0);
  EXPECT_NE(b.poll(t0 + milliseconds(1001)).kind, Kind::Step) << "still matching: not lost at the robot timeout";
  EXPECT_NE(b.poll(t0 + milliseconds(2999)).kind, Kind::Step);
  const auto d = b.poll(t0 + milliseconds(3001));
  ASSERT_EQ(d.kind, Kind::Step);
  EXPECT_EQ(d.lost, (std::vector<std::uint16_t>{1, 3}));
  EXPECT_DOUBLE_EQ(d.timeout_s, 3.0);

  // Later, a joiner that never answered has the robot timeout like everyone.
  b.join(4);
  b.begin_step(5, t0 + milliseconds(4000));
  b.offer(2, 5);
  const auto later = b.poll(t0 + milliseconds(5001));
  ASSERT_EQ(later.kind, Kind::Step);
  EXPECT_EQ(later.lost, (std::vector<std::uint16_t>{4}));
  EXPECT_DOUBLE_EQ(later.timeout_s, 1.0);
}
