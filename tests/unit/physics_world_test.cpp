#include "rigorpush/physics/physics_world.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rp;
using geom::Polygon;
using geom::Vec2;

namespace {

scenario::Scenario open_field() {
  scenario::Scenario s;
  s.file = s.name = "physics";
  s.workspace = {1000, 800};
  s.obstacles = {{{700, 0}, {760, 0}, {760, 800}, {700, 800}}};
  s.object.vertices = {{-50, -33}, {50, -33}, {50, 33}, {-50, 33}};
  s.start = {400, 400, 0};
  s.goal = {400, 400, 0};
  s.robots.diameter = 10;
  return s;
}

// Fixed physical parameters so retuning the scenario defaults does not move
// the golden hash.
physics::PhysicsWorldDef golden_def() {
  physics::PhysicsWorldDef d;
  d.object_mass = 2.0;
  d.object_floor_friction = 0.3;
  d.robot_mass = 0.5;
  d.robot_max_force = 10.0;
  d.robot_diameter = 10.0;
  return d;
}

// A robot behind M drives into it along +x for `steps` steps.
void push_for(physics::PhysicsWorld& w, int steps, double force = 8.0) {
  for (int i = 0; i < steps; ++i) {
    w.set_command(1, {force, 0}, 0);
    w.step();
  }
}

}  // namespace

TEST(SplitConvex, PiecesRespectTheVertexLimitAndTile) {
  Polygon ngon;
  for (int i = 0; i < 20; ++i)
    ngon.emplace_back(40 * std::cos(2 * geom::kPi * i / 20), 40 * std::sin(2 * geom::kPi * i / 20));
  const auto pieces = physics::split_convex(ngon, 8);
  double area = 0;
  for (const auto& p : pieces) {
    EXPECT_LE(p.size(), 8u);
    EXPECT_TRUE(geom::is_convex_ccw(p));
    area += geom::signed_area(p);
  }
  EXPECT_NEAR(area, geom::signed_area(ngon), 1e-9);
  EXPECT_EQ(physics::split_convex({{0, 0}, {1, 0}, {0, 1}}, 8).size(), 1u);
}

TEST(PhysicsWorld, ObjectRestsWithoutRobots) {
  physics::PhysicsWorld w(open_field(), golden_def());
  for (int i = 0; i < 120; ++i) w.step();
  EXPECT_NEAR(w.object().position.x(), 400.0, 1e-4);
  EXPECT_NEAR(w.object().theta, 0.0, 1e-6);
  EXPECT_EQ(w.step_count(), 120u);
}

TEST(PhysicsWorld, RobotPushesObjectThroughContactAndFrictionStopsIt) {
  physics::PhysicsWorld w(open_field(), golden_def());
  ASSERT_TRUE(w.add_robot(1, {340, 400}));
  EXPECT_FALSE(w.add_robot(1, {300, 400}));  // ids are unique
  bool touched = false;
  for (int i = 0; i < 240; ++i) {
    w.set_command(1, {8.0, 0}, 0);
    w.step();
    for (const auto& c : w.contacts()) touched = touched || c.kind == ContactKind::RobotObject;
  }
  EXPECT_TRUE(touched);
  const double moved = w.object().position.x() - 400.0;
  EXPECT_GT(moved, 20.0);
  EXPECT_NEAR(w.object().position.y(), 400.0, 0.5);  // a centred push goes straight
  // No more force: floor friction stops M within a short distance.
  for (int i = 0; i < 120; ++i) w.step();
  EXPECT_LT(w.object().velocity.norm(), 0.05);
}

TEST(PhysicsWorld, ForceBelowFloorFrictionDoesNotMoveObject) {
  physics::PhysicsWorld w(open_field(), golden_def());
  w.add_robot(1, {345, 400});
  push_for(w, 240, 3.0);  // 3 N < μ m g = 5.9 N
  EXPECT_NEAR(w.object().position.x(), 400.0, 0.5);
}

TEST(PhysicsWorld, CommandsAreValidated) {
  physics::PhysicsWorld w(open_field(), golden_def());
  w.add_robot(1, {100, 100});
  EXPECT_EQ(w.set_command(2, {1, 0}, 0), physics::CommandError::UnknownRobot);
  EXPECT_EQ(w.set_command(1, {std::nan(""), 0}, 0), physics::CommandError::NotFinite);
  EXPECT_EQ(w.set_command(1, {11, 0}, 0), physics::CommandError::OverLimit);
  EXPECT_EQ(w.set_command(1, {11, 0}, command_flags::kBoost), physics::CommandError::None);
  w.mark_lost(1);
  EXPECT_TRUE(w.is_lost(1));
  EXPECT_EQ(w.set_command(1, {1, 0}, 0), physics::CommandError::LostRobot);
}

