// Formation slots: ranks, columns, rest rows.
#include "rigorpush/controller/formation.hpp"
#include "rigorpush/controller/path_monitor.hpp"
#include "rigorpush/controller/stabilizer.hpp"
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

// ---- formation slots ----------------------------------------------------------
TEST(Formation, RanksFollowIdsAndATeamOfOneGetsThePoint) {
  EXPECT_EQ(team_slot(7, {9, 7, 3}).rank, 1);
  EXPECT_EQ(team_slot(7, {9, 7, 3}).size, 3);
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  const Vec2 p = formation_point(st, PointType::PushBalance, team_slot(1, {1}), 10.0);
  expect_point(p, -50, 0, "alone at p_u");
}

TEST(Formation, BalanceColumnsSitOnTheEdgeSymmetricAboutThePoint) {
  // 4 pushers on the 66 px back edge x = -50: columns 11 px apart centred on
  // p_u (y = 0): y = ±5.5, ±16.5, so their pushes still act through C.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  std::vector<double> ys;
  for (int r = 0; r < 4; ++r) {
    const Vec2 p = formation_point(st, PointType::PushBalance, {r, 4}, 10.0);
    EXPECT_NEAR(p.x(), -50, 1e-9);
    ys.push_back(p.y());
  }
  std::sort(ys.begin(), ys.end());
  EXPECT_NEAR(ys[0], -16.5, 1e-9);
  EXPECT_NEAR(ys[1], -5.5, 1e-9);
  EXPECT_NEAR(ys[2], 5.5, 1e-9);
  EXPECT_NEAR(ys[3], 16.5, 1e-9);
}

TEST(Formation, EveryRankKeepsItsSideGoingInFromItsRestRow) {
  // 5 pushers on the 66 px back edge: the rest row holds 4 (1.6 d apart),
  // the balance row 5 columns. Going straight in, no robot crosses to the
  // other side of p_u (y = 0): the rows' sides agree rank for rank.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  for (int r = 1; r < 4; ++r) {
    const Vec2 rest = formation_point(st, PointType::PushRest, {r, 5}, 10.0);
    const Vec2 push = formation_point(st, PointType::PushBalance, {r, 5}, 10.0);
    EXPECT_GT(rest.y() * push.y(), 0.0) << "rank " << r << ": rest y " << rest.y() << ", balance y " << push.y();
  }
}

TEST(Formation, BalanceRowNearACornerStaysCentredAndQueues) {
  // The obtuse triangle whose back edge's foot lies 15.7 px from a corner:
  // only one column fits symmetric about p_u (within 0.6 d of the corner
  // leaves 9.7 px each side), so 4 pushers stand in one line behind it and
  // their pushes act through C.
  const Polygon tri{{-15.7, -31.4}, {59.96, -31.4}, {-44.25, 62.8}};
  Stabilizer st(tri, params());
  st.update({0, 0, 0}, {0, 1});
  const Vec2 pu = st.point(PointType::PushBalance);
  Vec2 sum{0, 0};
  for (int r = 0; r < 4; ++r) {
    const Vec2 p = formation_point(st, PointType::PushBalance, {r, 4}, 10.0);
    sum += p;
  }
  EXPECT_NEAR(sum.x() / 4, pu.x(), 1e-9);
  EXPECT_NEAR(pu.x(), 0.0, 1e-9);
}

TEST(Formation, RotationColumnsStayOnTheirSideOfTheFoot) {
  // Left adjusters turning M counter-clockwise push the top edge left of
  // x = 0 (the foot): every slot must have x < 0, or its push would turn M
  // back.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  // The stretch from 6 px left of the foot to 6 px short of the corner
  // (38 px) holds four columns 11 px apart; the other two members stand by
  // at their rest slots, 25 px out.
  for (int r = 0; r < 6; ++r) {
    const Vec2 p = formation_point(st, PointType::LeftRotCcw, {r, 6}, 10.0);
    if (r < 4) {
      EXPECT_FALSE(formation_standby(st, PointType::LeftRotCcw, {r, 6}, 10.0));
      EXPECT_NEAR(p.y(), 33, 1e-9);
      EXPECT_LT(p.x(), -5.0) << r;
      EXPECT_GT(p.x(), -50.0 + 5.0) << r;  // and off the corner
    } else {
      EXPECT_TRUE(formation_standby(st, PointType::LeftRotCcw, {r, 6}, 10.0));
      expect_point(p, formation_point(st, PointType::LeftRest, {r, 6}, 10.0).x(), 58, "standing by");
    }
  }
}

