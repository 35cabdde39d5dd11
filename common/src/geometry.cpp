#include "rigorpush/common/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace rp::geom {

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double wrap_angle(double angle) {
  double a = std::fmod(angle, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

double deg_to_rad(double deg) { return deg * kPi / 180.0; }
double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

Polygon transform(const Polygon& poly, const Pose& pose) {
  Polygon out;
  out.reserve(poly.size());
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  for (const Vec2& v : poly) {
    out.emplace_back(c * v.x() - s * v.y() + pose.x, s * v.x() + c * v.y() + pose.y);
  }
  return out;
}

Polygon translate(const Polygon& poly, const Vec2& offset) {
  Polygon out;
  out.reserve(poly.size());
  for (const Vec2& v : poly) out.push_back(v + offset);
  return out;
}

double signed_area(const Polygon& poly) {
  double a = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) a += cross(poly[i], poly[(i + 1) % n]);
  return 0.5 * a;
}

Vec2 centroid(const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n == 0) return {0.0, 0.0};
  const double a = signed_area(poly);
  if (std::abs(a) < kEps) {
    Vec2 m{0.0, 0.0};
    for (const Vec2& v : poly) m += v;
    return m / static_cast<double>(n);
  }
  // Shift to the first vertex so large coordinates do not cost precision.
  const Vec2 o = poly[0];
  Vec2 c{0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = poly[i] - o;
    const Vec2 q = poly[(i + 1) % n] - o;
    c += (p + q) * cross(p, q);
  }
  return o + c / (6.0 * a);
}

Aabb bounding_box(const Polygon& poly) {
  Aabb box{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
           {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  for (const Vec2& v : poly) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

namespace {

Circle circle_two(const Vec2& a, const Vec2& b) { return {(a + b) / 2.0, (a - b).norm() / 2.0}; }

Circle circle_three(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a;
  const Vec2 ac = c - a;
  const double d = 2.0 * cross(ab, ac);
  if (std::abs(d) < kEps) {
    // Collinear: the two farthest points span the circle.
    Circle best = circle_two(a, b);
    for (const Circle& cand : {circle_two(a, c), circle_two(b, c)}) {
      if (cand.radius > best.radius) best = cand;
    }
    return best;
  }
  const double ab2 = ab.squaredNorm();
  const double ac2 = ac.squaredNorm();
  const Vec2 off{(ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d};
  return {a + off, off.norm()};
}

bool in_circle(const Circle& c, const Vec2& p) { return (p - c.center).norm() <= c.radius * (1.0 + 1e-12) + 1e-9; }

}  // namespace

Circle smallest_enclosing_circle(const std::vector<Vec2>& points) {
  if (points.empty()) return {};
  std::vector<Vec2> pts = points;
  // Fixed seed: the expected-linear bound needs a random order, reproducible
  // results need the same one every time.
  std::mt19937 rng(12345u);
  std::shuffle(pts.begin(), pts.end(), rng);
  Circle c{pts[0], 0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (in_circle(c, pts[i])) continue;
    c = {pts[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (in_circle(c, pts[j])) continue;
      c = circle_two(pts[i], pts[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (in_circle(c, pts[k])) continue;
        c = circle_three(pts[i], pts[j], pts[k]);
      }
    }
  }
  return c;
}

Polygon convex_hull(const Polygon& a, const Polygon& b) {
  std::vector<Vec2> pts = a;
  pts.insert(pts.end(), b.begin(), b.end());
  return convex_hull(std::move(pts));
}

Polygon convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() < kEps; }),
            pts.end());
  if (pts.size() < 3) return pts;
  Polygon hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && orient(hull[k - 2], hull[k - 1], pts[i]) <= kEps) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && orient(hull[k - 2], hull[k - 1], pts[i - 1]) <= kEps) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  if (hull.size() < 3) return hull;
  // Start from the lowest, then leftmost, vertex (the thesis's convention).
  const auto lowest = std::min_element(hull.begin(), hull.end(), [](const Vec2& a, const Vec2& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  });
  std::rotate(hull.begin(), lowest, hull.end());
  return hull;
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient(c, d, a);
  const double d2 = orient(c, d, b);
  const double d3 = orient(a, b, c);
  const double d4 = orient(a, b, d);
  auto sgn = [](double v) { return (v > kEps) - (v < -kEps); };
  const int s1 = sgn(d1), s2 = sgn(d2), s3 = sgn(d3), s4 = sgn(d4);
  if (s1 * s2 < 0 && s3 * s4 < 0) return true;
  auto on_seg = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return std::min(p.x(), q.x()) - kEps <= r.x() && r.x() <= std::max(p.x(), q.x()) + kEps &&
           std::min(p.y(), q.y()) - kEps <= r.y() && r.y() <= std::max(p.y(), q.y()) + kEps;
  };
  if (s1 == 0 && on_seg(c, d, a)) return true;
  if (s2 == 0 && on_seg(c, d, b)) return true;
  if (s3 == 0 && on_seg(a, b, c)) return true;
  if (s4 == 0 && on_seg(a, b, d)) return true;
  return false;
}

