// Registration, specialties and spawn points.
#include "rigorpush/controller/fleet.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

TEST(Fleet, DealsSpecialtiesInIdOrderWhateverTheRegistrationOrder) {
  const auto s = fleet_scenario();
  Fleet a(s), b(s);
  for (std::uint16_t id : std::vector<std::uint16_t>{5, 2, 9, 1}) a.register_robot(id);
  for (std::uint16_t id : std::vector<std::uint16_t>{1, 9, 2, 5}) b.register_robot(id);
  EXPECT_FALSE(a.find(5)->specialty.has_value());  // not dealt before the start
  a.start(7);
  b.start(7);
  EXPECT_EQ(*a.find(1)->specialty, Specialty::Pusher);
  EXPECT_EQ(*a.find(2)->specialty, Specialty::LeftAdjuster);
  EXPECT_EQ(*a.find(5)->specialty, Specialty::RightAdjuster);
  EXPECT_EQ(*a.find(9)->specialty, Specialty::Pusher);
  for (std::uint16_t id : std::vector<std::uint16_t>{1, 2, 5, 9}) EXPECT_EQ(a.find(id)->spawn, b.find(id)->spawn);
}

TEST(Fleet, LateJoinerTakesTheSmallestTeamAndLossesAreTracked) {
  const auto s = fleet_scenario();
  Fleet f(s);
  for (std::uint16_t id : std::vector<std::uint16_t>{1, 2, 3, 4}) f.register_robot(id);
  f.start(1);
  const Member& late = f.register_robot(12, {f.find(1)->spawn, f.find(2)->spawn});
  EXPECT_EQ(*late.specialty, Specialty::LeftAdjuster);  // pushers 2, left 1, right 1
  EXPECT_NE(late.spawn, f.find(1)->spawn);
  EXPECT_FALSE(f.missing_specialty());
  EXPECT_EQ(f.mark_lost(3), Specialty::RightAdjuster);
  EXPECT_EQ(f.missing_specialty(), Specialty::RightAdjuster);
  EXPECT_FALSE(f.mark_lost(3));  // once
}

TEST(Fleet, SpawnSlotsAreClearAndApart) {
  const auto s = fleet_scenario();
  const auto slots = Fleet::spawn_slots(s, 48);
  ASSERT_EQ(slots.size(), 48u);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    EXPECT_FALSE(geom::point_in_convex(slots[i], s.obstacles[0]));
    EXPECT_GE(geom::distance_point_boundary(slots[i], s.obstacles[0]), s.robots.diameter);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((slots[i] - slots[j]).norm(), 1.5 * s.robots.diameter - 1e-9);
  }
}
