// The arbiter of Figure 30: priority order, lazy asking, Avoiding on top.
#include "rigorpush/robot/arbiter.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace rp;
using namespace rp::robot;

namespace {
Proposal propose_as(Behavior b, bool avoidable = false) {
  Proposal p;
  p.behavior = b;
  p.motion.avoidable = avoidable;
  return p;
}
}  // namespace

TEST(Arbiter, PriorityIsFigure30sOrder) {
  EXPECT_EQ(kPriority.front(), Behavior::Taxiing);
  EXPECT_EQ(kPriority.back(), Behavior::Waiting);
  EXPECT_LT(priority_of(Behavior::Avoiding), priority_of(Behavior::Repositioning));
  EXPECT_LT(priority_of(Behavior::Repositioning), priority_of(Behavior::Reorientation));
  EXPECT_LT(priority_of(Behavior::Reorientation), priority_of(Behavior::Realignment));
  EXPECT_LT(priority_of(Behavior::Realignment), priority_of(Behavior::Pushing));
  EXPECT_LT(priority_of(Behavior::Pushing), priority_of(Behavior::Rotating));
  std::set<Behavior> all(kPriority.begin(), kPriority.end());
  EXPECT_EQ(all.size(), static_cast<std::size_t>(Behavior::Count)) << "every behaviour has one place";
}

TEST(Arbiter, TheHighestBehaviourThatAppliesWinsAndLowerOnesAreNotAsked) {
  for (std::size_t w = 0; w < kPriority.size(); ++w) {
    if (kPriority[w] == Behavior::Avoiding) continue;
    std::vector<Behavior> asked;
    auto out = Arbiter::arbitrate(
        [&](Behavior b) -> Outcome {
          asked.push_back(b);
          if (priority_of(b) >= static_cast<int>(w)) return propose_as(b);  // it and all below apply
          return {};
        },
        [](const Motion&) { return false; });
    ASSERT_TRUE(std::holds_alternative<Arbitration>(out));
    EXPECT_EQ(std::get<Arbitration>(out).winner, kPriority[w]);
    EXPECT_EQ(asked.back(), kPriority[w]) << "nothing below the winner is asked";
  }
}

TEST(Arbiter, ABehaviourThatNeedsToKnowMoreStopsTheRound) {
  std::vector<Behavior> asked;
  auto out = Arbiter::arbitrate(
      [&](Behavior b) -> Outcome {
        asked.push_back(b);
        if (b == Behavior::Repositioning) return Needs{query::kRepositionPath, {}, PointType::PushRest};
        return b == Behavior::Pushing ? Outcome{propose_as(b)} : Outcome{};
      },
      [](const Motion&) { return false; });
  ASSERT_TRUE(std::holds_alternative<Needs>(out));
  EXPECT_EQ(std::get<Needs>(out).queries, query::kRepositionPath);
  EXPECT_EQ(asked, (std::vector<Behavior>{Behavior::Taxiing, Behavior::Repositioning}));
}

TEST(Arbiter, AvoidingRidesOnTheForceWinnerAndOutranksAllButTaxiing) {
  const Arbitration reposition = Arbiter::compose(propose_as(Behavior::Repositioning, true), true);
  EXPECT_EQ(reposition.winner, Behavior::Avoiding);
  EXPECT_TRUE(reposition.spin);
  const Arbitration waiting = Arbiter::compose(propose_as(Behavior::Waiting, true), true);
  EXPECT_EQ(waiting.winner, Behavior::Avoiding);
  const Arbitration taxi = Arbiter::compose(propose_as(Behavior::Taxiing, true), true);
  EXPECT_EQ(taxi.winner, Behavior::Taxiing) << "taxiing outranks avoiding";
  EXPECT_TRUE(taxi.spin) << "but nothing above avoiding claims the spin";
  const Arbitration calm = Arbiter::compose(propose_as(Behavior::Repositioning, true), false);
  EXPECT_EQ(calm.winner, Behavior::Repositioning);
  EXPECT_FALSE(calm.spin);
}

TEST(Arbiter, AvoidingIsAskedAboutTheWinnersMotion) {
  bool asked_about_pushing = false;
  auto out = Arbiter::arbitrate(
      [&](Behavior b) -> Outcome { return b == Behavior::Pushing ? Outcome{propose_as(b, false)} : Outcome{}; },
      [&](const Motion& m) {
        asked_about_pushing = !m.avoidable;
        return m.avoidable;
      });
  ASSERT_TRUE(std::holds_alternative<Arbitration>(out));
  EXPECT_TRUE(asked_about_pushing);
  EXPECT_EQ(std::get<Arbitration>(out).winner, Behavior::Pushing);
  EXPECT_FALSE(std::get<Arbitration>(out).spin);
}
