#include "rigorpush/controller/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace rp::controller {

NavigationParams NavigationParams::from_scenario(const scenario::Scenario& s) {
  NavigationParams p;
  p.robot_radius = 0.5 * s.robots.diameter;
  p.obstacle_clearance = 0.3 * s.robots.diameter;
  p.reposition_clearance = kRepositionClearance * s.robots.diameter;
  p.width = s.workspace.width;
  p.height = s.workspace.height;
  return p;
}

namespace {
constexpr int kLanes = 5;  // lanes round M, 14 to 62 px out for a 10 px robot
// A robot this share of a pitch outside a lane still takes it (it stands in
// it, give or take a push).
constexpr double kLaneSlack = 0.05;
constexpr double kLanePitchRadii = 2.4;  // lanes a pitch apart: a diameter and a fifth
// Sides of the polygon round M's sweep: within 1% of the circle.
constexpr int kSweepSides = 24;
}  // namespace

using geom::Polygon;
using geom::Vec2;

namespace {
// The block `p` lies strictly inside, or -1.
int block_containing(const Vec2& p, const std::vector<Polygon>& blocks) {
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (geom::point_strictly_in_convex(p, blocks[i], 1e-6)) return static_cast<int>(i);
  }
  return -1;
}

// From inside a convex block, the nearest point just outside it (a pixel
// past its edge): a way from inside a block may cross it.
Vec2 step_out(const Vec2& p, const Polygon& block) {
  const Vec2 edge = geom::closest_boundary_point(p, block);
  const Vec2 out = edge - p;
  return out.norm() > 1e-9 ? Vec2(edge + out.normalized() * 1.0) : edge;
}
}  // namespace

int lane_index(double distance, double clearance, double robot_diameter) {
  const double pitch = kLanePitchRadii * 0.5 * robot_diameter;
  return std::clamp(static_cast<int>(std::ceil((distance - clearance) / pitch - kLaneSlack)), 0, kLanes - 1);
}

Navigator::Navigator(std::vector<Polygon> obstacles, NavigationParams params)
    : obstacles_(std::move(obstacles)), params_(params) {
  for (const Polygon& o : obstacles_) {
    grown_.push_back(geom::offset_convex(o, params_.robot_radius + params_.obstacle_clearance));
  }
}

bool Navigator::segment_clear(const Vec2& a, const Vec2& b, const std::vector<Polygon>& blocks, int skip_a,
                              int skip_b) const {
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (static_cast<int>(i) == skip_a || static_cast<int>(i) == skip_b) continue;
    if (geom::segment_crosses_interior(a, b, blocks[i], 1e-6)) return false;
  }
  return true;
}

std::vector<Vec2> Navigator::path_around(const Vec2& from, const Vec2& to, const Polygon& keep_out) const {
  std::vector<Polygon> blocks = grown_;
  blocks.push_back(keep_out);
  // From inside the keep-out (shoved into it by the crowd), straight out to
  // its edge first: a way from inside a block may cross it, along M's side.
  std::vector<Vec2> path;
  Vec2 start = from;
  if (geom::point_strictly_in_convex(from, keep_out, 1e-6)) {
    start = step_out(from, keep_out);
    path.push_back(start);
  }
  const std::vector<Vec2> way = shortest_path(start, to, blocks, nullptr);
  if (way.size() == 1 && !segment_clear(start, to, blocks, -1, -1)) return {};  // no way round
  path.insert(path.end(), way.begin(), way.end());
  return path;
}

