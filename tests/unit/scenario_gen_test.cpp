// The scenario generator (issue 12): every scenario valid and plannable, the
// same for the same seed, every family drawn.
#include "rigorpush/tools/scenario_gen.hpp"

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace rp::tools;

TEST(ScenarioGen, EveryScenarioOfManySeedsLoadsAndPlans) {
  std::set<std::string> families;
  for (std::uint64_t seed : {1u, 2u, 3u, 17u, 99u}) {
    GenOptions o;
    o.seed = seed;
    for (int k = 0; k < 8; ++k) {
      const auto g = generate_scenario(o, k);
      ASSERT_TRUE(g) << "seed " << seed << " scenario " << k;
      families.insert(family_name(g->family));
      // Independently of the generator's own check: load and plan it again.
      const rp::scenario::Scenario s = rp::scenario::parse_scenario(g->yaml, g->name);
      EXPECT_EQ(s.robots.count, 12);
      const double d = s.object_diameter();
      EXPECT_GE(d, 59.0) << g->name;
      EXPECT_LE(d, 201.0) << g->name;
      EXPECT_LE(s.obstacles.size(), 5u) << g->name;
      const rp::planner::PlanJob job(s, rp::planner::PlanOverrides{});
      const auto plan = job.run(s.start, s.goal);
      EXPECT_TRUE(plan.ok) << g->name << ": " << plan.error;
      // Every push of the plan obeys the push rule.
      const rp::PushRule rule = s.push_rule();
      for (std::size_t i = 1; i < plan.poses.size(); ++i) {
        const auto &a = plan.poses[i - 1], &b = plan.poses[i];
        if ((b.position() - a.position()).norm() > 1e-9) {
          EXPECT_TRUE(rule.allows(a.theta, b.position() - a.position())) << g->name << " piece " << i;
        }
      }
    }
  }
  EXPECT_EQ(families.size(), all_families().size());
}

TEST(ScenarioGen, TheSameSeedGivesTheSameScenario) {
  GenOptions o;
  o.seed = 5;
  for (int k = 0; k < 4; ++k) {
    const auto a = generate_scenario(o, k), b = generate_scenario(o, k);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->yaml, b->yaml);
  }
  GenOptions other = o;
  other.seed = 6;
  EXPECT_NE(generate_scenario(o, 0)->yaml, generate_scenario(other, 0)->yaml);
}

TEST(ScenarioGen, AFamilyAndATeamSizeAreHonoured) {
  GenOptions o;
  o.families = *parse_family("bar");
  o.robots = 48;
  const auto g = generate_scenario(o, 3);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->family, Family::kBar);
  const auto s = rp::scenario::parse_scenario(g->yaml, g->name);
  EXPECT_EQ(s.robots.count, 48);
  EXPECT_EQ(parse_family("triangle")->size(), 3u);
  EXPECT_FALSE(parse_family("blob"));
}

TEST(Rng, IsFixedByItsSeed) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
  Rng c(1);
  for (int i = 0; i < 1000; ++i) {
    const double u = c.uniform(2.0, 3.0);
    EXPECT_GE(u, 2.0);
    EXPECT_LT(u, 3.0);
    const int n = c.integer(-2, 2);
    EXPECT_GE(n, -2);
    EXPECT_LE(n, 2);
  }
}