TEST(Formation, RestRowsSkipBlockedPlaces) {
  // Three pushers rest in a row 25 px behind p_u, 16 px apart; with the
  // row's middle place blocked the third takes the next free one.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  std::vector<Vec2> row;
  for (int r = 0; r < 3; ++r) row.push_back(formation_point(st, PointType::PushRest, {r, 3}, 10.0));
  expect_point(row[0], -75, 0, "middle");
  EXPECT_NEAR(std::abs(row[1].y()), 16, 1e-9);
  EXPECT_NEAR(row[1].y(), -row[2].y(), 1e-9);
  auto not_middle = [](const Vec2&, const Vec2& p) { return p.norm() > 75.5 || std::abs(p.y()) > 1.0; };
  const Vec2 first = formation_point(st, PointType::PushRest, {0, 3}, 10.0, not_middle);
  EXPECT_GT((first - Vec2{-75, 0}).norm(), 1.0);
  // Nothing reachable: the point itself, never a place behind a wall.
  auto nowhere = [](const Vec2&, const Vec2&) { return false; };
  expect_point(formation_point(st, PointType::PushRest, {2, 3}, 10.0, nowhere), -75, 0, "fallback");
}

TEST(Formation, WalledInRestRowsWidenAlongTheEdge) {
  // A wall 45 px behind the back edge (x = -50) leaves two rows of four
  // (x = -75, -91; y = ±8, ±24); the ninth and tenth pushers rest in the
  // columns next to the rows (y = ±40), each place its own.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  auto before_wall = [](const Vec2&, const Vec2& c) { return c.x() > -95; };
  std::vector<Vec2> slots;
  for (int r = 0; r < 10; ++r) {
    slots.push_back(formation_point(st, PointType::PushRest, {r, 10}, 10.0, before_wall));
    EXPECT_GT(slots.back().x(), -95) << r;
  }
  for (int r = 8; r < 10; ++r) {
    EXPECT_NEAR(slots[r].x(), -75, 1e-9) << r;
    EXPECT_NEAR(std::abs(slots[r].y()), 40, 1e-9) << r;
  }
  for (std::size_t i = 0; i < slots.size(); ++i) {
    for (std::size_t j = i + 1; j < slots.size(); ++j) EXPECT_GE((slots[i] - slots[j]).norm(), 16 - 1e-9);
  }
}

TEST(Formation, AHeavyPushsWorkersRestStraightBehindTheirColumns) {
  // 12 of 16 pushers work a heavy push on the 66 px back edge x = -50: 5
  // columns (y = 0, ±11, ±22), 3 rows. Each worker rests in its column, the
  // first row at the rest point's 25 px, the next 11 px further out, so it
  // walks straight up to its point; the 4 spares rest clear of that block.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  const double d = 10.0;
  std::vector<Vec2> slots;
  for (int r = 0; r < 16; ++r) slots.push_back(formation_point(st, PointType::PushRest, {r, 16, 1, 12}, d));
  for (int r = 0; r < 12; ++r) {
    const Vec2 column = formation_point(st, PointType::PushBalance, {r, 12}, d);
    EXPECT_NEAR(slots[r].y(), column.y(), 1e-9) << "worker " << r;
    EXPECT_NEAR(slots[r].x(), -75 - 11 * (r / 5), 1e-9) << "worker " << r;
  }
  for (int r = 12; r < 16; ++r) {
    for (int w = 0; w < 12; ++w) EXPECT_GE((slots[r] - slots[w]).norm(), 1.6 * d - 1e-9) << "spare " << r << ", worker " << w;
  }
  // A wall 45 px behind the edge takes the third row's places: those two
  // workers rest where the spares do, every place still its own.
  auto before_wall = [](const Vec2&, const Vec2& c) { return c.x() > -95; };
  std::vector<Vec2> walled;
  for (int r = 0; r < 16; ++r) {
    walled.push_back(formation_point(st, PointType::PushRest, {r, 16, 1, 12}, d, before_wall));
    EXPECT_GT(walled.back().x(), -95) << r;
  }
  for (int r = 0; r < 10; ++r) EXPECT_NEAR((walled[r] - slots[r]).norm(), 0.0, 1e-9) << r;
  for (std::size_t i = 0; i < walled.size(); ++i) {
    for (std::size_t j = i + 1; j < walled.size(); ++j) EXPECT_GE((walled[i] - walled[j]).norm(), d) << i << ", " << j;
  }
  // A light push (one worker) keeps the ordinary rows.
  expect_point(formation_point(st, PointType::PushRest, {1, 16, 1, 1}, d),
               formation_point(st, PointType::PushRest, {1, 16}, d).x(),
               formation_point(st, PointType::PushRest, {1, 16}, d).y(), "light");
}

