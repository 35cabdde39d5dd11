#include "rigorpush/common/scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

using rp::scenario::parse_scenario;
using rp::scenario::ScenarioError;

namespace {

const std::string kValid = R"(name: test
workspace: {width: 1000, height: 800}
obstacles:
  - [[300, 0], [360, 0], [360, 450], [300, 450]]
object:
  vertices: [[-50, -33], [50, -33], [50, 33], [-50, 33]]
start: {x: 150, y: 150, theta: 0}
goal:  {x: 850, y: 650, theta: 90}
robots: {count: 12, diameter: 10, entrance: {x: 20, y: 20}}
planner: {grid_spacing: 10, angle_step: 10}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "test bug: '" << from << "' not in the base scenario";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

// Expects a rejection naming the file, the field and the problem on one line.
void expect_rejected(const std::string& yaml, const std::string& field, const std::string& problem_part) {
  try {
    parse_scenario(yaml, "bad.yaml");
    FAIL() << "accepted a scenario whose " << field << " is bad";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.field(), field) << msg;
    EXPECT_NE(e.problem().find(problem_part), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message must be one line: " << msg;
    EXPECT_EQ(msg.rfind("bad.yaml: " + field + ": ", 0), 0u) << msg;
  }
}

}  // namespace

TEST(Scenario, ValidScenarioLoadsWithDefaultsAndUnits) {
  const auto s = parse_scenario(kValid, "ok.yaml");
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.obstacles.size(), 1u);
  EXPECT_NEAR(s.goal.theta, rp::geom::kPi / 2, 1e-12);  // degrees in the file, radians in code
  EXPECT_NEAR(s.planner.angle_step, rp::geom::deg_to_rad(10), 1e-12);
  EXPECT_NEAR(s.object_diameter(), 2 * std::hypot(50.0, 33.0), 1e-9);
  EXPECT_DOUBLE_EQ(s.buffer(), 30.0);         // 3 robot diameters per side
  EXPECT_DOUBLE_EQ(s.rest_distance(), 25.0);  // thesis: 2.5 diameters
  EXPECT_DOUBLE_EQ(s.planner.rotation_cost, 10.0);
  EXPECT_EQ(s.buffered_object().size(), 4u);
}

TEST(Scenario, OptionalSectionsOverrideDefaults) {
  const auto s = parse_scenario(
      kValid + "physics: {px_per_metre: 50}\ncontroller: {align_epsilon: 0.8, max_steps: 500}\n", "ok.yaml");
  EXPECT_DOUBLE_EQ(s.physics.px_per_metre, 50.0);
  EXPECT_DOUBLE_EQ(s.controller.align_epsilon, 0.8);
  EXPECT_EQ(s.controller.max_steps, 500);
}

TEST(Scenario, RejectsNonConvexObstacle) {
  expect_rejected(replace(kValid, "[[300, 0], [360, 0], [360, 450], [300, 450]]",
                          "[[300, 0], [360, 0], [330, 100], [360, 450], [300, 450]]"),
                  "obstacles[0]", "not convex");
}

TEST(Scenario, RejectsSelfIntersectingObject) {
  expect_rejected(
      replace(kValid, "[[-50, -33], [50, -33], [50, 33], [-50, 33]]", "[[-50, -33], [50, 33], [50, -33], [-50, 33]]"),
      "object.vertices", "self-intersecting");
}

TEST(Scenario, RejectsClockwisePolygon) {
  expect_rejected(
      replace(kValid, "[[-50, -33], [50, -33], [50, 33], [-50, 33]]", "[[-50, -33], [-50, 33], [50, 33], [50, -33]]"),
      "object.vertices", "clockwise");
}

TEST(Scenario, RejectsTooFewVertices) {
  expect_rejected(replace(kValid, "[[300, 0], [360, 0], [360, 450], [300, 450]]", "[[300, 0], [360, 0]]"),
                  "obstacles[0]", "at least 3 vertices");
}

TEST(Scenario, RejectsStartInCollision) {
  expect_rejected(replace(kValid, "start: {x: 150, y: 150", "start: {x: 300, y: 150"), "start",
                  "collides with obstacles[0]");
}

TEST(Scenario, RejectsGoalOutsideWorkspace) {
  expect_rejected(replace(kValid, "goal:  {x: 850, y: 650", "goal:  {x: 980, y: 650"), "goal", "outside the workspace");
}

