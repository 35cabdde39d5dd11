#include "rigorpush/planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

namespace rp::planner {

using geom::Polygon;
using geom::Pose;
using geom::Vec2;

// ---- validity -----------------------------------------------------------

PolygonValidityChecker::PolygonValidityChecker(Polygon shape, double width, double height,
                                               std::vector<Polygon> obstacles)
    : shape_(std::move(shape)), width_(width), height_(height), obstacles_(std::move(obstacles)) {
  for (const Polygon& o : obstacles_) obstacle_boxes_.push_back(geom::bounding_box(o));
}

bool PolygonValidityChecker::placed_valid(const Polygon& placed) const {
  const geom::Aabb box = geom::bounding_box(placed);
  if (box.min.x() < 0.0 || box.min.y() < 0.0 || box.max.x() > width_ || box.max.y() > height_) return false;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const geom::Aabb& ob = obstacle_boxes_[i];
    if (ob.min.x() >= box.max.x() || ob.max.x() <= box.min.x() || ob.min.y() >= box.max.y() ||
        ob.max.y() <= box.min.y()) {
      continue;
    }
    if (geom::convex_overlap(placed, obstacles_[i])) return false;
  }
  return true;
}

bool PolygonValidityChecker::pose_valid(const Pose& pose) const { return placed_valid(geom::transform(shape_, pose)); }

bool PolygonValidityChecker::translation_valid(const Pose& a, const Pose& b) const {
  // The region M' sweeps on a straight move is the hull of its two ends.
  Polygon pts = geom::transform(shape_, a);
  const Polygon pb = geom::transform(shape_, Pose{b.x, b.y, a.theta});
  pts.insert(pts.end(), pb.begin(), pb.end());
  return placed_valid(geom::convex_hull(pts));
}

bool PolygonValidityChecker::rotation_valid(const Pose& a, const Pose& b) const {
  const double delta = geom::wrap_angle(b.theta - a.theta);
  double rmax = 0.0;
  for (const Vec2& v : shape_) rmax = std::max(rmax, v.norm());
  // Between two samples δ apart a point at radius r leaves the chord by at
  // most r(1 - cos(δ/2)); growing each pair's hull by that much makes the
  // test conservative.
  const int samples = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / geom::deg_to_rad(2.0))));
  const double step = delta / samples;
  const double sagitta = rmax * (1.0 - std::cos(step / 2.0)) + 1e-9;
  Polygon prev = geom::transform(shape_, Pose{a.x, a.y, a.theta});
  if (!placed_valid(prev)) return false;
  for (int i = 1; i <= samples; ++i) {
    Polygon cur = geom::transform(shape_, Pose{a.x, a.y, a.theta + step * i});
    Polygon pts = prev;
    pts.insert(pts.end(), cur.begin(), cur.end());
    if (!placed_valid(geom::offset_convex(geom::convex_hull(pts), sagitta))) return false;
    prev = std::move(cur);
  }
  return true;
}

// ---- termination ----------------------------------------------------------

Termination Termination::iterations(std::uint64_t max_iterations) {
  Termination t;
  t.max_iterations_ = max_iterations;
  return t;
}

Termination Termination::deadline(std::chrono::milliseconds budget, std::uint64_t max_iterations) {
  Termination t;
  t.max_iterations_ = max_iterations;
  t.deadline_ = std::chrono::steady_clock::now() + budget;
  return t;
}

bool Termination::tick() {
  if (exhausted_) return true;
  ++count_;
  if (count_ > max_iterations_) exhausted_ = true;
  // Reading the clock every iteration would cost more than the work.
  if (deadline_ && (count_ & 1023u) == 0 && std::chrono::steady_clock::now() > *deadline_) exhausted_ = true;
  return exhausted_;
}

// ---- path bookkeeping -----------------------------------------------------