bool is_simple(const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if ((poly[i] - poly[(i + 1) % n]).norm() < kEps) return false;  // repeated vertex
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec2& c = poly[j];
      const Vec2& d = poly[(j + 1) % n];
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Vec2 shared = (j == i + 1) ? b : a;
        const Vec2 u = ((j == i + 1) ? a : b) - shared;
        const Vec2 v = ((j == i + 1) ? d : c) - shared;
        if (std::abs(cross(u, v)) < kEps * u.norm() * v.norm() && u.dot(v) > 0.0) return false;
        continue;
      }
      if (segments_intersect(a, b, c, d)) return false;
    }
  }
  return true;
}

bool is_convex_ccw(const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n < 3 || !is_simple(poly)) return false;
  if (signed_area(poly) <= kEps) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const Vec2& c = poly[(i + 2) % n];
    const double scale = (b - a).norm() * (c - b).norm();
    if (orient(a, b, c) < -1e-12 * scale) return false;
  }
  return true;
}

namespace {

Polygon drop_collinear(const Polygon& poly) {
  Polygon out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = poly[(i + n - 1) % n];
    const Vec2& cur = poly[i];
    const Vec2& next = poly[(i + 1) % n];
    const double scale = (cur - prev).norm() * (next - cur).norm();
    if ((cur - prev).norm() < kEps) continue;
    if (std::abs(orient(prev, cur, next)) <= 1e-12 * scale + 1e-12) continue;
    out.push_back(cur);
  }
  return out;
}

std::size_t lowest_index(const Polygon& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i].y() < p[best].y() || (p[i].y() == p[best].y() && p[i].x() < p[best].x())) best = i;
  }
  return best;
}

}  // namespace

Polygon minkowski_sum(const Polygon& a_in, const Polygon& b_in) {
  if (a_in.empty()) return b_in;
  if (b_in.empty()) return a_in;
  const Polygon a = drop_collinear(a_in);
  const Polygon b = drop_collinear(b_in);
  // A polygon too small to have a side (a square of side 1e-320, found by
  // fuzz_samples through a plan request's buffer) drops to no vertex: the
  // sum is then the other polygon, as for a point.
  if (a.empty()) return b.empty() ? a_in : b;
  if (b.empty()) return a;
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  const std::size_t ia = lowest_index(a);
  const std::size_t ib = lowest_index(b);
  Polygon out;
  out.reserve(n + m);
  std::size_t i = 0, j = 0;
  // Each polygon's edges are already sorted by polar angle from its lowest
  // vertex; merging the two sequences walks the sum's boundary once.
  while (i < n || j < m) {
    out.push_back(a[(ia + i) % n] + b[(ib + j) % m]);
    const Vec2 ea = a[(ia + i + 1) % n] - a[(ia + i) % n];
    const Vec2 eb = b[(ib + j + 1) % m] - b[(ib + j) % m];
    if (i == n) {
      ++j;
    } else if (j == m) {
      ++i;
    } else {
      const double c = cross(ea, eb);
      if (c > 0.0) {
        ++i;
      } else if (c < 0.0) {
        ++j;
      } else {
        ++i;
        ++j;
      }
    }
  }
  return drop_collinear(out);
}

namespace {
// Smallest signed distance of p inside the lines of a CCW polygon's edges
// (negative: outside one of them).
double inside_margin(const Vec2& p, const Polygon& poly) {
  double margin = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const double len = (b - a).norm();
    if (len > 0.0) margin = std::min(margin, cross(b - a, p - a) / len);
  }
  return margin;
}
}  // namespace

bool point_in_convex(const Vec2& p, const Polygon& poly, double eps) {
  return poly.size() >= 3 && inside_margin(p, poly) >= -eps;
}

bool point_strictly_in_convex(const Vec2& p, const Polygon& poly, double eps) {
  return poly.size() >= 3 && inside_margin(p, poly) > eps;
}

bool point_in_polygon(const Vec2& p, const Polygon& poly) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

namespace {

// Smallest overlap of the two projections over a's edge normals; negative
// means a's edges separate them by that gap.
double min_overlap_on_axes(const Polygon& a, const Polygon& b) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = a[(i + 1) % n] - a[i];
    const double len = e.norm();
    if (len < kEps) continue;
    const Vec2 axis{e.y() / len, -e.x() / len};  // outward for CCW
    double amin = std::numeric_limits<double>::infinity(), amax = -amin;
    double bmin = amin, bmax = -amin;
    for (const Vec2& v : a) {
      const double d = axis.dot(v);
      amin = std::min(amin, d);
      amax = std::max(amax, d);
    }
    for (const Vec2& v : b) {
      const double d = axis.dot(v);
      bmin = std::min(bmin, d);
      bmax = std::max(bmax, d);
    }
    best = std::min(best, std::min(amax - bmin, bmax - amin));
  }
  return best;
}

}  // namespace