std::vector<Vec2> Navigator::shortest_path(const Vec2& start, const Vec2& to, const std::vector<Polygon>& blocks,
                                           int* to_inside) const {
  // A visibility graph over the blocks' corners (those inside the
  // workspace and outside every block), searched by Dijkstra.
  struct Node {
    Vec2 p;
    int inside;  // block the node sits in (start or goal may), or -1
  };
  std::vector<Node> nodes{{start, block_containing(start, blocks)}, {to, block_containing(to, blocks)}};
  const double r = params_.robot_radius;
  for (const Polygon& b : blocks) {
    for (const Vec2& v : b) {
      if (v.x() < r || v.y() < r || v.x() > params_.width - r || v.y() > params_.height - r) continue;
      if (block_containing(v, blocks) >= 0) continue;
      nodes.push_back({v, -1});
    }
  }
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<bool> done(n, false);
  dist[0] = 0.0;
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  q.emplace(0.0, 0);
  while (!q.empty()) {
    const auto [d, u] = q.top();
    q.pop();
    if (done[u]) continue;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double nd = d + (nodes[u].p - nodes[v].p).norm();
      if (nd >= dist[v]) continue;
      if (!segment_clear(nodes[u].p, nodes[v].p, blocks, nodes[u].inside, nodes[v].inside)) continue;
      dist[v] = nd;
      parent[v] = static_cast<int>(u);
      q.emplace(nd, v);
    }
  }
  std::vector<Vec2> path;
  if (parent[1] < 0) {
    path.push_back(to);
  } else {
    for (int v = 1; v > 0; v = parent[static_cast<std::size_t>(v)])
      path.push_back(nodes[static_cast<std::size_t>(v)].p);
  }
  std::reverse(path.begin(), path.end());
  if (to_inside) *to_inside = parent[1] < 0 ? -1 : nodes[1].inside;
  return path;
}

std::vector<Vec2> Navigator::taxi_path(const Vec2& from, const Vec2& to, const Polygon& object,
                                      const Vec2& centre) const {
  std::vector<Polygon> blocks = grown_;
  // Round the disk M sweeps turning about its centre, outside its
  // repositioning lane: the path is fixed when the robot leaves the entrance,
  // and a rotation that begins while it is on its way swings M's corners
  // into a path planned round M's sides (a rectangle at 48 robots, whose
  // late arrivals shoved it 7 px off p_i in mid-turn). Where its slot lies
  // inside the disk, the taxi ends on the disk and the robot goes on to its
  // slot the way every robot near M does, round M's current lanes.
  const double reach = geom::sweep_radius(object, centre);
  const double margin = std::max(params_.robot_radius + params_.obstacle_clearance, params_.reposition_clearance);
  blocks.push_back(geom::translate(geom::disk_polygon(reach + margin, kSweepSides), centre));
  // A robot inside the sweep leaves it straight away from M's centre first,
  // rather than along M's side.
  Vec2 start = from;
  std::vector<Vec2> prefix;
  if (geom::point_strictly_in_convex(from, blocks.back(), 1e-6)) {
    const Vec2 away = (from - centre).norm() > 1e-9 ? Vec2((from - centre).normalized()) : Vec2{1, 0};
    if (const auto hit = geom::ray_exit(from, away, blocks.back())) {
      start = hit->point + away * 1.0;
      prefix.push_back(start);
    }
  }
  // A robot pressed into an obstacle's clearance (caught on a wall's corner
  // as M went through a gap) steps out to it first: a way from inside a
  // block may cross it, and straight through the corner is no way.
  if (const int in = block_containing(start, blocks); in >= 0 && in + 1 < static_cast<int>(blocks.size())) {
    start = step_out(start, blocks[static_cast<std::size_t>(in)]);
    prefix.push_back(start);
  }
  int to_inside = -1;
  std::vector<Vec2> path = shortest_path(start, to, blocks, &to_inside);
  path.insert(path.begin(), prefix.begin(), prefix.end());
  // The last leg into a slot inside the sweep ends where it enters it.
  const bool slot_inside = to_inside == static_cast<int>(blocks.size()) - 1;
  if (slot_inside) {
    const Vec2 prev = path.size() >= 2 ? path[path.size() - 2] : start;
    if (const auto cut = geom::clip_segment(prev, to, blocks.back())) {
      path.back() = prev + (to - prev) * cut->first;
      if (path.size() >= 2 && (path.back() - prev).norm() < 1e-6) path.pop_back();
    }
  }
  return path;
}

namespace {

// Position along a closed polyline's perimeter of the point nearest p.
double perimeter_param(const Polygon& loop, const Vec2& p, const std::vector<double>& cum) {
  double best = std::numeric_limits<double>::infinity(), param = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = loop[i];
    const Vec2 ab = loop[(i + 1) % loop.size()] - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 < 1e-18 ? 0.0 : std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
    const double d = (p - (a + ab * t)).norm();
    if (d < best) {
      best = d;
      param = cum[i] + t * std::sqrt(l2);
    }
  }
  return param;
}