TEST(Formation, AHeavyPushsWorkerBehindTheEdgeByItsBlockMayWalkUpFromThere) {
  // The block of 12 workers on the back edge x = -50 (5 columns, y within
  // ±22, rows at x = -75, -86, -97): a worker between M and the first row or
  // beside its own slot is where it walks up into its column from; one
  // beside M, or far behind, is not; nor is a spare, nor a light push's.
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  const double d = 10.0;
  const TeamSlot worker{7, 16, 1, 12};
  EXPECT_TRUE(in_column_block(st, PointType::PushRest, worker, {-62, 3}, d));   // in front of the first row
  EXPECT_TRUE(in_column_block(st, PointType::PushRest, worker, {-100, -28}, d));  // by the last row's corner
  EXPECT_FALSE(in_column_block(st, PointType::PushRest, worker, {-40, 40}, d));   // beside M
  EXPECT_FALSE(in_column_block(st, PointType::PushRest, worker, {-120, 0}, d));   // far behind
  EXPECT_FALSE(in_column_block(st, PointType::PushRest, worker, {-75, 40}, d));   // off to the side
  EXPECT_FALSE(in_column_block(st, PointType::PushRest, {13, 16, 1, 12}, {-62, 3}, d));  // a spare
  EXPECT_FALSE(in_column_block(st, PointType::PushRest, {0, 16, 1, 1}, {-62, 3}, d));    // a light push
  EXPECT_FALSE(in_column_block(st, PointType::PushBalance, worker, {-62, 3}, d));
}

TEST(Formation, AVertexCoupleTakesOneRobotASide) {
  const Polygon acute{{-48.6, -26.05}, {46.87, -26.05}, {1.73, 52.1}};
  Stabilizer st(acute, StabilizerParams{});
  st.update({0, 0, 0}, {1, 0}, true);
  ASSERT_TRUE(st.vertex_couple());
  for (const PointType t : {PointType::LeftRotCcw, PointType::RightRotCcw}) {
    const Vec2 first = formation_point(st, t, team_slot(1, {1, 2, 3}), 10.0);
    EXPECT_LT((first - st.point(t)).norm(), 1e-9) << to_string(t);
    EXPECT_FALSE(formation_standby(st, t, team_slot(1, {1, 2, 3}), 10.0));
    for (const std::uint16_t id : {std::uint16_t{2}, std::uint16_t{3}}) {
      EXPECT_TRUE(formation_standby(st, t, team_slot(id, {1, 2, 3}), 10.0)) << to_string(t) << " " << id;
      const PointType rest = t == PointType::LeftRotCcw ? PointType::LeftRest : PointType::RightRest;
      const Vec2 at = formation_point(st, t, team_slot(id, {1, 2, 3}), 10.0);
      EXPECT_LT((at - formation_point(st, rest, team_slot(id, {1, 2, 3}), 10.0)).norm(), 1e-9);
    }
  }
}

