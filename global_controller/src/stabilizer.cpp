#include "rigorpush/controller/stabilizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rp::controller {

StabilizerParams StabilizerParams::from_scenario(const scenario::Scenario& s) {
  StabilizerParams p;
  p.robot_diameter = s.robots.diameter;
  p.rest_distance = s.rest_distance();
  p.gamma = s.controller.rotation_gamma;
  return p;
}

using geom::Vec2;

Stabilizer::Stabilizer(geom::Polygon shape, StabilizerParams params) : shape_(std::move(shape)), params_(params) {}

void Stabilizer::reset_memory() { memory_.fill(std::nullopt); }

std::size_t Stabilizer::choose_edge(int ray, const Vec2& dir) {
  const std::size_t n = shape_.size();
  const auto hit = geom::figure19_hit(dir, shape_, params_.robot_diameter);
  if (!hit) return 0;
  std::size_t edge = hit->edge;
  auto& mem = memory_[static_cast<std::size_t>(ray)];
  if (mem && *mem != edge) {
    const Vec2& a = shape_[*mem];
    const Vec2& b = shape_[(*mem + 1) % n];
    if (geom::distance_point_segment(hit->point, a, b) <= params_.robot_diameter) edge = *mem;
  }
  mem = edge;
  return edge;
}

Vec2 Stabilizer::balance_on_edge(std::size_t edge) const {
  // The foot of the perpendicular from C: a push there acts through C.
  const Vec2& a = shape_[edge];
  const Vec2& b = shape_[(edge + 1) % shape_.size()];
  const Vec2 ab = b - a;
  const double len = ab.norm();
  const double t = -a.dot(ab) / (len * len);
  // Keep it where a robot can touch the edge itself, not a corner.
  const double margin = std::min(0.5, 0.5 * params_.robot_diameter / len);
  return a + ab * std::clamp(t, margin, 1.0 - margin);
}

Vec2 Stabilizer::inset_vertex(std::size_t edge, bool end) const {
  const Vec2& a = shape_[edge];
  const Vec2& b = shape_[(edge + 1) % shape_.size()];
  const double len = (b - a).norm();
  const double t = std::min(0.5, 0.5 * params_.robot_diameter / len);
  return end ? b + (a - b) * t : a + (b - a) * t;
}

Vec2 Stabilizer::rest_for(const Vec2& balance) const {
  const double r = balance.norm();
  if (r < 1e-9) return balance;
  return balance * ((r + params_.rest_distance) / r);
}

double Stabilizer::shrink_gamma(const Rays& dirs, const Edges& edges) const {
  // Rotation points: L3 and L4 turned by +γ give the counter-clockwise pair
  // (l_r behind C on the left, r_r ahead of it on the right), -γ the
  // clockwise pair. γ shrinks until each stays on its balance point's edge,
  // so the turn stays balanced (Figure 21b).
  double g = params_.gamma;
  for (int attempt = 0; attempt < 4; ++attempt) {
    bool same = true;
    for (double sign : {1.0, -1.0}) {
      for (int side = 2; side <= 3; ++side) {
        const auto hit =
            geom::ray_exit(Vec2{0, 0}, geom::rotate(dirs[static_cast<std::size_t>(side)], sign * g), shape_);
        same = same && hit && hit->edge == edges[static_cast<std::size_t>(side)];
      }
    }
    if (same) break;
    g *= 0.5;
  }
  return g;
}