TEST(Scenario, RejectsMissingKey) {
  expect_rejected(replace(kValid, "planner: {grid_spacing: 10, angle_step: 10}\n", ""), "planner",
                  "missing required key");
  expect_rejected(replace(kValid, "diameter: 10, ", ""), "robots.diameter", "missing required key");
}

TEST(Scenario, RejectsUnknownKey) {
  expect_rejected(replace(kValid, "angle_step: 10}", "angle_step: 10, grid: 3}"), "planner.grid", "unknown key");
  expect_rejected(kValid + "colour: red\n", "colour", "unknown key");
}

TEST(Scenario, RejectsNaN) {
  expect_rejected(replace(kValid, "theta: 90", "theta: .nan"), "goal.theta", "finite");
  expect_rejected(replace(kValid, "[300, 0], [360, 0]", "[300, 0], [.nan, 0]"), "obstacles[0][1][0]", "finite");
}

TEST(Scenario, RejectsNegativeSizes) {
  expect_rejected(replace(kValid, "width: 1000", "width: -1000"), "workspace.width", "positive");
  expect_rejected(replace(kValid, "diameter: 10", "diameter: -10"), "robots.diameter", "positive");
  expect_rejected(replace(kValid, "grid_spacing: 10", "grid_spacing: 0"), "planner.grid_spacing", "positive");
  expect_rejected(kValid + "controller: {rest_distance: -2}\n", "controller.rest_distance", "positive");
}

TEST(Scenario, RejectsBadNumbers) {
  expect_rejected(replace(kValid, "count: 12", "count: twelve"), "robots.count", "number");
  expect_rejected(replace(kValid, "count: 12", "count: 2.5"), "robots.count", "integer");
  expect_rejected(replace(kValid, "count: 12", "count: 1"), "robots.count", "at least 2");
  expect_rejected(replace(kValid, "count: 12", "count: 1001"), "robots.count", "at most 1000 robots");
  expect_rejected(replace(kValid, "angle_step: 10", "angle_step: 7"), "planner.angle_step", "divide 360");
}

TEST(Scenario, RejectsObjectNotCentred) {
  expect_rejected(
      replace(kValid, "[[-50, -33], [50, -33], [50, 33], [-50, 33]]", "[[0, 0], [100, 0], [100, 66], [0, 66]]"),
      "object.vertices", "not at the origin");
}

TEST(Scenario, RejectsEntranceInsideObstacle) {
  expect_rejected(replace(kValid, "entrance: {x: 20, y: 20}", "entrance: {x: 330, y: 20}"), "robots.entrance",
                  "overlap obstacles[0]");
}

TEST(Scenario, RejectsObstacleOutsideWorkspace) {
  expect_rejected(replace(kValid, "[360, 450], [300, 450]", "[360, 1450], [300, 1450]"), "obstacles[0]",
                  "outside the workspace");
}

TEST(Scenario, RejectsYamlSyntaxErrorWithLine) {
  try {
    parse_scenario("name: x\nworkspace: {width: 10\n", "bad.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml: line"), std::string::npos) << e.what();
  }
}

TEST(Scenario, RejectsMissingFile) {
  try {
    rp::scenario::load_scenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.yaml");
    EXPECT_NE(e.problem().find("cannot be opened"), std::string::npos);
  }
}

TEST(Scenario, RobotCountOverrideIsValidated) {
  auto s = parse_scenario(kValid, "ok.yaml");
  rp::scenario::override_robot_count(s, 48);
  EXPECT_EQ(s.robots.count, 48);
  rp::scenario::override_robot_count(s, 2);  // a pusher and an adjuster that switch
  EXPECT_EQ(s.robots.count, 2);
  EXPECT_THROW(rp::scenario::override_robot_count(s, 1), ScenarioError);
  rp::scenario::override_robot_count(s, 1000);  // the most a run takes
  EXPECT_EQ(s.robots.count, 1000);
  EXPECT_THROW(rp::scenario::override_robot_count(s, 1001), ScenarioError);
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* f : {"corridor.yaml"}) {
    const std::string path = std::string(RP_SCENARIO_DIR) + "/" + f;
    EXPECT_NO_THROW(rp::scenario::load_scenario(path)) << path;
  }
}