TEST(Formation, AnEdgeTooShortForARowTakesOneRobotAtTheCouplesPointTheRestStandBy) {
  // Experiment 4's 12-gon: 22 px edges leave no room for a row beside the
  // foot. Sent all to the point, a 16-robot side queued at one spot.
  Stabilizer st(kGon12, params());
  st.update({0, 0, 0}, {1, 0}, true);
  ASSERT_FALSE(st.vertex_couple());
  const std::vector<std::uint16_t> ids{1, 2, 3, 4};
  for (const PointType t : {PointType::LeftRotCcw, PointType::RightRotCw}) {
    const PointType rest = t == PointType::LeftRotCcw ? PointType::LeftRest : PointType::RightRest;
    EXPECT_LT((formation_point(st, t, team_slot(1, ids), 10.0) - st.point(t)).norm(), 1e-9) << to_string(t);
    EXPECT_FALSE(formation_standby(st, t, team_slot(1, ids), 10.0));
    for (const std::uint16_t id : {std::uint16_t{2}, std::uint16_t{3}, std::uint16_t{4}}) {
      const TeamSlot sl = team_slot(id, ids);
      EXPECT_TRUE(formation_standby(st, t, sl, 10.0)) << to_string(t) << " " << id;
      EXPECT_LT((formation_point(st, t, sl, 10.0) - formation_point(st, rest, sl, 10.0)).norm(), 1e-9);
    }
    TeamSlot two_rows = team_slot(2, ids);
    two_rows.couple_rows = 2;  // a heavy M's couple: a column of two at the point
    EXPECT_FALSE(formation_standby(st, t, two_rows, 10.0));
    EXPECT_LT((formation_point(st, t, two_rows, 10.0) - st.point(t)).norm(), 1e-9);
  }
}

namespace {
// The torque (N·m) the first `n` members a side of a couple give at 10 N,
// 0.01 m per px, each at its column of a full first row (members beyond the
// columns push through the robot in front of them).
double couple_torque(const Stabilizer& st, int n) {
  double t = 0.0;
  for (const PointType p : {PointType::LeftRotCcw, PointType::RightRotCcw}) {
    int cols = 0;  // the first row's columns: the members of a big team that do not stand by
    while (!formation_standby(st, p, {cols, 20, 1}, 10.0)) ++cols;
    for (int k = 0; k < n; ++k) {
      const Vec2 at = formation_point(st, p, {k % cols, cols, 1}, 10.0);
      t += 10.0 * std::abs(geom::cross(at, -st.world_normal(p))) * 0.01;
    }
  }
  return t;
}
}  // namespace

TEST(Formation, AHeavyMsCoupleIsTheFewestRobotsWhoseTorqueBeatsItsFriction) {
  Stabilizer st(kRect, params());
  st.update({0, 0, 0}, {1, 0});
  // A light M: one robot a side, in one row (and members beyond the first
  // row stand by, as ever).
  const CoupleSize light = couple_size(st, PointType::LeftRotCcw, PointType::RightRotCcw, 1.0, 10.0, 0.01, 10.0);
  EXPECT_EQ(light.members, 1);
  EXPECT_EQ(light.rows, 1);
  EXPECT_TRUE(formation_standby(st, PointType::LeftRotCcw, {4, 6, light.rows}, 10.0));
  // 50 N·m: four columns a side; the fewest members that beat it, and the
  // rows they fill.
  const CoupleSize heavy = couple_size(st, PointType::LeftRotCcw, PointType::RightRotCcw, 50.0, 10.0, 0.01, 10.0);
  EXPECT_GT(couple_torque(st, heavy.members), 50.0);
  EXPECT_LE(couple_torque(st, heavy.members - 1), 50.0);
  EXPECT_EQ(heavy.rows, (heavy.members + 3) / 4);
  EXPECT_GT(heavy.rows, 1);
  // Its rows queue in their columns: a second-row member stands at its
  // column's point (it pushes the robot in front), the ones beyond the
  // rows stand by at their rest slots.
  const int team = heavy.rows * 4 + 2;
  const Vec2 front = formation_point(st, PointType::LeftRotCcw, {1, team, heavy.rows}, 10.0);
  const Vec2 behind = formation_point(st, PointType::LeftRotCcw, {5, team, heavy.rows}, 10.0);
  expect_point(behind, front.x(), front.y(), "queued in its column");
  EXPECT_FALSE(formation_standby(st, PointType::LeftRotCcw, {5, team, heavy.rows}, 10.0));
  EXPECT_TRUE(formation_standby(st, PointType::LeftRotCcw, {heavy.rows * 4, team, heavy.rows}, 10.0));
}
