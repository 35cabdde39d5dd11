#include "rigorpush/common/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>

namespace rp::scenario {

using geom::Vec2;

namespace {

struct Blocker {
  const geom::Polygon* poly;
  geom::Aabb box;  // grown by a robot radius
};

double cell_of(const ReachQuery& q) { return 0.25 * q.robot_diameter; }

}  // namespace

double reach_cells(const ReachQuery& q) {
  const double h = cell_of(q);
  return (std::floor(q.width / h) + 1.0) * (std::floor(q.height / h) + 1.0);
}

bool robots_reach_object(const ReachQuery& q) {
  const double r = 0.5 * q.robot_diameter;
  const double h = cell_of(q);
  const int nx = static_cast<int>(std::floor(q.width / h)) + 1;
  const int ny = static_cast<int>(std::floor(q.height / h)) + 1;
  std::vector<Blocker> blockers;
  auto add = [&](const geom::Polygon& p) {
    geom::Aabb b = geom::bounding_box(p);
    b.min -= Vec2{r, r};
    b.max += Vec2{r, r};
    blockers.push_back({&p, b});
  };
  for (const auto& o : q.obstacles) add(o);
  add(q.object);
  const Blocker& m = blockers.back();
  // 0 unknown, 1 free, 2 blocked; a cell is classified when first reached.
  std::vector<std::uint8_t> state(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  auto centre = [&](int i, int j) { return Vec2{i * h, j * h}; };
  auto free_at = [&](const Vec2& p) {
    if (p.x() < r || p.y() < r || p.x() > q.width - r || p.y() > q.height - r) return false;
    for (const Blocker& b : blockers) {
      if (p.x() < b.box.min.x() || p.y() < b.box.min.y() || p.x() > b.box.max.x() || p.y() > b.box.max.y()) continue;
      if (geom::distance_point_convex(p, *b.poly) < r) return false;
    }
    return true;
  };
  auto touches_m = [&](const Vec2& p) { return geom::distance_point_convex(p, *m.poly) < r + 1.5 * h; };
  std::deque<std::pair<int, int>> queue;
  // Start from the free cells round the entrance (it need not sit on a node).
  const int ei = static_cast<int>(std::floor(q.entrance.x() / h)), ej = static_cast<int>(std::floor(q.entrance.y() / h));
  for (int di = 0; di <= 1; ++di) {
    for (int dj = 0; dj <= 1; ++dj) {
      const int i = ei + di, j = ej + dj;
      if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
      auto& s = state[static_cast<std::size_t>(j) * nx + i];
      s = free_at(centre(i, j)) ? 1 : 2;
      if (s == 1) queue.emplace_back(i, j);
    }
  }
  constexpr int kDi[4] = {1, -1, 0, 0}, kDj[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    if (touches_m(centre(i, j))) return true;
    for (int k = 0; k < 4; ++k) {
      const int a = i + kDi[k], b = j + kDj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
      auto& s = state[static_cast<std::size_t>(b) * nx + a];
      if (s != 0) continue;
      s = free_at(centre(a, b)) ? 1 : 2;
      if (s == 1) queue.emplace_back(a, b);
    }
  }
  return false;
}

}  // namespace rp::scenario
