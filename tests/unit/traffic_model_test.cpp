// The thesis's Table 14 byte model.
#include "rigorpush/controller/traffic_model.hpp"
#include "rigorpush/controller/target_provider.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

TEST(ThesisTrafficModel, PushingCallCostsThreeBytesOutTwoBack) {
  // Table 14's reading: a pushing robot asks for its target point (request
  // 1 + its position 2) and gets one point (2).
  Query q;
  q.queries = query::kTargets;
  q.targets = {PointType::PushBalance};
  Answer a;
  a.points = {{PointType::PushBalance, Vec2{1, 2}}};
  const ModelSplit s = thesis_model_bytes(q, a);
  EXPECT_EQ(s.behavior.send, 3u);
  EXPECT_EQ(s.behavior.receive, 2u);
  EXPECT_EQ(s.arbitration.send, 0u);
  // The task query is the arbitration row: 1 out, the task type back, and
  // the target angle for a rotation.
  q.queries = query::kTask | query::kVisibility | query::kRepositionPath;
  a.task_type = TaskType::Rotate;
  a.path = {Vec2{0, 0}, Vec2{1, 1}, Vec2{2, 2}};
  const ModelSplit r = thesis_model_bytes(q, a);
  EXPECT_EQ(r.arbitration.send, 1u);
  EXPECT_EQ(r.arbitration.receive, 2u);
  EXPECT_EQ(r.behavior.send, 2u + 1u + 1u);     // position, two requests
  EXPECT_EQ(r.behavior.receive, 1u + 3u * 2u);  // visibility, three path points
}

TEST(ThesisTrafficModel, BooksToTheWinningBehaviourAndAveragesOverRobots) {
  ThesisTrafficModel m;
  Query q;
  q.queries = query::kTask | query::kTargets;
  q.targets = {PointType::PushBalance};
  Answer a;
  a.task_type = TaskType::Push;
  a.points = {{PointType::PushBalance, Vec2{1, 2}}};
  m.add(1, thesis_model_bytes(q, a));
  m.add(2, thesis_model_bytes(q, a));
  m.commit(1, Behavior::Pushing);
  m.commit(2, Behavior::Waiting);
  m.commit(2, Behavior::Pushing);  // nothing pending any more: books nothing
  const auto j = m.to_json(2, 10);
  EXPECT_DOUBLE_EQ(j["per_behavior"]["pushing"]["send"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["per_behavior"]["waiting"]["receive"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["per_behavior"]["behavior_arbitration"]["send"].get<double>(), 1.0);
  // Per robot: (3 + 2) * 2 robots + arbitration (1 + 1) * 2, / 2 robots, / 10 steps.
  EXPECT_DOUBLE_EQ(j["bytes_per_step_per_robot"].get<double>(), 0.7);
  EXPECT_DOUBLE_EQ(j["bytes_per_step_all"].get<double>(), 1.4);
}