double convex_penetration(const Polygon& a, const Polygon& b) {
  if (a.size() < 2 || b.size() < 2) return -std::numeric_limits<double>::infinity();
  return std::min(min_overlap_on_axes(a, b), min_overlap_on_axes(b, a));
}

bool convex_overlap(const Polygon& a, const Polygon& b, double eps) { return convex_penetration(a, b) > eps; }

std::optional<std::pair<double, double>> clip_segment(const Vec2& p, const Vec2& q, const Polygon& poly) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = q - p;
  const std::size_t n = poly.size();
  if (n < 3) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    const Vec2 normal{e.y(), -e.x()};      // outward, unnormalized
    const double num = normal.dot(p - a);  // > 0: p outside this edge
    const double den = normal.dot(d);
    if (std::abs(den) < 1e-15) {
      if (num > 0.0) return std::nullopt;
      continue;
    }
    const double t = -num / den;
    if (den < 0.0) {
      t0 = std::max(t0, t);  // entering
    } else {
      t1 = std::min(t1, t);  // leaving
    }
    if (t0 > t1) return std::nullopt;
  }
  return std::make_pair(t0, t1);
}

bool segment_crosses_interior(const Vec2& p, const Vec2& q, const Polygon& poly, double eps) {
  const double len = (q - p).norm();
  if (len < kEps) return point_strictly_in_convex(p, poly, eps);
  const auto clip = clip_segment(p, q, poly);
  if (!clip) return false;
  if ((clip->second - clip->first) * len <= eps) return false;
  // A chord of positive length can still run along an edge: test its midpoint.
  const Vec2 mid = p + (q - p) * (0.5 * (clip->first + clip->second));
  return point_strictly_in_convex(mid, poly, eps);
}

bool segment_intersects_convex(const Vec2& p, const Vec2& q, const Polygon& poly) {
  if (point_in_convex(p, poly, 1e-9) || point_in_convex(q, poly, 1e-9)) return true;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (segments_intersect(p, q, poly[i], poly[(i + 1) % n])) return true;
  }
  return false;
}

double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 < 1e-18) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return (p - (a + ab * t)).norm();
}

double distance_point_boundary(const Vec2& p, const Polygon& poly) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) best = std::min(best, distance_point_segment(p, poly[i], poly[(i + 1) % n]));
  return best;
}

Vec2 closest_boundary_point(const Vec2& p, const Polygon& poly) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 out = poly.empty() ? p : poly[0];
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 ab = poly[(i + 1) % n] - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 < 1e-18 ? 0.0 : std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
    const Vec2 c = a + ab * t;
    const double d = (p - c).norm();
    if (d < best) {
      best = d;
      out = c;
    }
  }
  return out;
}

double distance_point_convex(const Vec2& p, const Polygon& poly) {
  return point_in_convex(p, poly) ? 0.0 : distance_point_boundary(p, poly);
}

double distance_segment_convex(const Vec2& p, const Vec2& q, const Polygon& poly) {
  if (segment_intersects_convex(p, q, poly)) return 0.0;
  double best = std::min(distance_point_boundary(p, poly), distance_point_boundary(q, poly));
  for (const Vec2& v : poly) best = std::min(best, distance_point_segment(v, p, q));
  return best;
}

double distance_convex(const Polygon& a, const Polygon& b) {
  if (convex_penetration(a, b) >= 0.0) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Vec2& v : a) best = std::min(best, distance_point_boundary(v, b));
  for (const Vec2& v : b) best = std::min(best, distance_point_boundary(v, a));
  return best;
}

std::optional<RayHit> ray_exit(const Vec2& origin, const Vec2& dir, const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n < 3 || dir.norm() < kEps) return std::nullopt;
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2 e = poly[(i + 1) % n] - a;
    const Vec2 normal{e.y(), -e.x()};
    const double den = normal.dot(dir);
    if (den <= 1e-15) continue;  // edge not in front of the ray
    const double t = -normal.dot(origin - a) / den;
    if (t < -kEps) continue;
    if (!best || t < best->t) best = RayHit{origin + dir * t, i, t};
  }
  return best;
}

std::optional<RayHit> figure19_hit(const Vec2& dir, const Polygon& poly, double margin) {
  auto hit = ray_exit(Vec2{0, 0}, dir, poly);
  if (!hit) return hit;
  const std::size_t n = poly.size();
  const Vec2& a = poly[hit->edge];
  const Vec2& b = poly[(hit->edge + 1) % n];
  if ((hit->point - b).norm() <= std::min(margin, 0.25 * (b - a).norm())) hit->edge = (hit->edge + 1) % n;
  return hit;
}

