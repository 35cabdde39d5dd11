#include "rigorpush/common/traffic.hpp"

#include <gtest/gtest.h>

TEST(TrafficCounter, SumsBytesAndSamplesPerTopicClass) {
  rp::TrafficCounter t;
  t.add("rp/robot_*/state", 28);
  t.add("rp/robot_*/state", 28);
  t.add("rp/world", 100);
  const auto snap = t.snapshot();
  EXPECT_EQ(snap.at("rp/robot_*/state").samples, 2u);
  EXPECT_EQ(snap.at("rp/robot_*/state").bytes, 56u);
  EXPECT_EQ(t.total_bytes(), 156u);
}

TEST(DropCounter, LogsOncePerReasonCountsAll) {
  rp::DropCounter d;
  EXPECT_TRUE(d.note("unknown robot id"));
  EXPECT_FALSE(d.note("unknown robot id"));
  EXPECT_TRUE(d.note("NaN force"));
  EXPECT_EQ(d.total(), 3u);
  EXPECT_EQ(d.by_reason().at("unknown robot id"), 2u);
}
