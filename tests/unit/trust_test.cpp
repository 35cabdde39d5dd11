// The pure parts of the trust work: who may speak for a robot
// (sender_check) and when a wedged participant is made again (join_watch).

#include "rigorpush/common/join_watch.hpp"
#include "rigorpush/common/sender_check.hpp"

#include <gtest/gtest.h>

namespace rp {
namespace {

WriterGuid guid(std::uint8_t n) {
  WriterGuid g{};
  g[0] = n;
  g[15] = 0x03;
  return g;
}

TEST(SenderCheck, RobotPartitionsRoundTrip) {
  EXPECT_EQ(robot_partition(7), "robot_7");
  EXPECT_EQ(robot_of_partition("robot_7"), std::optional<std::uint16_t>(7));
  EXPECT_EQ(robot_of_partition("robot_65535"), std::optional<std::uint16_t>(65535));
  for (const char* bad : {"robot_", "robot_0", "robot_07", "robot_65536", "robot_1x", "robot_-1", "robot_*", "",
                          "Robot_1", "robot_123456", "xrobot_1"}) {
    EXPECT_FALSE(robot_of_partition(bad).has_value()) << bad;
  }
}

TEST(SenderCheck, ASampleIsTakenOnlyFromItsRobotsWriter) {
  WriterRobots table;
  table.on_discovered(guid(1), {"robot_1"});
  table.on_discovered(guid(2), {"robot_2"});
  table.on_discovered(guid(9), {});                      // the default partition
  table.on_discovered(guid(8), {"robot_1", "robot_2"});  // speaks for no one robot
  EXPECT_EQ(table.check(guid(1), 1), SenderVerdict::Own);
  EXPECT_EQ(table.check(guid(1), 2), SenderVerdict::Other);
  EXPECT_EQ(table.check(guid(2), 2), SenderVerdict::Own);
  EXPECT_EQ(table.check(guid(9), 1), SenderVerdict::Other);
  EXPECT_EQ(table.check(guid(8), 1), SenderVerdict::Other);
  EXPECT_EQ(table.check(guid(5), 1), SenderVerdict::Unannounced);
  table.on_removed(guid(1));
  EXPECT_EQ(table.check(guid(1), 1), SenderVerdict::Unannounced);
  table.on_discovered(guid(2), {"robot_3"});  // a changed QoS is the latest word
  EXPECT_EQ(table.check(guid(2), 2), SenderVerdict::Other);
  EXPECT_EQ(table.size(), 3u);
}

TEST(SenderCheck, RefusalsNameTheirReason) {
  EXPECT_EQ(refused_sender(SenderVerdict::Own), nullptr);
  EXPECT_STREQ(refused_sender(SenderVerdict::Other), "from another robot's writer");
  EXPECT_STREQ(refused_sender(SenderVerdict::Unannounced), "from an unannounced writer");
}

using Clock = JoinWatch::Clock;
using V = JoinWatch::Verdict;
Clock::time_point at(double s) {
  return Clock::time_point(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)));
}

TEST(JoinWatch, LinkedEndsTheWaitAtOnce) {
  JoinWatch w({10.0, 3, 60.0}, at(0));
  EXPECT_EQ(w.observe(false, at(1)), V::Wait);
  EXPECT_EQ(w.observe(true, at(1)), V::Linked);
  EXPECT_EQ(w.observe(true, at(100)), V::Linked);  // linked beats every bound
}

TEST(JoinWatch, RejoinsBackingOffAtMostMaxTimesThenGivesUp) {
  JoinWatch w({10.0, 2, 90.0}, at(0));
  EXPECT_EQ(w.observe(false, at(9.9)), V::Wait);
  EXPECT_EQ(w.observe(false, at(10.0)), V::Rejoin);
  w.rejoined(at(10.5));
  EXPECT_EQ(w.observe(false, at(30.0)), V::Wait);  // twice as long, from the new participant
  EXPECT_EQ(w.observe(false, at(30.5)), V::Rejoin);
  w.rejoined(at(30.5));
  EXPECT_EQ(w.rejoins(), 2);
  EXPECT_EQ(w.observe(false, at(89.0)), V::Wait);  // no third
  EXPECT_EQ(w.observe(false, at(90.0)), V::GiveUp);
}

TEST(JoinWatch, ZeroNeverRejoins) {
  JoinWatch w({0.0, 3, 30.0}, at(0));
  EXPECT_EQ(w.observe(false, at(29.0)), V::Wait);
  EXPECT_EQ(w.observe(false, at(30.0)), V::GiveUp);
}

}  // namespace
}  // namespace rp