Vec2 point_at(const Polygon& loop, const std::vector<double>& cum, double param) {
  const double total = cum.back();
  param = std::fmod(std::fmod(param, total) + total, total);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    if (param <= cum[i + 1]) {
      const double len = cum[i + 1] - cum[i];
      const double t = len > 0.0 ? (param - cum[i]) / len : 0.0;
      return loop[i] + (loop[(i + 1) % loop.size()] - loop[i]) * t;
    }
  }
  return loop[0];
}

// How far (px) a way round M runs in the band M sweeps ahead of its front
// along `moving`: between M's flanks widened by a robot's radius, from the
// front on. Only the lane part counts (both ways share the last leg from
// the exit to the target).
double ahead_exposure(const std::vector<Vec2>& way, const Polygon& object, const Vec2& moving, double radius) {
  const Vec2 side{-moving.y(), moving.x()};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double front = -kInf, lo = kInf, hi = -kInf;
  for (const Vec2& v : object) {
    front = std::max(front, v.dot(moving));
    lo = std::min(lo, v.dot(side));
    hi = std::max(hi, v.dot(side));
  }
  lo -= radius;
  hi += radius;
  double far = front;
  for (const Vec2& w : way) far = std::max(far, w.dot(moving));
  far += 1.0;
  const Polygon band{moving * front + side * lo, moving * far + side * lo, moving * far + side * hi,
                     moving * front + side * hi};  // counter-clockwise
  double length = 0.0;
  for (std::size_t i = 0; i + 2 < way.size(); ++i) {
    if (const auto in = geom::clip_segment(way[i], way[i + 1], band)) {
      length += (in->second - in->first) * (way[i + 1] - way[i]).norm();
    }
  }
  return length;
}
}  // namespace

std::vector<Vec2> Navigator::reposition_path(const Vec2& robot, const Vec2& target, const Polygon& object,
                                             const std::optional<Vec2>& moving) const {
  // Lanes one pitch apart (a diameter and a fifth), so two robots going
  // round at once are either in one lane, one behind the other, or clear of
  // each other; continuous lanes put two of them 2 px apart, the inner one
  // pressed into M (exp4 at 48 robots). A robot takes the first lane not
  // nearer M than itself: stepping in would shove the robots between it and
  // M into M (the back rows of a team that just pushed). At most
  // kLanes out; where a lane runs into an obstacle both ways round, the
  // next lane in.
  const double here = geom::distance_point_convex(robot, object);
  const double pitch = kLanePitchRadii * params_.robot_radius;
  std::optional<std::vector<Vec2>> first;
  for (int k = lane_index(here, params_.reposition_clearance, 2.0 * params_.robot_radius); k >= 0; --k) {
    auto way = lane_path(robot, target, object, params_.reposition_clearance + k * pitch, moving);
    if (!way) continue;
    // In a push, a way across M's front is a race the robot loses at the
    // top cruise (the lanes move with M): where its lane's way round the
    // back is blocked, an inner lane's may not be (exp1 at 48 robots: a
    // spare crossing the front of the last push 62 px ahead was caught and
    // slid along it for 85 steps, turning M).
    if (!moving || ahead_exposure(*way, object, *moving, params_.robot_radius) <= 0.0) return *way;
    if (!first) first = std::move(way);
  }
  if (first) return *first;
  // Blocked both ways in the innermost lane too: the shorter way.
  return lane_ways(robot, target, object, params_.reposition_clearance).first;
}

std::optional<std::vector<Vec2>> Navigator::lane_path(const Vec2& robot, const Vec2& target, const Polygon& object,
                                                      double clearance, const std::optional<Vec2>& moving) const {
  auto [a, b] = lane_ways(robot, target, object, clearance);
  const bool a_free = !blocked(a), b_free = !blocked(b);
  // A spare crossing in front of a push at the top cruise was caught by
  // M's front and dragged along it, turning a diamond 58° (exp2 at 12). Of
  // the two ways, the one that runs less in front of M: a robot already
  // at the front's corner leaves the band by the side it is on, where a
  // test of "any lane point ahead of the front" found both ways ahead and
  // sent it the shorter way, across the whole front (the maze at 48 robots:
  // struck, M turned 27°).
  if (moving && a_free && b_free &&
      ahead_exposure(b, object, *moving, params_.robot_radius) + 1e-6 <
          ahead_exposure(a, object, *moving, params_.robot_radius)) {
    return b;
  }
  if (a_free) return a;
  if (b_free) return b;
  return std::nullopt;
}

