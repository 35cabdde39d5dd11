#include "rigorpush/controller/couple_axis.hpp"

#include <cmath>
#include <limits>

namespace rp::controller {

using geom::Vec2;

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double CoupleQuality::drift_ratio() const {
  return turns && torque > 0.0 ? net_force / torque : std::numeric_limits<double>::infinity();
}

CoupleQuality couple_quality(const geom::Polygon& shape, const StabilizerParams& p, const Vec2& axis_body, bool ccw) {
  Stabilizer st(shape, p);
  st.update(geom::Pose{0, 0, 0}, axis_body, true);
  const double sign = ccw ? 1.0 : -1.0;
  CoupleQuality q;
  Vec2 net{0, 0};
  bool each_turns = true;
  for (Specialty s : {Specialty::LeftAdjuster, Specialty::RightAdjuster}) {
    const PointType t = couple_point_of(s, ccw);
    const Vec2 push = -st.world_normal(t);  // pose 0: world == body
    const double lever = sign * cross(st.body_point(t), push);
    each_turns = each_turns && lever > 0.0;
    q.torque += lever;
    net += push;
  }
  // A vertex couple's two pushes cancel: only their sum's torque matters
  // (the vertex side may lean against the turn on its own).
  q.turns = st.vertex_couple() ? q.torque > 0.0 : each_turns;
  q.net_force = net.norm();
  return q;
}

Vec2 best_couple_axis(const geom::Polygon& shape, const StabilizerParams& p, bool ccw, const Vec2& preferred) {
  std::vector<Vec2> candidates{preferred.normalized()};
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const Vec2 e = shape[(i + 1) % shape.size()] - shape[i];
    const Vec2 n = Vec2{e.y(), -e.x()}.normalized();  // outward for a CCW polygon
    candidates.push_back(geom::rotate(n, -0.5 * geom::kPi));  // L3 (left) along n
    candidates.push_back(geom::rotate(n, 0.5 * geom::kPi));   // L4 (right) along n
  }
  constexpr double kTie = 1e-9;
  Vec2 best = candidates.front();
  CoupleQuality best_q = couple_quality(shape, p, best, ccw);
  for (std::size_t i = 1; i < candidates.size(); ++i) {
    const CoupleQuality q = couple_quality(shape, p, candidates[i], ccw);
    const double r = q.drift_ratio();
    const double rb = best_q.drift_ratio();
    const bool tie = std::abs(r - rb) <= kTie;
    const bool better =
        std::isfinite(r) && (!std::isfinite(rb) || r < rb - kTie || (tie && q.torque > best_q.torque + kTie));
    if (better) {
      best = candidates[i];
      best_q = q;
    }
  }
  return best;
}

std::vector<Task> with_couple_axes(std::vector<Task> tasks, const geom::Polygon& shape, const StabilizerParams& p) {
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    Task& t = tasks[k];
    if (t.type != TaskType::Rotate) continue;
    const Vec2 preferred = geom::rotate(t.axis, -t.theta);
    const Vec2 body = best_couple_axis(shape, p, t.rotation_dir > 0, preferred);
    const Vec2 world = geom::rotate(body, t.theta);
    t.axis = world;
    if (k > 0 && tasks[k - 1].type == TaskType::Reposition && tasks[k - 1].rotation_dir != 0) tasks[k - 1].axis = world;
  }
  return tasks;
}

}  // namespace rp::controller