TEST(Scenario, RejectsUnknownPlannerAlgorithm) {
  expect_rejected(replace(kValid, "angle_step: 10}", "angle_step: 10, algorithm: bfs}"), "planner.algorithm",
                  "unknown planner 'bfs'");
  const auto s =
      parse_scenario(replace(kValid, "angle_step: 10}", "angle_step: 10, algorithm: \"ompl:rrtstar\"}"), "ok.yaml");
  EXPECT_EQ(s.planner.algorithm, "ompl:rrtstar");
}

TEST(Scenario, RejectsRotationCostOutsideItsRange) {
  expect_rejected(replace(kValid, "angle_step: 10}", "angle_step: 10, rotation_cost: 1e-12}"), "planner.rotation_cost",
                  "must be within");
  expect_rejected(replace(kValid, "angle_step: 10}", "angle_step: 10, rotation_cost: 1e9}"), "planner.rotation_cost",
                  "must be within");
}

TEST(Scenario, RejectsAWorkspaceTooLargeToCheck) {
  // Regression (fuzz_scenario): a width of 1e71 overflowed the int size of
  // the reachability grid (UBSan: float to int out of range).
  expect_rejected(replace(kValid, "width: 1000", "width: 1e71"), "workspace.width", "must be at most 100000 px");
  expect_rejected(replace(kValid, "height: 800", "height: 100001"), "workspace.height", "must be at most");
  expect_rejected(replace(replace(kValid, "width: 1000", "width: 100000"), "height: 800", "height: 100000"),
                  "robots.diameter", "too small for a 100000 x 100000 px workspace");
}

TEST(Scenario, RejectsAComplexKey) {
  // Regression (fuzz_scenario): a YAML complex key ("? - [..]") threw a
  // yaml-cpp conversion error past the loader instead of a ScenarioError.
  expect_rejected(replace(kValid, "name:", "? - [1, 2]\n: 3\nname:"), "(top level)", "a key must be a plain name");
  expect_rejected(replace(kValid, "workspace: {", "workspace: {? [1]: 2, "), "workspace", "a key must be a plain name");
}

TEST(Scenario, NoiseDefaultsToAnExactCameraAndExactForces) {
  const auto s = parse_scenario(kValid, "ok.yaml");
  EXPECT_TRUE(s.sensing.exact());
  EXPECT_TRUE(s.sensing.filter);
  EXPECT_EQ(s.robots.force_noise, 0.0);
}

TEST(Scenario, NoiseKeysLoadInTheirUnits) {
  const auto s = parse_scenario(
      replace(kValid, "entrance: {x: 20, y: 20}", "entrance: {x: 20, y: 20}, force_noise: 0.05") +
          "sensing: {position_noise: 0.5, heading_noise: 0.25, filter: false}\n",
      "ok.yaml");
  EXPECT_DOUBLE_EQ(s.sensing.position_noise, 0.5);
  EXPECT_NEAR(s.sensing.heading_noise, rp::geom::deg_to_rad(0.25), 1e-15);  // degrees in the file
  EXPECT_FALSE(s.sensing.filter);
  EXPECT_DOUBLE_EQ(s.robots.force_noise, 0.05);
}

TEST(Scenario, RejectsBadNoise) {
  const std::string robots = "entrance: {x: 20, y: 20}";
  expect_rejected(kValid + "sensing: {position_noise: -0.5}\n", "sensing.position_noise", "must not be negative");
  expect_rejected(kValid + "sensing: {position_noise: 11}\n", "sensing.position_noise", "at most a robot diameter");
  expect_rejected(kValid + "sensing: {position_noise: .nan}\n", "sensing.position_noise", "finite");
  expect_rejected(kValid + "sensing: {heading_noise: 46}\n", "sensing.heading_noise", "within [0, 45] degrees");
  expect_rejected(kValid + "sensing: {heading_noise: lots}\n", "sensing.heading_noise", "must be a number");
  expect_rejected(kValid + "sensing: {filter: maybe}\n", "sensing.filter", "true or false");
  expect_rejected(kValid + "sensing: {jitter: 1}\n", "sensing.jitter", "unknown key");
  expect_rejected(kValid + "sensing: 0.5\n", "sensing", "");
  expect_rejected(replace(kValid, robots, robots + ", force_noise: 1.5"), "robots.force_noise", "within [0, 1]");
  expect_rejected(replace(kValid, robots, robots + ", force_noise: -0.1"), "robots.force_noise",
                  "must not be negative");
}
