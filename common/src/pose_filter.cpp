#include "rigorpush/common/pose_filter.hpp"

#include <cmath>

namespace rp {

namespace {
// The prior variance P⁻ of the steady state: P⁻ = P + q², P = (1 - K) P⁻,
// K = P⁻ / (P⁻ + r²), solved for P⁻.
double steady_prior(double q, double r) {
  const double q2 = q * q;
  return 0.5 * (q2 + std::sqrt(q2 * q2 + 4.0 * q2 * r * r));
}
}  // namespace

double steady_gain(double q, double r) {
  if (r <= 0.0) return 1.0;
  const double prior = steady_prior(q, r);
  return prior / (prior + r * r);
}

double steady_error(double q, double r) {
  if (r <= 0.0) return 0.0;
  return std::sqrt((1.0 - steady_gain(q, r)) * steady_prior(q, r));
}

void PredictionResidual::observe(const geom::Pose& truth, const geom::Vec2& velocity, double omega,
                                 double step_seconds) {
  if (last_) {
    const double dx = truth.x - (last_->x + velocity.x() * step_seconds);
    const double dy = truth.y - (last_->y + velocity.y() * step_seconds);
    const double dt = geom::wrap_angle(truth.theta - (last_->theta + omega * step_seconds));
    sum_xy_ += 0.5 * (dx * dx + dy * dy);
    sum_theta_ += dt * dt;
    ++n_;
  }
  last_ = truth;
}

double PredictionResidual::position_rms() const { return n_ ? std::sqrt(sum_xy_ / static_cast<double>(n_)) : 0.0; }
double PredictionResidual::heading_rms() const { return n_ ? std::sqrt(sum_theta_ / static_cast<double>(n_)) : 0.0; }

PoseFilterParams PoseFilterParams::from_scenario(const scenario::Scenario& s) {
  PoseFilterParams p;
  p.position_sd = s.sensing.position_noise;
  p.heading_sd = s.sensing.heading_noise;
  p.position_q = kVelocityTrust * s.robots.max_speed * kStepSeconds;
  p.heading_q = p.position_q / (0.5 * s.object_diameter());
  return p;
}

EstimateError estimate_error(const scenario::Scenario& s) {
  if (!s.sensing.filter) return {s.sensing.position_noise, s.sensing.heading_noise};
  const PoseFilterParams p = PoseFilterParams::from_scenario(s);
  return {steady_error(p.position_q, p.position_sd), steady_error(p.heading_q, p.heading_sd)};
}

std::optional<PoseFilter> camera_filter(const scenario::Scenario& s) {
  if (s.sensing.exact() || !s.sensing.filter) return std::nullopt;
  return PoseFilter(PoseFilterParams::from_scenario(s));
}

PoseFilter::PoseFilter(PoseFilterParams p)
    : p_(p), gain_xy_(steady_gain(p.position_q, p.position_sd)), gain_theta_(steady_gain(p.heading_q, p.heading_sd)) {}

geom::Pose PoseFilter::update(const geom::Pose& seen, const geom::Vec2& velocity, double omega) {
  if (!estimate_) {
    estimate_ = seen;
    return seen;
  }
  // Box2D moves a body by its new velocity times the step (semi-implicit
  // Euler), so this step's velocity predicts this step's pose.
  geom::Pose& e = *estimate_;
  const double px = e.x + velocity.x() * p_.step_seconds, py = e.y + velocity.y() * p_.step_seconds;
  const double pt = e.theta + omega * p_.step_seconds;
  e.x = px + gain_xy_ * (seen.x - px);
  e.y = py + gain_xy_ * (seen.y - py);
  e.theta = pt + gain_theta_ * geom::wrap_angle(seen.theta - pt);
  return e;
}

}  // namespace rp
