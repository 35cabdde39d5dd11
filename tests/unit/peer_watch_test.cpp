#include "rigorpush/common/peer_watch.hpp"

#include <gtest/gtest.h>

using rp::PeerWatch;
using namespace std::chrono_literals;

TEST(PeerWatch, APeerThatNeverAppearsEndsTheWaitAfterTheJoinBound) {
  const auto t0 = PeerWatch::Clock::now();
  PeerWatch w("controller", "domain 7", {60.0, 10.0}, t0);
  w.observe(false, t0 + 59s);
  EXPECT_FALSE(w.give_up(t0 + 59s));
  const auto why = w.give_up(t0 + 61s);
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "no controller on domain 7 within 60 s: no run to join");
}

TEST(PeerWatch, APresentPeerIsWaitedForAsLongAsItStays) {
  const auto t0 = PeerWatch::Clock::now();
  PeerWatch w("controller", "domain 7", {60.0, 10.0}, t0);
  w.observe(true, t0 + 1s);
  EXPECT_FALSE(w.give_up(t0 + 1000s));
}

TEST(PeerWatch, APeerThatLeftEndsTheWaitAfterTheIdleBound) {
  const auto t0 = PeerWatch::Clock::now();
  PeerWatch w("controller", "domain 7", {60.0, 10.0}, t0);
  w.observe(true, t0 + 1s);
  w.observe(false, t0 + 100s);
  w.observe(false, t0 + 105s);
  EXPECT_FALSE(w.give_up(t0 + 109s));
  const auto why = w.give_up(t0 + 111s);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("the controller left domain 7 11 s ago"), std::string::npos) << *why;
  // It came back: keep waiting.
  w.observe(true, t0 + 112s);
  EXPECT_FALSE(w.give_up(t0 + 200s));
}
