#include "rigorpush/controller/formation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace rp::controller {

using geom::Vec2;

std::vector<std::uint16_t> ranked_team(std::vector<std::uint16_t> team_ids, const std::map<std::uint16_t, int>& order) {
  auto key = [&](std::uint16_t m) {
    const auto it = order.find(m);
    return std::pair{it == order.end() ? std::numeric_limits<int>::max() : it->second, m};
  };
  std::sort(team_ids.begin(), team_ids.end(), [&](std::uint16_t a, std::uint16_t b) { return key(a) < key(b); });
  return team_ids;
}

TeamSlot team_slot(std::uint16_t id, std::vector<std::uint16_t> team_ids, const std::map<std::uint16_t, int>& order) {
  team_ids = ranked_team(std::move(team_ids), order);
  TeamSlot s;
  s.size = std::max<int>(1, static_cast<int>(team_ids.size()));
  const auto it = std::find(team_ids.begin(), team_ids.end(), id);
  s.rank = it == team_ids.end() ? 0 : static_cast<int>(it - team_ids.begin());
  return s;
}

namespace {

enum class Kind { Rest, Balance, Rotation, Orientation };

constexpr int kMaxRestCandidates = 400;
constexpr int kWideColumns = 8;  // extra columns each side when the rows are walled in
constexpr int kWideRows = 6;
constexpr double kColumnSpacing = 1.1;  // robot diameters between two columns on an edge
constexpr double kRestSpacing = 1.6;    // robot diameters between two places of the rest rows

Kind kind_of(PointType t) {
  switch (t) {
    case PointType::PushRest:
    case PointType::LeftRest:
    case PointType::RightRest:
      return Kind::Rest;
    case PointType::LeftOrientL:
    case PointType::LeftOrientR:
      return Kind::Orientation;
    case PointType::LeftRotCcw:
    case PointType::LeftRotCw:
    case PointType::RightRotCcw:
    case PointType::RightRotCw:
      return Kind::Rotation;
    default:
      return Kind::Balance;
  }
}

// True for the left adjusters' rotation points (the rest are the right's).
bool left_rotation(PointType t) { return t == PointType::LeftRotCcw || t == PointType::LeftRotCw; }

PointType balance_of(PointType t) { return left_rotation(t) ? PointType::LeftBalance : PointType::RightBalance; }

PointType balance_of_rest(PointType t) {
  switch (t) {
    case PointType::LeftRest:
      return PointType::LeftBalance;
    case PointType::RightRest:
      return PointType::RightBalance;
    default:
      return PointType::PushBalance;
  }
}

PointType rest_of_side(PointType t) { return left_rotation(t) ? PointType::LeftRest : PointType::RightRest; }

// Column k of a centred row of `columns`: 0, -1, +1, -2, +2, ... (odd) or
// +0.5, -0.5, +1.5, -1.5, ... (even), so a row filled in rank order stays
// as symmetric as its count allows, and rank k stands on the same side of
// the point in a row of either parity. With the odd row's sides the other
// way round, a team going in from its rest row (6 a row on a 96-px edge) to
// its balance row (7 columns) crossed over, every robot but the first to
// the other side of the point: 7 pushers of an 18-kg box jammed in the
// middle and 4 of them touched M.
double centred_offset(int k, int columns) {
  if (columns % 2 == 1) {
    const int i = (k + 1) / 2;
    return k == 0 ? 0.0 : (k % 2 == 1 ? -i : i);
  }
  const int i = k / 2;
  return (k % 2 == 0 ? 0.5 : -0.5) + (k % 2 == 0 ? i : -i);
}

// Point t's edge in the world: its start, unit direction and length (px).
struct EdgeFrame {
  Vec2 a{0, 0}, along{1, 0};
  double len = 0.0;
};

EdgeFrame edge_frame(const Stabilizer& st, PointType t) {
  const geom::Polygon& shape = st.shape();
  const std::size_t e = st.edge_of(t);
  EdgeFrame f;
  f.a = st.body_to_world(shape[e]);
  const Vec2 b = st.body_to_world(shape[(e + 1) % shape.size()]);
  f.len = (b - f.a).norm();
  f.along = (b - f.a) / f.len;
  return f;
}

// The stretch of point t's edge where a team's columns stand: it keeps a
// robot's contact point more than half a diameter from either corner and,
// for a rotation point, on its side of the balance point (the foot of the
// perpendicular from C: a push beyond it would turn M backwards).
struct EdgeColumns {
  Vec2 a{0, 0}, along{1, 0};  // the edge's start (world) and direction
  double lo = 0.0, hi = 0.0;  // usable stretch, px from a
  double at = 0.0;            // the point itself, px from a
  int columns = 1;            // how many fit 1.1 diameters apart (at most the team)
};

std::optional<EdgeColumns> edge_columns(const Stabilizer& st, PointType t, int team, double d) {
  const EdgeFrame f = edge_frame(st, t);
  EdgeColumns c;
  c.a = f.a;
  c.along = f.along;
  c.lo = 0.6 * d;
  c.hi = f.len - 0.6 * d;
  c.at = (st.point(t) - c.a).dot(c.along);
  if (kind_of(t) == Kind::Rotation) {
    const double foot = (st.point(balance_of(t)) - c.a).dot(c.along);
    if (c.at >= foot) {
      c.lo = std::max(c.lo, foot + 0.6 * d);
    } else {
      c.hi = std::min(c.hi, foot - 0.6 * d);
    }
  }
  if (c.hi <= c.lo) return std::nullopt;
  const double spacing = kColumnSpacing * d;
  int fit = static_cast<int>((c.hi - c.lo) / spacing) + 1;
  if (kind_of(t) == Kind::Balance) {
    // A balance row must stay symmetric about its point, or the team's push
    // misses C and turns M (4 pushers on an obtuse triangle's edge whose
    // foot lies 16 px from a corner, shifted 7 px off it, turned M 0.4° per
    // 2 px pushed). The rest queue behind and push along the same line.
    const double room = std::min(c.at - c.lo, c.hi - c.at);
    fit = room > 0.0 ? static_cast<int>(2.0 * room / spacing) + 1 : 1;
  }
  c.columns = std::max(1, std::min(team, fit));
  return c;
}

// The block of rest slots a heavy push's workers take in balance point b's
// columns: each straight behind the column it pushes in, the first row at
// the rest point's distance from M, further rows 1.1 diameters apart
// outwards. Walking up its column, nobody crosses: packed in from rows
// wider than the edge, 26 pushers of a 60-kg M wedged between each other's
// columns and gave it less than its friction (a physics probe with the
// same pushers: from wide rows M does not move; from their columns 20 move
// it).
struct ColumnBlock {
  PointType balance = PointType::PushBalance;
  Vec2 origin{0, 0}, along{1, 0}, out{0, 1};  // the balance point, its edge, outwards
  double depth = 0.0;                         // the first row's distance from the edge, px
  double lo = 0.0, hi = 0.0;                  // the columns' span along the edge, px from origin
  double end = 0.0;                           // the last row's distance, px
  int columns = 1;
  int workers = 0;
  double spacing = 0.0;