std::pair<Vec2, std::size_t> Stabilizer::rotation_point(int side, double sign, const Rays& dirs, const Edges& edges,
                                                        double g) const {
  // Each rotation point lies on its side's balance edge, on the side of the
  // foot of the perpendicular from C that turns M the wanted way: a push
  // along the edge's inward normal at foot + s·t (t along the edge in vertex
  // order) has torque s·f about C, so s > 0 turns M counter-clockwise. How
  // far from the foot: where the thesis's ray at ±γ meets the edge, but at
  // least 60% of the way to the edge's end (a ray at 20° from a thin bar's
  // long side lands so near C that two robots cannot beat the floor's
  // friction torque) and never closer than a robot diameter to the corner.
  // For a rectangle with γ = 20° this is the thesis's l_r, l_l, r_r, r_l.
  const std::size_t e = edges[static_cast<std::size_t>(side)];
  const Vec2& a = shape_[e];
  const Vec2& b = shape_[(e + 1) % shape_.size()];
  const double len = (b - a).norm();
  const Vec2 t = (b - a) / len;
  const double foot = -a.dot(t);  // distance of the foot from a along the edge
  const double reach_end = sign > 0 ? len - foot : foot;
  const double margin = std::min(params_.robot_diameter, 0.25 * len);
  double s_abs = 0.6 * reach_end;
  const auto hit = geom::ray_exit(Vec2{0, 0}, geom::rotate(dirs[static_cast<std::size_t>(side)], sign * g), shape_);
  if (hit && hit->edge == e) s_abs = std::max(s_abs, std::abs((hit->point - a).dot(t) - foot));
  s_abs = std::min(s_abs, reach_end - margin);
  const double along = std::clamp(foot + sign * s_abs, margin, len - margin);
  return {Vec2(a + t * along), e};
}

void Stabilizer::update(const geom::Pose& pose, const Vec2& axis_in, bool vertex_couples) {
  const Vec2 axis = axis_in.normalized();
  const Vec2 left{-axis.y(), axis.x()};
  const Rays dirs{axis, -axis, left, -left};  // L1..L4
  Edges edges{};
  for (int i = 0; i < 4; ++i) edges[static_cast<std::size_t>(i)] = choose_edge(i, dirs[static_cast<std::size_t>(i)]);

  auto set = [&](PointType t, const Vec2& p, std::size_t e) {
    const auto i = static_cast<std::size_t>(t);
    body_[i] = p;
    edge_[i] = e;
    normal_[i] = body_normal(e);
    at_vertex_[i] = false;
  };
  const Vec2 pu = balance_on_edge(edges[1]);
  const Vec2 la = balance_on_edge(edges[2]);
  const Vec2 ra = balance_on_edge(edges[3]);
  set(PointType::PushBalance, pu, edges[1]);
  set(PointType::PushRest, rest_for(pu), edges[1]);
  set(PointType::LeftBalance, la, edges[2]);
  set(PointType::LeftRest, rest_for(la), edges[2]);
  set(PointType::RightBalance, ra, edges[3]);
  set(PointType::RightRest, rest_for(ra), edges[3]);

  // Orientation points on the left edge, named by their effect (the thesis
  // draws them in screen coordinates, y down): pushing the vertex ahead of C
  // turns M clockwise (l_o), the one behind turns it counter-clockwise (r_o).
  const std::size_t e3 = edges[2];
  const Vec2 v_start = inset_vertex(e3, false);
  const Vec2 v_end = inset_vertex(e3, true);
  const bool end_ahead = v_end.dot(axis) >= v_start.dot(axis);
  set(PointType::LeftOrientL, end_ahead ? v_end : v_start, e3);
  set(PointType::LeftOrientR, end_ahead ? v_start : v_end, e3);

  gamma_used_ = shrink_gamma(dirs, edges);
  auto rot_point = [&](int side, double sign) { return rotation_point(side, sign, dirs, edges, gamma_used_); };
  const auto [lr, elr] = rot_point(2, +1.0);
  const auto [ll, ell] = rot_point(2, -1.0);
  const auto [rr, err] = rot_point(3, +1.0);
  const auto [rl, erl] = rot_point(3, -1.0);
  set(PointType::LeftRotCcw, lr, elr);
  set(PointType::LeftRotCw, ll, ell);
  set(PointType::RightRotCcw, rr, err);
  set(PointType::RightRotCw, rl, erl);
  vertex_couple_ = false;
  if (vertex_couples) couple_at_vertex(dirs, edges);

  for (std::size_t i = 0; i < body_.size(); ++i) {
    world_[i] = geom::rotate(body_[i], pose.theta) + pose.position();
  }
  axis_angle_ = std::atan2(axis.y(), axis.x()) + pose.theta;
  pose_ = pose;
}

