// The planner's boundary: what a plan request may override.

#include "rigorpush/planner/boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using rp::planner::answer;
using rp::planner::override_problem;

rp::msg::PlanRequest request(const rp::scenario::Scenario& s) {
  rp::msg::PlanRequest q;
  q.scenario(s.name);
  q.planner("dijkstra");
  q.start().x(s.start.x);
  q.start().y(s.start.y);
  q.start().theta(s.start.theta);
  q.goal().x(s.goal.x);
  q.goal().y(s.goal.y);
  q.goal().theta(s.goal.theta);
  q.buffer(-1.0);
  return q;
}

TEST(PlannerBoundary, OverridesAreCheckedBeforeAnyPlanning) {
  const auto s = rp::scenario::load_scenario(std::string(RP_SCENARIO_DIR) + "/exp1_rectangle.yaml");
  auto q = request(s);
  EXPECT_EQ(override_problem(s, q), "");  // every "keep" value
  q.grid_spacing(1e-9);                   // a grid no machine holds
  EXPECT_NE(override_problem(s, q).find("grid_spacing"), std::string::npos);
  const auto r = answer(s, q, 200, 50);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("grid_spacing"), std::string::npos) << r.error;
  q.grid_spacing(20.0);
  EXPECT_EQ(override_problem(s, q), "");
  q.angle_step(0.7);  // not a whole number of layers
  EXPECT_NE(override_problem(s, q).find("angle_step"), std::string::npos);
  q.angle_step(1e-6);
  EXPECT_NE(override_problem(s, q).find("angle_step"), std::string::npos);
  q.angle_step(M_PI / 4.0);
  EXPECT_EQ(override_problem(s, q), "");
  q.buffer(1e30);
  EXPECT_NE(override_problem(s, q).find("buffer"), std::string::npos);
}

}  // namespace
