// Deviation statistics, behaviour shares, trace rows.
#include "rigorpush/controller/metrics.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

TEST(Metrics, RunningStatsAndBehaviourShares) {
  RunningStats s;
  EXPECT_TRUE(s.to_json()["max"].is_null());
  for (double v : {1.0, 2.0, 3.0, 4.0}) s.add(v);
  EXPECT_DOUBLE_EQ(s.max(), 4.0);
  EXPECT_DOUBLE_EQ(s.mean(), 2.5);
  EXPECT_NEAR(s.stddev(), std::sqrt(1.25), 1e-12);
  RunMetrics m;
  m.add_behavior(Behavior::Pushing);
  m.add_behavior(Behavior::Waiting);
  m.add_behavior(Behavior::Waiting);
  m.add_behavior(Behavior::Taxiing);  // not among the listed shares
  m.add_behavior(Behavior::Avoiding);
  EXPECT_NEAR(m.behavior_pct()["waiting"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(m.behavior_pct()["avoiding"].get<double>(), 25.0, 1e-9);
  EXPECT_EQ(m.behavior_pct().size(), kListedBehaviors.size());
  m.add_contact({ContactKind::RobotRobot, Behavior::Repositioning, Behavior::Waiting});
  m.add_contact({ContactKind::RobotRobot, Behavior::Waiting, Behavior::Avoiding});
  m.add_contact({ContactKind::RobotRobot, Behavior::Waiting, Behavior::Pushing});
  m.add_contact({ContactKind::RobotObject, Behavior::Pushing, Behavior::Waiting});
  m.add_contact({ContactKind::RobotObject, Behavior::Repositioning, Behavior::Waiting});
  m.add_contact({ContactKind::RobotObject, Behavior::Avoiding, Behavior::Waiting});
  EXPECT_EQ(m.reposition_robot_robot(), 2u);
  EXPECT_EQ(m.reposition_robot_object(), 2u);
}

TEST(Metrics, TraceRowsAreFixedFormat) {
  TraceRow r;
  r.step = 12;
  r.task_index = 3;
  r.task_type = TaskType::Push;
  r.subtask = SubTask::DriftedLeft;
  r.x = 1.0 / 3.0;
  r.y = 2;
  r.theta = geom::kPi / 2;
  r.deviation = 0.25;
  EXPECT_EQ(format_trace_row(r), "12,3,push,drifted_left,0.3333,2.0000,90.0000,0.2500\n");
}