bool Navigator::blocked(const std::vector<Vec2>& path) const {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (const Polygon& o : obstacles_) {
      if (geom::distance_segment_convex(path[i], path[i + 1], o) < params_.robot_radius) return true;
    }
  }
  return false;
}

std::pair<std::vector<Vec2>, std::vector<Vec2>> Navigator::lane_ways(const Vec2& robot, const Vec2& target,
                                                                     const Polygon& object, double clearance) const {
  const Polygon lane = geom::offset_convex_round(object, clearance);
  const std::size_t n = lane.size();
  std::vector<double> cum(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) cum[i + 1] = cum[i] + (lane[(i + 1) % n] - lane[i]).norm();
  const double total = cum[n];
  const double s = perimeter_param(lane, robot, cum);
  const double e = perimeter_param(lane, target, cum);
  const double ccw = std::fmod(e - s + total, total);  // along the vertex order
  auto build = [&](int dir) {
    std::vector<Vec2> out{point_at(lane, cum, s)};
    const double span = dir > 0 ? ccw : total - ccw;
    // Lane vertices strictly between entry and exit, in travel order.
    std::vector<std::pair<double, Vec2>> corners;
    for (std::size_t i = 0; i < n; ++i) {
      double along = dir > 0 ? std::fmod(cum[i] - s + total, total) : std::fmod(s - cum[i] + total, total);
      if (along > 1e-9 && along < span - 1e-9) corners.emplace_back(along, lane[i]);
    }
    std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& c : corners) out.push_back(c.second);
    out.push_back(point_at(lane, cum, e));
    out.push_back(target);
    return std::make_pair(span, out);
  };
  auto a = build(+1), b = build(-1);
  if (b.first < a.first) std::swap(a, b);
  return {a.second, b.second};  // the shorter way first
}

bool Navigator::left_behind(const Vec2& robot, const Polygon& object) const {
  const double outer_lane = params_.reposition_clearance + (kLanes - 1) * kLanePitchRadii * params_.robot_radius;
  return geom::distance_point_convex(robot, object) > outer_lane + 2.0 * params_.robot_radius;
}

bool Navigator::way_clear(const Vec2& from, const std::vector<Vec2>& path, const std::vector<Vec2>& others,
                          double look_ahead, double clearance) {
  // The stretch ahead, cut to look_ahead px of travel.
  std::vector<Vec2> stretch{from};
  double left = look_ahead;
  for (const Vec2& w : path) {
    const double l = (w - stretch.back()).norm();
    if (l < 1e-9) continue;
    if (l >= left) {
      stretch.push_back(stretch.back() + (w - stretch.back()) * (left / l));
      break;
    }
    stretch.push_back(w);
    left -= l;
  }
  if (stretch.size() < 2) return true;
  const Vec2 heading = (stretch[1] - from).normalized();
  for (const Vec2& o : others) {
    if ((o - from).dot(heading) <= 0.0) continue;  // behind: it follows, or is left behind
    for (std::size_t i = 0; i + 1 < stretch.size(); ++i) {
      if (geom::distance_point_segment(o, stretch[i], stretch[i + 1]) < clearance) return false;
    }
  }
  return true;
}

bool Navigator::visible(const Vec2& robot, const Vec2& target, const Vec2& target_normal, const Polygon& object) const {
  const Vec2 stop = target + target_normal * params_.robot_radius;
  // A target on M ends touching it, so the way there may come as close as
  // that; a way to a point off M must keep a gap, or the robot rubs M's
  // side (and turns it) on the way.
  const bool on_object = target_normal.squaredNorm() > 0.0;
  const double clearance = on_object ? 0.8 * params_.robot_radius : 1.6 * params_.robot_radius;
  if (geom::distance_segment_convex(robot, stop, object) < clearance) return false;
  // Beyond the lanes a wall can stand between: a robot caught on a wall's
  // corner as M went through a gap drove straight at its slot, into the
  // corner, for 1200 steps. Nearer M the lanes' own rules see to walls.
  return !left_behind(robot, object) || line_free(robot, stop);
}

bool Navigator::point_free(const Vec2& p) const {
  const double r = params_.robot_radius + params_.obstacle_clearance;
  if (p.x() < r || p.y() < r || p.x() > params_.width - r || p.y() > params_.height - r) return false;
  for (const Polygon& g : grown_) {
    if (geom::point_strictly_in_convex(p, g, 1e-6)) return false;
  }
  return true;
}

}  // namespace rp::controller