TEST(PhysicsWorld, RefusedCommandMovesNothing) {
  physics::PhysicsWorld w(open_field(), golden_def());
  w.add_robot(1, {100, 100});
  for (int i = 0; i < 30; ++i) {
    w.set_command(1, {std::nan(""), 0}, 0);
    w.step();
  }
  EXPECT_NEAR(w.robot(1).position.x(), 100.0, 1e-6);
}

TEST(PhysicsWorld, WallsAndObstaclesStopRobots) {
  physics::PhysicsWorld w(open_field(), golden_def());
  w.add_robot(1, {650, 200});
  bool hit = false;
  for (int i = 0; i < 300; ++i) {
    w.set_command(1, {8, 0}, 0);
    w.step();
    for (const auto& c : w.contacts()) hit = hit || c.kind == ContactKind::RobotObstacle;
  }
  EXPECT_TRUE(hit);
  EXPECT_LT(w.robot(1).position.x(), 700.0);
}

TEST(PhysicsWorld, ObstaclesAndWallsStopTheObject) {
  // M is jointed to the ground body (floor friction) that also holds the
  // walls and obstacles; a robot driving M at the obstacle must not push it
  // through (Box2D skips collisions of jointed bodies unless told).
  scenario::Scenario s = open_field();
  s.start = {600, 400, 0};
  physics::PhysicsWorld w(s, golden_def());
  w.add_robot(1, {540, 400});
  bool hit = false;
  for (int i = 0; i < 600; ++i) {
    w.set_command(1, {10, 0}, 0);
    w.step();
    for (const auto& c : w.contacts()) hit = hit || c.kind == ContactKind::ObjectObstacle;
  }
  EXPECT_TRUE(hit);
  EXPECT_LT(w.object().position.x(), 700.0 - 50.0 + 1.0);  // its right edge at the obstacle's face
  EXPECT_GT(w.object().position.x(), 640.0);
}

TEST(PhysicsWorld, ManyVertexObjectBecomesSeveralFixtures) {
  auto s = open_field();
  s.object.vertices.clear();
  for (int i = 0; i < 12; ++i) {
    s.object.vertices.emplace_back(42 * std::cos(2 * geom::kPi * i / 12), 42 * std::sin(2 * geom::kPi * i / 12));
  }
  physics::PhysicsWorld w(s, golden_def());
  w.add_robot(1, {350, 400});
  push_for(w, 120);
  EXPECT_GT(w.object().position.x(), 401.0);
}

TEST(PhysicsWorld, SameInputsGiveSameState) {
  auto run = [] {
    physics::PhysicsWorld w(open_field(), golden_def());
    w.add_robot(1, {340, 390});
    w.add_robot(2, {400, 330});
    for (int i = 0; i < 300; ++i) {
      w.set_command(1, {8, 0.5}, 0);
      w.set_command(2, {0.5, 7}, i % 50 < 10 ? command_flags::kSpin : 0);
      w.step();
    }
    return w.state_hash();
  };
  EXPECT_EQ(run(), run());
}

TEST(PhysicsWorld, GoldenHash) {
  // Box2D style: step a fixed scenario and compare a hash of the state with
  // the value this build produced when the test was written. A change here
  // means the physics changed: update the constant only on purpose.
  physics::PhysicsWorld w(open_field(), golden_def());
  w.add_robot(1, {340, 390});
  w.add_robot(2, {400, 330});
  for (int i = 0; i < 300; ++i) {
    w.set_command(1, {8, 0.5}, 0);
    w.set_command(2, {0.5, 7}, 0);
    w.step();
  }
  EXPECT_EQ(w.state_hash(), 5136476906621344778ull) << "state hash is " << w.state_hash();
}

TEST(PhysicsWorld, ForceNoiseIsTheSeedsAndNoneIsExact) {
  // Robot 1 pushes M along +x for 2 s: what M does under the drive's error.
  auto run = [](double force_noise, std::uint64_t seed) {
    physics::PhysicsWorldDef d = golden_def();
    d.force_noise = force_noise;
    d.noise_seed = seed;
    physics::PhysicsWorld w(open_field(), d);
    w.add_robot(1, {340, 400});
    push_for(w, 120);
    return std::pair{w.state_hash(), w.object()};
  };
  const auto exact = run(0.0, 1);
  EXPECT_EQ(exact.first, run(0.0, 2).first);  // no noise: the seed does nothing
  const auto noisy = run(0.1, 1);
  EXPECT_EQ(noisy.first, run(0.1, 1).first);  // one seed, one world
  EXPECT_NE(noisy.first, run(0.1, 2).first);
  EXPECT_NE(noisy.first, exact.first);
  // The error is a 10% wobble, not a different push: M still goes +x about
  // as far, and sideways a little.
  EXPECT_GT(noisy.second.position.x(), 400.0);
  EXPECT_NEAR(noisy.second.position.x() - 400.0, exact.second.position.x() - 400.0,
              0.3 * (exact.second.position.x() - 400.0));
  EXPECT_NE(noisy.second.position.y(), exact.second.position.y());
}