void finalize_path(PlanResult& r) {
  std::vector<Pose> merged;
  for (const Pose& p : r.poses) {
    if (!merged.empty()) {
      const Pose& last = merged.back();
      if (std::abs(p.x - last.x) < 1e-9 && std::abs(p.y - last.y) < 1e-9 &&
          std::abs(geom::wrap_angle(p.theta - last.theta)) < 1e-12) {
        continue;  // duplicate pose
      }
    }
    if (merged.size() >= 2) {
      const Pose& a = merged[merged.size() - 2];
      const Pose& b = merged.back();
      const bool ab_translation = std::abs(geom::wrap_angle(b.theta - a.theta)) < 1e-12;
      const bool bc_translation = std::abs(geom::wrap_angle(p.theta - b.theta)) < 1e-12;
      if (ab_translation && bc_translation) {
        const Vec2 u = b.position() - a.position();
        const Vec2 v = p.position() - b.position();
        if (std::abs(geom::cross(u, v)) < 1e-9 * u.norm() * v.norm() && u.dot(v) > 0.0) {
          merged.back() = p;  // same direction: one longer push
          continue;
        }
      }
      const bool ab_rotation = !ab_translation && (a.position() - b.position()).norm() < 1e-9;
      const bool bc_rotation = !bc_translation && (p.position() - b.position()).norm() < 1e-9;
      if (ab_rotation && bc_rotation &&
          geom::wrap_angle(b.theta - a.theta) * geom::wrap_angle(p.theta - b.theta) > 0.0) {
        merged.back() = p;  // same turning direction: one rotation
        continue;
      }
    }
    merged.push_back(p);
  }
  r.poses = std::move(merged);
  r.segments = 0;
  r.rotations = 0;
  r.length = 0.0;
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const double dl = (r.poses[i].position() - r.poses[i - 1].position()).norm();
    if (dl > 1e-9) {
      ++r.segments;
      r.length += dl;
    } else {
      ++r.rotations;
    }
  }
}

// ---- grid planner ---------------------------------------------------------

GridPlanner::GridPlanner(std::shared_ptr<const ValidityChecker> checker, double width, double height, PlanParams params)
    : checker_(std::move(checker)), width_(width), height_(height), params_(params) {}

namespace {

constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
constexpr int kNoDir = 4;

struct Label {
  double cost;
  int turns;
  bool operator<(const Label& o) const {
    if (std::abs(cost - o.cost) > 1e-9) return cost < o.cost;
    return turns < o.turns;
  }
};

}  // namespace

