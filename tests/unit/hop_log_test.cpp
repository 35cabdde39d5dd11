// The hop log: silent when off, one CSV row per event in order when on.
#include "rigorpush/common/hop_log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(HopLog, WritesNothingWhenOff) {
  const fs::path dir = fs::temp_directory_path() / "rp_hop_log_off";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    rp::HopLog log("", "robot_1");
    EXPECT_FALSE(log.enabled());
    log.record(rp::Hop::RobotState, 3);
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(HopLog, WritesOneRowPerEventInOrderWithAMonotonicClock) {
  const fs::path dir = fs::temp_directory_path() / "rp_hop_log_on";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    rp::HopLog log(dir.string(), "robot_7");
    log.record(rp::Hop::RobotState, 41);
    log.record(rp::Hop::RobotRequest, 41);
    log.record(rp::Hop::RobotCommand, 41);
  }
  std::ifstream in(dir / "hops_robot_7.csv");
  std::string header, a, b, c, rest;
  std::getline(in, header);
  std::getline(in, a);
  std::getline(in, b);
  std::getline(in, c);
  EXPECT_FALSE(std::getline(in, rest));
  EXPECT_EQ(header, "step,hop,t_ns");
  EXPECT_EQ(a.rfind("41,robot_state,", 0), 0u) << a;
  EXPECT_EQ(b.rfind("41,robot_request,", 0), 0u) << b;
  EXPECT_EQ(c.rfind("41,robot_command,", 0), 0u) << c;
  const auto t = [](const std::string& row) { return std::stoull(row.substr(row.rfind(',') + 1)); };
  EXPECT_LE(t(a), t(b));
  EXPECT_LE(t(b), t(c));
}
