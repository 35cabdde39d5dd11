#include "rigorpush/planner/validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rp::planner {

using geom::Aabb;
using geom::Polygon;
using geom::Pose;
using geom::Vec2;

// ---- the generic per-vertex classification --------------------------------

void ValidityChecker::classify_layer(const GridLayout& g, double theta, double rotate_by, std::uint8_t* flags) const {
  const double d = g.spacing;
  auto at = [&](int i, int j) { return Pose{i * d, j * d, theta}; };
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      flags[g.index(i, j)] = pose_valid(at(i, j)) ? kCellFree : 0;
    }
  }
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      std::uint8_t& f = flags[g.index(i, j)];
      if (!(f & kCellFree)) continue;
      if (i + 1 < g.nx && (flags[g.index(i + 1, j)] & kCellFree) && translation_valid(at(i, j), at(i + 1, j))) {
        f |= kEdgeEast;
      }
      if (j + 1 < g.ny && (flags[g.index(i, j + 1)] & kCellFree) && translation_valid(at(i, j), at(i, j + 1))) {
        f |= kEdgeNorth;
      }
      if (rotate_by != 0.0 && rotation_valid(at(i, j), Pose{i * d, j * d, theta + rotate_by})) f |= kRotateNext;
    }
  }
}

// ---- rotation sweep ---------------------------------------------------------

std::vector<Polygon> rotation_sweep(const Polygon& shape, double theta, double delta) {
  const double rmax = geom::sweep_radius(shape);
  // A vertex at radius r leaves the chord between two copies δ apart by at
  // most r(1 − cos(δ/2)); 2° keeps that under 0.02 px per 100 px of radius.
  const int samples = std::max(1, static_cast<int>(std::ceil(std::abs(delta) / geom::deg_to_rad(2.0) - 1e-9)));
  const double step = delta / samples;
  const double sagitta = rmax * (1.0 - std::cos(step / 2.0)) + 1e-9;
  std::vector<Polygon> out;
  out.reserve(static_cast<std::size_t>(samples));
  Polygon prev = geom::transform(shape, Pose{0.0, 0.0, theta});
  for (int i = 1; i <= samples; ++i) {
    Polygon cur = geom::transform(shape, Pose{0.0, 0.0, theta + step * i});
    Polygon pts = prev;
    pts.insert(pts.end(), cur.begin(), cur.end());
    out.push_back(geom::offset_convex(geom::convex_hull(pts), sagitta));
    prev = std::move(cur);
  }
  return out;
}

// ---- polygon checker ----------------------------------------------------------

PolygonValidityChecker::PolygonValidityChecker(Polygon shape, double width, double height,
                                               std::vector<Polygon> obstacles)
    : shape_(std::move(shape)), width_(width), height_(height), obstacles_(std::move(obstacles)) {
  for (const Polygon& o : obstacles_) obstacle_boxes_.push_back(geom::bounding_box(o));
}

bool PolygonValidityChecker::placed_valid(const Polygon& placed) const {
  const Aabb box = geom::bounding_box(placed);
  if (box.min.x() < -geom::kEps || box.min.y() < -geom::kEps || box.max.x() > width_ + geom::kEps ||
      box.max.y() > height_ + geom::kEps) {
    return false;
  }
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Aabb& ob = obstacle_boxes_[i];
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
  return placed_valid(geom::convex_hull(geom::transform(shape_, a), geom::transform(shape_, Pose{b.x, b.y, a.theta})));
}

bool PolygonValidityChecker::rotation_valid(const Pose& a, const Pose& b) const {
  if (!turns(a, b)) return pose_valid(a);
  const double delta = geom::wrap_angle(b.theta - a.theta);
  for (const Polygon& hull : rotation_sweep(shape_, a.theta, delta)) {
    if (!placed_valid(geom::translate(hull, a.position()))) return false;
  }
  return true;
}