PlanResult GridPlanner::plan(const Pose& start, const Pose& goal, Termination& budget) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  r.planner = name();
  auto done = [&](PlanResult& res) -> PlanResult {
    res.planning_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  const double d = params_.grid_spacing;
  const double theta = start.theta;
  if (std::abs(geom::wrap_angle(goal.theta - start.theta)) > 1e-9) {
    r.error = "the grid planner moves M by translations only: goal heading must equal start heading";
    return done(r);
  }
  if (!checker_->pose_valid(start)) {
    r.error = "start pose: the buffered object M' collides with an obstacle or the workspace boundary";
    return done(r);
  }
  if (!checker_->pose_valid(goal)) {
    r.error = "goal pose: the buffered object M' collides with an obstacle or the workspace boundary";
    return done(r);
  }

  const int nx = static_cast<int>(std::floor(width_ / d + 1e-9)) + 1;
  const int ny = static_cast<int>(std::floor(height_ / d + 1e-9)) + 1;
  const std::size_t ncell = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  auto cell_pose = [&](int i, int j) { return Pose{i * d, j * d, theta}; };
  std::vector<std::int8_t> cell_ok(ncell, -1);
  auto valid_cell = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return false;
    std::int8_t& c = cell_ok[static_cast<std::size_t>(j) * nx + i];
    if (c < 0) c = checker_->pose_valid(cell_pose(i, j)) ? 1 : 0;
    return c == 1;
  };
  // Edges are tested once each: bit k of edge_ok[cell] caches direction k.
  std::vector<std::uint8_t> edge_known(ncell, 0), edge_ok(ncell, 0);
  auto valid_edge = [&](int i, int j, int k) {
    const std::size_t c = static_cast<std::size_t>(j) * nx + i;
    if (!(edge_known[c] & (1u << k))) {
      const bool ok = checker_->translation_valid(cell_pose(i, j), cell_pose(i + kDx[k], j + kDy[k]));
      edge_known[c] |= static_cast<std::uint8_t>(1u << k);
      if (ok) edge_ok[c] |= static_cast<std::uint8_t>(1u << k);
    }
    return (edge_ok[c] & (1u << k)) != 0;
  };

  // Grid vertices a pose can reach with one checked straight move, and that
  // move's cost in grid steps.
  auto anchors = [&](const Pose& p) {
    std::vector<std::tuple<int, int, double>> out;
    const int i0 = static_cast<int>(std::floor(p.x / d)), j0 = static_cast<int>(std::floor(p.y / d));
    for (int di = 0; di <= 1; ++di) {
      for (int dj = 0; dj <= 1; ++dj) {
        const int i = i0 + di, j = j0 + dj;
        if (!valid_cell(i, j)) continue;
        const Pose v = cell_pose(i, j);
        const double dist = std::hypot(v.x - p.x, v.y - p.y);
        if (dist < 1e-9) {
          out.clear();
          out.emplace_back(i, j, 0.0);
          return out;
        }
        if (checker_->translation_valid(p, v)) out.emplace_back(i, j, dist / d);
      }
    }
    return out;
  };

  if (std::hypot(goal.x - start.x, goal.y - start.y) < 1e-9) {
    r.ok = true;
    r.poses = {start};
    finalize_path(r);
    return done(r);
  }
  const auto starts = anchors(start);
  const auto goals = anchors(goal);
  const std::size_t nstate = ncell * 5;
  std::vector<Label> dist(nstate, Label{std::numeric_limits<double>::infinity(), 0});
  std::vector<std::int64_t> parent(nstate, -1);
  using QItem = std::tuple<double, int, std::size_t>;
  std::priority_queue<QItem, std::vector<QItem>, std::greater<>> queue;
  for (const auto& [i, j, c] : starts) {
    const std::size_t s = (static_cast<std::size_t>(j) * nx + i) * 5 + kNoDir;
    const Label l{c, c > 0.0 ? 1 : 0};
    if (l < dist[s]) {
      dist[s] = l;
      queue.emplace(l.cost, l.turns, s);
    }
  }
  std::vector<double> goal_extra(ncell, -1.0);
  for (const auto& [i, j, c] : goals) goal_extra[static_cast<std::size_t>(j) * nx + i] = c;

  std::optional<std::pair<Label, std::size_t>> best;
  while (!queue.empty()) {
    if (budget.tick()) {
      r.error = "planning budget exhausted before a path was found";
      return done(r);
    }
    const auto [cost, turns, s] = queue.top();
    queue.pop();
    const Label here{cost, turns};
    if (dist[s] < here) continue;
    ++r.vertices;
    const std::size_t c = s / 5;
    const int dir = static_cast<int>(s % 5);
    if (best && best->first < here) break;
    if (goal_extra[c] >= 0.0) {
      const Label total{cost + goal_extra[c], turns + (goal_extra[c] > 0.0 ? 1 : 0)};
      if (!best || total < best->first) best = std::make_pair(total, s);
    }
    const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
    for (int k = 0; k < 4; ++k) {
      const int ni = i + kDx[k], nj = j + kDy[k];
      if (!valid_cell(ni, nj) || !valid_edge(i, j, k)) continue;
      const Label next{cost + 1.0, turns + (dir != k ? 1 : 0)};
      const std::size_t ns = (static_cast<std::size_t>(nj) * nx + ni) * 5 + k;
      if (next < dist[ns]) {
        dist[ns] = next;
        parent[ns] = static_cast<std::int64_t>(s);
        queue.emplace(next.cost, next.turns, ns);
      }
    }
  }

  if (!best) {
    r.error = "goal unreachable: no collision-free path for M' on the grid (spacing " + std::to_string(d) + " px)";
    return done(r);
  }
  std::vector<Pose> rev;
  for (std::int64_t s = static_cast<std::int64_t>(best->second); s >= 0; s = parent[static_cast<std::size_t>(s)]) {
    const std::size_t c = static_cast<std::size_t>(s) / 5;
    rev.push_back(cell_pose(static_cast<int>(c % nx), static_cast<int>(c / nx)));
  }
  r.poses.push_back(start);
  r.poses.insert(r.poses.end(), rev.rbegin(), rev.rend());
  r.poses.push_back(goal);
  r.cost = best->first.cost;
  r.ok = true;
  finalize_path(r);
  return done(r);
}

std::unique_ptr<Planner> make_planner(const std::string& name, const scenario::Scenario& s, const PlanParams& params,
                                      const Polygon& shape) {
  auto checker = std::make_shared<PolygonValidityChecker>(shape, s.workspace.width, s.workspace.height, s.obstacles);
  if (name == "grid" || name == "dijkstra" || name.empty()) {
    return std::make_unique<GridPlanner>(checker, s.workspace.width, s.workspace.height, params);
  }
  return nullptr;
}

}  // namespace rp::planner
