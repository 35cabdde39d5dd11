#include "rigorpush/controller/fleet.hpp"
#include "rigorpush/controller/team_sizing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using rp::Specialty;
using namespace rp::controller;

namespace {
rp::scenario::Scenario box(double mass) {
  rp::scenario::Scenario s;
  s.workspace = {1000, 800};
  s.object.vertices = {{-48, -36}, {48, -36}, {48, 36}, {-48, 36}};
  s.object.mass = mass;
  s.start = {400, 400, 0};
  s.goal = {600, 400, 0};
  s.robots.entrance = {30, 30};
  return s;
}

std::map<Specialty, int> dealt(const rp::scenario::Scenario& s, int robots) {
  Fleet f(s);
  for (int id = 1; id <= robots; ++id) f.register_robot(static_cast<std::uint16_t>(id));
  f.start(1);
  std::map<Specialty, int> n;
  for (const auto& [id, m] : f.members()) ++n[*m.specialty];
  return n;
}
}  // namespace

TEST(TeamSizing, TheForcesFollowFromMsMassAndTheRobots) {
  const ForceNeeds f = force_needs(box(18.0));
  EXPECT_NEAR(f.slide, 0.3 * 18 * 9.81, 1e-9);
  // The top cruise, 0.954 × 0.5 m/s = 0.477 m/s, reached over 0.1 m.
  const double v = std::sqrt(1.0 - 0.09) * 0.5;
  EXPECT_NEAR(f.accelerate, 18 * v * v / 0.2, 1e-9);
  EXPECT_NEAR(f.per_pusher, 10.0 - 0.5 * 1.0 * v, 1e-9);
  EXPECT_EQ(f.min_pushers, 6) << "53 N: five robots give 50";
  EXPECT_EQ(f.cruise_pushers, 8) << "73.5 N over 9.76 N a pusher";
}

TEST(TeamSizing, APushCruisesAtWhatItsPushersForceAllows) {
  const ForceNeeds heavy = force_needs(box(18.0));
  EXPECT_EQ(cruise_share(heavy, 5), 0.0) << "50 N do not slide 53 N";
  // 6 pushers: 58.6 - 53.0 = 5.6 N on 18 kg over 0.1 m: 0.25 m/s, half MAX_SPEED.
  const double six = std::sqrt(2.0 * 0.1 * (6 * heavy.per_pusher - heavy.slide) / 18.0) / 0.5;
  EXPECT_NEAR(cruise_share(heavy, 6), six, 1e-12);
  EXPECT_GT(cruise_share(heavy, 7), cruise_share(heavy, 6)) << "more force, faster";
  EXPECT_DOUBLE_EQ(cruise_share(heavy, heavy.cruise_pushers), top_cruise_share()) << "the cruise team";
  EXPECT_DOUBLE_EQ(cruise_share(heavy, 16), top_cruise_share()) << "never past the top cruise";
  EXPECT_DOUBLE_EQ(cruise_share(force_needs(box(2.0)), 1), top_cruise_share()) << "a light M's one pusher";
}

TEST(TeamSizing, ALightMNeedsOnePusher) {
  const ForceNeeds f = force_needs(box(2.0));
  EXPECT_EQ(f.min_pushers, 1);
  EXPECT_EQ(f.cruise_pushers, 1);
  EXPECT_EQ(min_team(f), 2);
}

TEST(TeamSizing, AnExactMultipleOfMaxForceIsNotEnough) {
  auto s = box(1.0);
  s.object.floor_friction = 1.0;
  s.physics.gravity = 10.0;  // μ·m·g = 10 N: one robot only balances it
  EXPECT_EQ(force_needs(s).min_pushers, 2);
}

TEST(TeamSizing, ATeamTooWeakIsToldWhatMNeeds) {
  const auto s = box(18.0);
  EXPECT_EQ(too_weak(s, 3),
            "M needs 53.0 N to slide (18 kg, floor friction 0.3): 6 pusher(s) of 10.0 N and an adjuster, 7 robots; "
            "the team has 3 (30.0 N at most)");
  EXPECT_TRUE(too_weak(s, 6).has_value());
  EXPECT_FALSE(too_weak(s, 7).has_value());
  EXPECT_FALSE(too_weak(box(2.0), 2).has_value()) << "a pusher and an adjuster for both sides";
  EXPECT_TRUE(too_weak(box(2.0), 1).has_value()) << "a couple needs two";
}

TEST(TeamSizing, ALightMKeepsTheBalancedDeal) {
  const ForceNeeds f = force_needs(box(2.0));
  for (int n : {2, 3, 4, 5, 12, 13, 48}) {
    const TeamSizes t = size_teams(f, n);
    EXPECT_EQ(t.pushers, (n + 2) / 3) << n;
    EXPECT_EQ(t.left, (n + 1) / 3) << n;
    EXPECT_EQ(t.right, n / 3) << n;
  }
}

TEST(TeamSizing, AHeavyMGetsItsPushersAndAnAdjusterEachSide) {
  const ForceNeeds f = force_needs(box(18.0));
  const TeamSizes t12 = size_teams(f, 12);
  EXPECT_EQ(t12.pushers, 8);
  EXPECT_EQ(t12.left, 2);
  EXPECT_EQ(t12.right, 2);
  const TeamSizes t8 = size_teams(f, 8);
  EXPECT_EQ(t8.pushers, 6) << "the cruise team does not fit: the adjusters come first";
  EXPECT_EQ(t8.left + t8.right, 2);
  const TeamSizes t7 = size_teams(f, 7);
  EXPECT_EQ(t7.pushers, 6) << "the pushers that slide M, and one adjuster for both sides";
  EXPECT_EQ(t7.left, 1);
  EXPECT_EQ(t7.right, 0);
  const TeamSizes t48 = size_teams(f, 48);
  EXPECT_EQ(t48.pushers, 16) << "the balanced deal already gives more";
}

TEST(TeamSizing, TheFleetDealsTheSizes) {
  const auto heavy = dealt(box(18.0), 12);
  EXPECT_EQ(heavy.at(Specialty::Pusher), 8);
  EXPECT_EQ(heavy.at(Specialty::LeftAdjuster), 2);
  EXPECT_EQ(heavy.at(Specialty::RightAdjuster), 2);
  const auto light = dealt(box(2.0), 12);
  EXPECT_EQ(light.at(Specialty::Pusher), 4);
  EXPECT_EQ(light.at(Specialty::LeftAdjuster), 4);
  EXPECT_EQ(light.at(Specialty::RightAdjuster), 4);
}

TEST(TeamSizing, ARotationNeedsTheFloorsFrictionTorqueAndItsSpinUp) {
  // μ·m·g times M's mean radius, the torque the physics server's friction
  // joint holds M with, plus a small spin-up; both grow with the mass.
  const auto s2 = box(2.0), s60 = box(60.0);
  const double r = rp::geom::mean_radius(s2.object.vertices) / s2.physics.px_per_metre;  // m
  const ForceNeeds light = force_needs(s2), heavy = force_needs(s60);
  EXPECT_GT(light.turn, s2.slide_force() * r);
  EXPECT_LT(light.turn, 1.2 * s2.slide_force() * r);
  EXPECT_NEAR(heavy.turn / light.turn, 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(heavy.px_per_metre, s60.physics.px_per_metre);
}