namespace {

// Points closer than this to a C-obstacle's boundary count as touching, the
// same verdict convex_overlap gives (it is 100x stricter, far below a pixel).
constexpr double kRasterEps = 1e-7;

// Blocked marks per cell while a layer is rasterized.
enum Blocked : std::uint8_t { kBlockCell = 1, kBlockEast = 2, kBlockNorth = 4, kBlockRotate = 8 };

Polygon negated(const Polygon& p) {
  Polygon out;
  out.reserve(p.size());
  for (const Vec2& v : p) out.emplace_back(-v);  // a point reflection keeps CCW order
  return out;
}

// Interval [lo, hi] of the line {axis coordinate = c} inside convex p, as
// coordinates along the other axis (axis 1: horizontal line y = c).
bool line_interval(const Polygon& p, int axis, double c, double& lo, double& hi) {
  const int other = 1 - axis;
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = p[k];
    const Vec2& b = p[(k + 1) % n];
    const double ca = a[axis], cb = b[axis];
    if ((ca < c && cb < c) || (ca > c && cb > c)) continue;
    if (ca == cb) {
      lo = std::min({lo, a[other], b[other]});
      hi = std::max({hi, a[other], b[other]});
    } else {
      const double v = a[other] + (c - ca) * (b[other] - a[other]) / (cb - ca);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return lo <= hi;
}

// Marks what the interior of C-obstacle p blocks: vertices strictly inside
// (cell_bit) and, when asked, grid edges whose open segment runs through the
// interior (edge bits along x and along y).
void rasterize(const Polygon& p, const GridLayout& g, std::vector<std::uint8_t>& blocked, std::uint8_t cell_bit,
               std::uint8_t east_bit, std::uint8_t north_bit) {
  const double d = g.spacing;
  const Aabb bb = geom::bounding_box(p);
  const int counts[2] = {g.nx, g.ny};
  // Lines of constant y (axis 1) mark vertices and east edges; lines of
  // constant x (axis 0) mark north edges.
  for (int axis = 1; axis >= 0; --axis) {
    const std::uint8_t edge_bit = axis == 1 ? east_bit : north_bit;
    if (axis == 0 && north_bit == 0) break;
    const int other = 1 - axis;
    const int n_line = counts[axis], n_along = counts[other];
    const int l0 = std::max(0, static_cast<int>(std::floor((bb.min[axis] + kRasterEps) / d)));
    const int l1 = std::min(n_line - 1, static_cast<int>(std::ceil((bb.max[axis] - kRasterEps) / d)));
    for (int l = l0; l <= l1; ++l) {
      const double c = l * d;
      if (c <= bb.min[axis] + kRasterEps || c >= bb.max[axis] - kRasterEps) continue;
      double lo = 0.0, hi = 0.0;
      if (!line_interval(p, axis, c, lo, hi) || hi - lo <= 2 * kRasterEps) continue;
      const int k0 = std::max(0, static_cast<int>(std::floor(lo / d)));
      const int k1 = std::min(n_along - 1, static_cast<int>(std::ceil(hi / d)));
      for (int k = k0; k <= k1; ++k) {
        const double v = k * d;
        const std::size_t cell = axis == 1 ? g.index(k, l) : g.index(l, k);
        if (axis == 1 && v > lo + kRasterEps && v < hi - kRasterEps) blocked[cell] |= cell_bit;
        if (edge_bit != 0 && k + 1 < n_along && std::max(v, lo) < std::min(v + d, hi) - kRasterEps) {
          blocked[cell] |= edge_bit;
        }
      }
    }
  }
}

// Vertices whose C, with shape extent box, would put the shape outside the
// workspace.
void mark_bounds(const Aabb& extent, double width, double height, const GridLayout& g,
                 std::vector<std::uint8_t>& blocked, std::uint8_t bit) {
  for (int j = 0; j < g.ny; ++j) {
    const double y = j * g.spacing;
    const bool row_out = y + extent.min.y() < -geom::kEps || y + extent.max.y() > height + geom::kEps;
    for (int i = 0; i < g.nx; ++i) {
      const double x = i * g.spacing;
      if (row_out || x + extent.min.x() < -geom::kEps || x + extent.max.x() > width + geom::kEps) {
        blocked[g.index(i, j)] |= bit;
      }
    }
  }
}

}  // namespace

void PolygonValidityChecker::classify_layer(const GridLayout& g, double theta, double rotate_by,
                                            std::uint8_t* flags) const {
  std::vector<std::uint8_t> blocked(g.cells(), 0);
  // C-obstacle of obstacle O for a shape S placed at c: c ∈ O ⊕ (−S) exactly
  // when S + c overlaps O, so every vertex and edge test becomes a point or
  // segment test against a handful of convex polygons.
  const Polygon placed = geom::transform(shape_, Pose{0.0, 0.0, theta});
  mark_bounds(geom::bounding_box(placed), width_, height_, g, blocked, kBlockCell);
  const Polygon minus_shape = negated(placed);
  for (const Polygon& o : obstacles_) {
    rasterize(geom::minkowski_sum(o, minus_shape), g, blocked, kBlockCell, kBlockEast, kBlockNorth);
  }
  if (rotate_by != 0.0) {
    const std::vector<Polygon> sweep = rotation_sweep(shape_, theta, rotate_by);
    Aabb extent = geom::bounding_box(sweep.front());
    for (const Polygon& h : sweep) {
      const Aabb b = geom::bounding_box(h);
      extent.min = extent.min.cwiseMin(b.min);
      extent.max = extent.max.cwiseMax(b.max);
    }
    mark_bounds(extent, width_, height_, g, blocked, kBlockRotate);
    for (const Polygon& h : sweep) {
      const Polygon minus_hull = negated(h);
      for (const Polygon& o : obstacles_) rasterize(geom::minkowski_sum(o, minus_hull), g, blocked, kBlockRotate, 0, 0);
    }
  }
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.index(i, j);
      std::uint8_t f = 0;
      if (!(blocked[c] & kBlockCell)) {
        f = kCellFree;
        if (i + 1 < g.nx && !(blocked[g.index(i + 1, j)] & kBlockCell) && !(blocked[c] & kBlockEast)) f |= kEdgeEast;
        if (j + 1 < g.ny && !(blocked[g.index(i, j + 1)] & kBlockCell) && !(blocked[c] & kBlockNorth)) {
          f |= kEdgeNorth;
        }
        if (rotate_by != 0.0 && !(blocked[c] & kBlockRotate)) f |= kRotateNext;
      }
      flags[c] = f;
    }
  }
}

