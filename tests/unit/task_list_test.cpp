// The task list of Algorithm 4.1.
#include "rigorpush/controller/task_list.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

TEST(TaskList, RepositionBeforeEachNewPushDirection) {
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 50, 0}, {200, 50, 0}};
  const auto t = build_tasks(path);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].type, TaskType::Reposition);
  EXPECT_EQ(t[1].type, TaskType::Push);
  EXPECT_EQ(t[2].type, TaskType::Reposition);
  EXPECT_EQ(t[3].type, TaskType::Push);
  expect_point(t[3].axis, 0, 1, "second push goes up");
  EXPECT_NEAR(t[3].length(), 50, 1e-12);
}

TEST(TaskList, RotationGetsRepositionAndDirection) {
  const std::vector<geom::Pose> path{{0, 0, 0}, {100, 0, 0}, {100, 0, 0.5}, {100, 80, 0.5}};
  const auto t = build_tasks(path);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[2].type, TaskType::Reposition);
  EXPECT_EQ(t[3].type, TaskType::Rotate);
  EXPECT_EQ(t[3].rotation_dir, +1);
  EXPECT_NEAR(t[3].target_theta, 0.5, 1e-12);
  EXPECT_EQ(t[4].type, TaskType::Reposition);  // after a rotation the robots stand anew
}