void Stabilizer::couple_at_vertex(const Rays& dirs, const Edges& edges) {
  // A couple on two edges whose normals are not opposite (a triangle's, an
  // odd polygon's) pushes C along their sum nearly as hard as it turns M;
  // the floor's friction force gives way before its torque does, and M
  // slides more than it turns (an acute triangle at 12 robots: 1 px off p_i
  // per 4° turned, then a temporary push, for 1893 steps). Push instead at
  // the vertex V of M farthest from one side's edge, along that edge's
  // outward normal n: with the edge side pushing along -n the net force is
  // zero, whatever the shape, and the torque per unit push is the edge
  // point's distance from V along the edge. Shapes with opposite edges
  // (rectangles, bars, even polygons) keep the thesis's couple.
  constexpr double kOpposite = 1.0 - 1e-9;
  const Vec2 nl = body_normal(edges[2]);
  const Vec2 nr = body_normal(edges[3]);
  vertex_couple_ = nl.dot(nr) > -kOpposite;
  if (!vertex_couple_) return;
  // The side whose edge faces its ray squarely keeps it: the candidate
  // frames of best_couple_axis put L3 or L4 along an edge's normal.
  const bool left_edge = nl.dot(dirs[2]) >= nr.dot(dirs[3]);
  const std::size_t e = edges[left_edge ? 2 : 3];
  const Vec2& a = shape_[e];
  const Vec2& b = shape_[(e + 1) % shape_.size()];
  const double len = (b - a).norm();
  const Vec2 t = (b - a) / len;
  const Vec2 n = body_normal(e);
  const double margin = std::min(params_.robot_diameter, 0.25 * len);
  double far = -std::numeric_limits<double>::infinity();
  for (const Vec2& v : shape_) far = std::max(far, -v.dot(n));
  Vec2 vertices{0, 0};
  for (const double sign : {1.0, -1.0}) {
    // Along the edge towards the end that turns M the wanted way (torque
    // sign·(p - V)·t), as far as a robot can touch the edge; of the vertices
    // farthest from it (two where an edge parallel to it lies opposite) the
    // one with the longer lever.
    const Vec2 p = a + t * (sign > 0 ? len - margin : margin);
    std::size_t vi = 0;
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < shape_.size(); ++i) {
      const double lever = sign * (p - shape_[i]).dot(t);
      if (-shape_[i].dot(n) >= far - 1e-6 * len && lever > best) {
        best = lever;
        vi = i;
      }
    }
    const bool ccw = sign > 0;
    const PointType edge_point = couple_point_of(left_edge ? Specialty::LeftAdjuster : Specialty::RightAdjuster, ccw);
    const PointType vertex_point = couple_point_of(left_edge ? Specialty::RightAdjuster : Specialty::LeftAdjuster, ccw);
    body_[static_cast<std::size_t>(edge_point)] = p;
    edge_[static_cast<std::size_t>(edge_point)] = e;
    normal_[static_cast<std::size_t>(edge_point)] = n;
    body_[static_cast<std::size_t>(vertex_point)] = shape_[vi];
    edge_[static_cast<std::size_t>(vertex_point)] = vi;
    normal_[static_cast<std::size_t>(vertex_point)] = -n;
    at_vertex_[static_cast<std::size_t>(vertex_point)] = true;
    vertices += 0.5 * shape_[vi];
  }
  // The vertex side waits straight out from its vertex, so it comes in
  // along its push: from the side it would rub the adjacent edge and never
  // see its point (an acute triangle's apex, approached along an edge).
  const auto rest = static_cast<std::size_t>(left_edge ? PointType::RightRest : PointType::LeftRest);
  body_[rest] = vertices - n * params_.rest_distance;
  edge_[rest] = e;
  normal_[rest] = -n;
}

Vec2 Stabilizer::body_normal(std::size_t e) const {
  const Vec2 edge = shape_[(e + 1) % shape_.size()] - shape_[e];
  return Vec2{edge.y(), -edge.x()}.normalized();
}

Vec2 Stabilizer::world_normal(PointType t) const {
  return geom::rotate(normal_[static_cast<std::size_t>(t)], pose_.theta);
}

}  // namespace rp::controller