Polygon offset_convex(const Polygon& poly, double d) {
  const std::size_t n = poly.size();
  if (n < 3 || d <= 0.0) return poly;
  std::vector<std::pair<Vec2, Vec2>> lines;  // point, direction
  lines.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = poly[(i + 1) % n] - poly[i];
    const Vec2 normal = Vec2{e.y(), -e.x()}.normalized();
    lines.emplace_back(poly[i] + normal * d, e);
  }
  Polygon out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& [p1, d1] = lines[(i + n - 1) % n];
    const auto& [p2, d2] = lines[i];
    const double den = cross(d1, d2);
    if (std::abs(den) < 1e-12) {
      out.push_back(p2);
      continue;
    }
    const double t = cross(p2 - p1, d2) / den;
    out.push_back(p1 + d1 * t);
  }
  return out;
}

Polygon offset_convex_round(const Polygon& poly, double d, double max_step) {
  const std::size_t n = poly.size();
  if (n < 3 || d <= 0.0) return poly;
  Polygon out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e_in = poly[i] - poly[(i + n - 1) % n];
    const Vec2 e_out = poly[(i + 1) % n] - poly[i];
    const double a0 = std::atan2(-e_in.x(), e_in.y());  // outward normal of the edge ending here
    double turn = std::atan2(cross(e_in, e_out), e_in.dot(e_out));
    if (turn < 0.0) turn = 0.0;  // collinear or numerically reflex: no arc
    const int pieces = std::max(1, static_cast<int>(std::ceil(turn / max_step)));
    const double step = turn / pieces;
    // Points on the circle of radius d / cos(step / 2) make each chord tangent
    // to the true arc, so the arc never pokes outside the polygon's inside.
    const double r = d / std::cos(0.5 * step);
    out.push_back(poly[i] + Vec2{std::cos(a0), std::sin(a0)} * d);
    for (int k = 0; k < pieces; ++k) {
      const double a = a0 + (k + 0.5) * step;
      out.push_back(poly[i] + Vec2{std::cos(a), std::sin(a)} * r);
    }
    out.push_back(poly[i] + Vec2{std::cos(a0 + turn), std::sin(a0 + turn)} * d);
  }
  return out;
}

Polygon square(double h) { return {{-h, -h}, {h, -h}, {h, h}, {-h, h}}; }

double sweep_radius(const Polygon& poly, const Vec2& centre) {
  double r = 0.0;
  for (const Vec2& v : poly) r = std::max(r, (v - centre).norm());
  return r;
}

Polygon disk_polygon(double radius, int sides) {
  Polygon out;
  const double r = radius / std::cos(kPi / sides);
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * kPi * i / sides;
    out.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return out;
}

double mean_radius(const Polygon& poly) {
  const Vec2 c = centroid(poly);
  double sum = 0.0, area = 0.0;
  constexpr int kN = 24;  // barycentric subdivisions per fan triangle
  for (std::size_t e = 0; e < poly.size(); ++e) {
    const Vec2 a = poly[e] - c, b = poly[(e + 1) % poly.size()] - c;
    const double tri = 0.5 * std::abs(cross(a, b));
    if (tri <= 0.0) continue;
    double acc = 0.0;
    int cnt = 0;
    // Centroids of the kN² equal sub-triangles: upright and inverted ones.
    for (int i = 0; i < kN; ++i) {
      for (int j = 0; j < kN - i; ++j) {
        acc += (a * ((i + 1.0 / 3.0) / kN) + b * ((j + 1.0 / 3.0) / kN)).norm();
        ++cnt;
        if (i + j < kN - 1) {
          acc += (a * ((i + 2.0 / 3.0) / kN) + b * ((j + 2.0 / 3.0) / kN)).norm();
          ++cnt;
        }
      }
    }
    sum += tri * acc / cnt;
    area += tri;
  }
  return area > 0.0 ? sum / area : 0.0;
}

double gyration_sq(const Polygon& poly) {
  // Polar second moment of the uniform lamina about its centroid, per unit
  // area: the sum over the fan triangles from the centroid.
  const Vec2 c = centroid(poly);
  double j = 0.0, area2 = 0.0;
  for (std::size_t e = 0; e < poly.size(); ++e) {
    const Vec2 a = poly[e] - c, b = poly[(e + 1) % poly.size()] - c;
    const double cr = cross(a, b);
    j += cr * (a.dot(a) + a.dot(b) + b.dot(b));
    area2 += cr;
  }
  return std::abs(area2) > 0.0 ? j / (6.0 * area2) : 0.0;
}

}  // namespace rp::geom
