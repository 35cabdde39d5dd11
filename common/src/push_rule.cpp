#include "rigorpush/common/push_rule.hpp"

#include <algorithm>
#include <cmath>

namespace rp {

using geom::Vec2;

namespace {

// Angle between the push direction (body frame) and edge e's inward normal,
// or π when the foot of the perpendicular from C misses the edge's middle:
// a robot radius in from each end, or the middle half of an edge shorter
// than two diameters (the stabilizer clamps its balance point the same way).
double edge_obliquity(const geom::Polygon& m, std::size_t e, const Vec2& push_body, double radius) {
  const Vec2& a = m[e];
  const Vec2& b = m[(e + 1) % m.size()];
  const Vec2 ab = b - a;
  const double len = ab.norm();
  if (len < 1e-9) return geom::kPi;
  const double margin = std::min(radius, 0.25 * len);
  const double foot = -a.dot(ab) / len;  // px from a along the edge
  if (foot < margin || foot > len - margin) return geom::kPi;
  const Vec2 inward = Vec2{-ab.y(), ab.x()} / len;  // CCW polygon: left of a->b points in
  return std::acos(std::clamp(inward.dot(push_body), -1.0, 1.0));
}

}  // namespace

double PushRule::obliquity(double theta, const Vec2& dir) const {
  if (shape.size() < 3 || dir.norm() < 1e-12) return geom::kPi;
  const Vec2 push_body = geom::rotate(dir.normalized(), -theta);
  const auto hit = geom::ray_exit(Vec2{0, 0}, -push_body, shape);
  if (!hit) return geom::kPi;
  const double radius = 0.5 * robot_diameter;
  // The pusher stands on the edge the stabilizer gives the ray (Figure 19:
  // the next edge when the ray leaves within a diameter of an edge's end).
  // Judging the edge the ray leaves through instead let a temporary push
  // meant for an obtuse triangle's short side push on its long one, 80°
  // off, and drive C out of its bound.
  const auto given = geom::figure19_hit(-push_body, shape, robot_diameter);
  double worst = edge_obliquity(shape, given->edge, push_body, radius);
  // A hit within a robot radius of a corner (a quarter of a short edge) may
  // put the pusher on either edge (the stabilizer's Figure 19 rule): both
  // must be square.
  const std::size_t n = shape.size();
  const double margin = std::min(radius, 0.25 * (shape[(hit->edge + 1) % n] - shape[hit->edge]).norm());
  if ((hit->point - shape[(hit->edge + 1) % n]).norm() <= margin) {
    worst = std::max(worst, edge_obliquity(shape, (hit->edge + 1) % n, push_body, radius));
  }
  if ((hit->point - shape[hit->edge]).norm() <= margin) {
    worst = std::max(worst, edge_obliquity(shape, (hit->edge + n - 1) % n, push_body, radius));
  }
  return worst;
}

double PushRule::adjuster_cos(double theta, const Vec2& dir, int side) const {
  if (shape.size() < 3 || dir.norm() < 1e-12) return -1.0;
  const Vec2 d = geom::rotate(dir.normalized(), -theta);
  const Vec2 left{-d.y(), d.x()};
  const Vec2 ray = left * static_cast<double>(side);  // from C to the adjuster's side
  // The edge the stabilizer gives that adjuster (its Figure 19 rule).
  const auto hit = geom::figure19_hit(ray, shape, robot_diameter);
  if (!hit) return -1.0;
  const std::size_t n = shape.size();
  const std::size_t e = hit->edge;
  const Vec2 ab = shape[(e + 1) % n] - shape[e];
  const Vec2 inward = Vec2{-ab.y(), ab.x()}.normalized();
  return inward.dot(-ray);  // the adjuster pushes M away from its side
}

bool PushRule::allows(double theta, const Vec2& move) const {
  if (move.norm() < min_push) return true;
  if (obliquity(theta, move) > max_obliquity + 1e-9) return false;
  if (adjuster_min_cos <= 0.0) return true;
  return adjuster_cos(theta, move, 1) > adjuster_min_cos && adjuster_cos(theta, move, -1) > adjuster_min_cos;
}

}  // namespace rp