// ---- decomposition ------------------------------------------------------------

std::optional<std::vector<Pose>> decompose_motion(const ValidityChecker& checker, const Pose& a, const Pose& b) {
  const bool moving = moves(a, b), turning = turns(a, b);
  if (!moving && !turning) {
    if (!checker.pose_valid(a)) return std::nullopt;
    return std::vector<Pose>{a};
  }
  if (!turning) {
    if (!checker.translation_valid(a, b)) return std::nullopt;
    return std::vector<Pose>{a, Pose{b.x, b.y, a.theta}};
  }
  if (!moving) {
    if (!checker.rotation_valid(a, b)) return std::nullopt;
    return std::vector<Pose>{a, Pose{a.x, a.y, b.theta}};
  }
  const Pose moved{b.x, b.y, a.theta};
  if (checker.translation_valid(a, moved) && checker.rotation_valid(moved, b)) return std::vector<Pose>{a, moved, b};
  const Pose turned{a.x, a.y, b.theta};
  if (checker.rotation_valid(a, turned) && checker.translation_valid(turned, b)) {
    return std::vector<Pose>{a, turned, b};
  }
  return std::nullopt;
}

bool PolygonValidityChecker::push_allowed(double theta, const Vec2& dir) const {
  return !push_rule_ || push_rule_->allows(theta, dir);
}

namespace {

bool pieces_pushable(const ValidityChecker& checker, const std::vector<Pose>& poses) {
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Pose &p = poses[i - 1], &q = poses[i];
    if (moves(p, q) && !checker.push_allowed(p.theta, q.position() - p.position())) return false;
  }
  return true;
}

// Checks the chain a -> waypoints... and returns its poses without repeats.
std::optional<std::vector<Pose>> checked_chain(const ValidityChecker& checker, const std::vector<Pose>& chain) {
  std::vector<Pose> out{chain.front()};
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const Pose &p = out.back(), &q = chain[i];
    const bool m = moves(p, q), t = turns(p, q);
    if (!m && !t) continue;
    if (m && (!checker.translation_valid(p, q) || !checker.push_allowed(p.theta, q.position() - p.position()))) {
      return std::nullopt;
    }
    if (t && !checker.rotation_valid(p, q)) return std::nullopt;
    out.push_back(q);
  }
  return out;
}

}  // namespace

std::optional<std::vector<Pose>> pushable_motion(const ValidityChecker& checker, const Pose& a, const Pose& b) {
  auto straight = decompose_motion(checker, a, b);
  if (straight && pieces_pushable(checker, *straight)) return straight;
  // Axis-parallel pieces; the turn at the start or at the end.
  for (const bool turn_first : {false, true}) {
    const double th = turn_first ? b.theta : a.theta;
    for (const bool x_first : {true, false}) {
      const Pose corner = x_first ? Pose{b.x, a.y, th} : Pose{a.x, b.y, th};
      std::vector<Pose> chain{a};
      if (turn_first) chain.push_back(Pose{a.x, a.y, th});
      chain.push_back(corner);
      chain.push_back(Pose{b.x, b.y, th});
      if (!turn_first) chain.push_back(b);
      if (auto poses = checked_chain(checker, chain)) return poses;
    }
  }
  return std::nullopt;
}

}  // namespace rp::planner