  ColumnBlock(const Stabilizer& st, PointType rest, int team_workers, double d) : workers(team_workers) {
    const PointType b = balance = balance_of_rest(rest);
    origin = st.point(b);
    out = st.world_normal(rest);
    along = Vec2(-out.y(), out.x());
    depth = (st.point(rest) - origin).dot(out);
    columns = formation_columns(st, b, workers, d);
    spacing = kColumnSpacing * d;
    lo = std::numeric_limits<double>::max();
    hi = -lo;
    for (int k = 0; k < std::min(columns, workers); ++k) {
      const double s = (formation_point(st, b, {k, workers, 1}, d) - origin).dot(along);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    end = depth + ((workers - 1) / columns) * spacing;
  }
  Vec2 slot(const Stabilizer& st, int rank, double d) const {
    const Vec2 on_edge = formation_point(st, balance, {rank, workers, 1}, d);
    return on_edge + out * (depth + (rank / columns) * spacing);
  }
  // True for a point behind the edge within `gap` (px) of the block.
  bool covers(const Vec2& p, double gap) const {
    const Vec2 v = p - origin;
    const double s = v.dot(along), h = v.dot(out);
    return h > 0.0 && s > lo - gap && s < hi + gap && h < end + gap;
  }
};

// Member `slot`'s place at rest point t: a heavy push's workers in their
// columns (ColumnBlock), the others in rows parallel to the edge.
Vec2 rest_slot(const Stabilizer& st, PointType t, const TeamSlot& slot, double d, const FreePoint& free) {
  const Vec2 p = st.point(t);
  const Vec2 base = st.point(balance_of_rest(t));
  const EdgeFrame f = edge_frame(st, t);
  const double spacing = kRestSpacing * d;
  const int per_row = std::max(3, static_cast<int>(f.len / spacing));
  // The place `column` spacings along the edge from p, `row` rows out.
  auto place = [&](double column, int row) -> Vec2 {
    return p + f.along * (column * spacing) + st.world_normal(t) * (row * spacing);
  };
  auto candidate = [&](int i, int in_row) { return place(centred_offset(i % per_row, in_row), i / per_row); };
  std::optional<ColumnBlock> block;
  int index = slot.rank;  // among the rows' places
  if (slot.workers > 1 && slot.workers <= slot.size) {
    block.emplace(st, t, slot.workers, d);
    // A worker whose column place is free rests there; the others (spares,
    // workers whose place is walled off) take the rows' places in turn.
    for (int k = 0; k < std::min(slot.rank + 1, slot.workers); ++k) {
      const Vec2 c = block->slot(st, k, d);
      if (free && !free(base, c)) continue;
      if (k == slot.rank) return c;
      --index;
    }
  } else if (!free) {
    const int row = slot.rank / per_row;
    return candidate(slot.rank, std::min(per_row, slot.size - row * per_row));
  }
  // A place of the rows keeps the rows' spacing from the block.
  auto open = [&](const Vec2& c) {
    return (!free || free(base, c)) && !(block && block->covers(c, kRestSpacing * d - 1e-9));
  };
  // The index-th open place of the rows (full rows, so skipping one keeps
  // the others where they were).
  int seen = 0;
  for (int i = 0; i < kMaxRestCandidates; ++i) {
    const Vec2 c = candidate(i, per_row);
    if (!open(c)) continue;
    if (seen++ == index) return c;
  }
  // A wall close beside the edge leaves room for a row or two: the rest
  // of the team widens the rows along the edge instead, the columns
  // nearest the row first (exp4's 16 left adjusters between the 12-gon
  // and a wall 49 px away; with no place of their own they all crowded
  // onto the point and pressed the nearest into M).
  const double half = 0.5 * (per_row - 1);
  for (int w = 1; w <= kWideColumns; ++w) {
    for (int row = 0; row < kWideRows; ++row) {
      for (const double side : {1.0, -1.0}) {
        const Vec2 c = place(side * (half + w), row);
        if (!open(c)) continue;
        if (seen++ == index) return c;
      }
    }
  }
  return p;
}

}  // namespace

Vec2 formation_point(const Stabilizer& st, PointType t, const TeamSlot& slot, double d, const FreePoint& free) {
  const Vec2 p = st.point(t);
  // Rest slots are reached from the balance point they belong to, on M.
  const Vec2 base = kind_of(t) == Kind::Rest ? st.point(balance_of_rest(t)) : p;
  if (slot.size <= 1 && (!free || kind_of(t) != Kind::Rest || free(base, p))) return p;
  const Kind kind = kind_of(t);
  if (kind == Kind::Orientation) return p;
  if (kind == Kind::Rest) return rest_slot(st, t, slot, d, free);
  if (kind == Kind::Rotation && st.vertex_couple()) {
    // One robot a side: a vertex has room for one, and a second on the
    // edge side alone would unbalance the pushes that cancel.
    return slot.rank == 0 ? p : formation_point(st, rest_of_side(t), slot, d, free);
  }
  const auto c = edge_columns(st, t, slot.size, d);
  if (!c) {
    // An edge too short for a row (a 12-gon's): a column at the point.
    // Beyond the rows the couple needs the rest stand by, as below; all at
    // the point, a 16-robot side queued at one spot and none of them could
    // go ahead to the next push's slots (plan_staging).
    return formation_standby(st, t, slot, d) ? formation_point(st, rest_of_side(t), slot, d, free) : p;
  }
  const int row = slot.rank / c->columns;
  if (kind == Kind::Rotation && row >= slot.couple_rows) {
    // A light M's couple needs no more force than one row gives, and a
    // crowd queued behind a turning edge jams and shoves: beyond the rows
    // its torque needs, the rest stand by at their rest slots. The rows
    // behind the first push the robot in front, as a push's columns do.
    return formation_point(st, rest_of_side(t), slot, d, free);
  }
  const int in_row = std::min(c->columns, slot.size - row * c->columns);
  // Centre the row on the point, shifted as a block to fit the stretch.
  const double spacing = kColumnSpacing * d;
  const double half = 0.5 * (in_row - 1) * spacing;
  const double centre = std::clamp(c->at, c->lo + half, std::max(c->lo + half, c->hi - half));
  const double s = centre + centred_offset(slot.rank % c->columns, in_row) * spacing;
  return c->a + c->along * std::clamp(s, c->lo, c->hi);
}

bool in_column_block(const Stabilizer& st, PointType t, const TeamSlot& slot, const Vec2& p, double d) {
  if (kind_of(t) != Kind::Rest || slot.workers <= 1 || slot.workers > slot.size || slot.rank >= slot.workers) {
    return false;
  }
  return ColumnBlock(st, t, slot.workers, d).covers(p, d);
}

int formation_columns(const Stabilizer& st, PointType t, int team, double d) {
  if (team <= 1 || kind_of(t) != Kind::Balance) return 1;
  const auto c = edge_columns(st, t, team, d);
  return c ? c->columns : 1;
}

int formation_row(const Stabilizer& st, PointType t, const TeamSlot& slot, double d) {
  return kind_of(t) == Kind::Balance ? slot.rank / formation_columns(st, t, slot.size, d) : 0;
}

bool formation_standby(const Stabilizer& st, PointType t, const TeamSlot& slot, double d) {
  if (slot.size <= 1 || kind_of(t) != Kind::Rotation) return false;
  if (st.vertex_couple()) return slot.rank >= 1;
  const auto c = edge_columns(st, t, slot.size, d);
  return slot.rank >= (c ? c->columns : 1) * std::max(1, slot.couple_rows);
}

namespace {

// The levers of a full first row at rotation point t, N·m per N of push.
std::vector<double> row_levers(const Stabilizer& st, PointType t, double metres_per_px, double d) {
  std::vector<double> levers;
  const auto cols = edge_columns(st, t, std::numeric_limits<int>::max(), d);
  if (!cols) return levers;
  const Vec2 c = st.body_to_world({0.0, 0.0});
  const Vec2 in = -st.world_normal(t);
  for (int k = 0; k < cols->columns; ++k) {
    const Vec2 p = formation_point(st, t, {k, cols->columns, 1}, d);
    levers.push_back(std::abs(geom::cross(p - c, in)) * metres_per_px);
  }
  return levers;
}

}  // namespace

CoupleSize couple_size(const Stabilizer& st, PointType left, PointType right, double torque, double force,
                       double metres_per_px, double d) {
  CoupleSize out;
  if (st.vertex_couple() || torque <= 0.0 || force <= 0.0) return out;
  const std::array<std::vector<double>, 2> levers{row_levers(st, left, metres_per_px, d),
                                                  row_levers(st, right, metres_per_px, d)};
  if (levers[0].empty() || levers[1].empty()) return out;
  // Members fill a side's columns in rank order, then queue behind them and
  // push through the robot in front: member k acts at column k mod columns.
  double given = 0.0;
  for (int n = 1; n <= kMaxCoupleMembers; ++n) {
    for (const auto& l : levers) given += force * l[static_cast<std::size_t>(n - 1) % l.size()];
    out.members = n;
    // A hair of slack, as for the pushers: an exact balance does not turn M.
    if (given > torque * (1.0 + 1e-9)) break;
  }
  const int columns = static_cast<int>(std::min(levers[0].size(), levers[1].size()));
  out.rows = std::max(1, (out.members + columns - 1) / columns);
  return out;
}

}  // namespace rp::controller
