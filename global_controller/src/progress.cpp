#include "rigorpush/controller/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rp::controller {

using geom::Vec2;

PathProgress::PathProgress(const std::vector<geom::Pose>& plan) {
  for (const geom::Pose& p : plan) {
    const Vec2 v{p.x, p.y};
    if (!points_.empty() && (v - points_.back()).norm() < 1e-9) continue;  // a turn in place adds no length
    along_.push_back(points_.empty() ? 0.0 : along_.back() + (v - points_.back()).norm());
    points_.push_back(v);
  }
}

double PathProgress::update(const Vec2& centre) {
  if (points_.size() < 2 || along_.back() <= 0.0) return fraction_;
  double best = std::numeric_limits<double>::infinity(), at = 0.0;
  std::size_t best_segment = segment_;
  for (std::size_t i = segment_; i + 1 < points_.size(); ++i) {
    const Vec2 a = points_[i], ab = points_[i + 1] - a;
    const double t = std::clamp((centre - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (a + t * ab - centre).norm();
    if (d < best) {
      best = d;
      best_segment = i;
      at = along_[i] + t * ab.norm();
    }
  }
  segment_ = best_segment;
  distance_ = best;
  fraction_ = std::max(fraction_, std::clamp(at / along_.back(), 0.0, 1.0));
  return fraction_;
}

double eta_seconds(const Progress& p) {
  if (p.path_fraction < 0.01 || p.steps_per_second <= 0.0) return -1.0;
  const double steps_left = p.step * (1.0 - p.path_fraction) / p.path_fraction;
  return steps_left / p.steps_per_second;
}

std::string progress_line(const Progress& p) {
  const double eta = eta_seconds(p);
  return fmt::format("step {} · task {}/{} · {:.0f}% of the path · deviation {:.2f}% · {:.0f} steps/s · ETA {}", p.step,
                     p.task, p.tasks, 100.0 * p.path_fraction, 100.0 * p.deviation_px / std::max(p.diameter_px, 1e-9),
                     p.steps_per_second, eta < 0.0 ? std::string("–") : fmt::format("{:.0f} s", std::ceil(eta)));
}

}  // namespace rp::controller
