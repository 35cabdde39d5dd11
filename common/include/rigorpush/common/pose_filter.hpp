#pragma once
// An estimate of a pose from a noisy overhead camera (issue 17): the
// controller's of M, and each robot's of itself. Each step it predicts the
// pose from the last estimate and the reported velocity, then moves towards
// the camera's measurement by the steady-state Kalman gain of that
// prediction: a random walk whose step-to-step error is `q` observed with
// error `r`. The
// thresholds the path monitor and the stall detector apply then see an
// error a fraction of the camera's (pose_filter_test; docs/controller.md
// "Noise").
//
// Units: px, radians, px/s, rad/s, time-steps of kStepSeconds.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"

#include <cstddef>
#include <optional>

namespace rp {

/// The steady-state gain of a scalar Kalman filter tracking a random walk of
/// step standard deviation `q` measured with standard deviation `r`: 1 when
/// the measurement is exact (r = 0), towards q/r when it is poor.
double steady_gain(double q, double r);
/// The standard deviation of that filter's error, in the units of q and r.
double steady_error(double q, double r);

struct PoseFilterParams {
  double position_sd = 0.0;  ///< px, the camera's error on each coordinate
  double heading_sd = 0.0;   ///< rad, the camera's error on the heading
  /// px and rad per step the velocity prediction may miss (from_scenario).
  double position_q = 0.05;
  double heading_q = 0.0008;
  double step_seconds = kStepSeconds;
  /// The prediction is trusted to this share of the fastest a robot moves
  /// M: a velocity off by 6% of MAX_SPEED, 3 px/s in the thesis's
  /// experiments, is a step error of 0.05 px. Box2D's own prediction misses
  /// by at most 0.001 px a step (summary.json sensing.prediction_rms), so the
  /// margin is for velocities that, on hardware, are estimates too.
  static constexpr double kVelocityTrust = 0.06;
  /// q from MAX_SPEED: along, and round M's enclosing circle for the heading.
  static PoseFilterParams from_scenario(const scenario::Scenario& s);
};

/// What M did against its velocity prediction, measured on the truth: the
/// RMS of truth_k - (truth_{k-1} + v_k dt), px and rad a step. It is the q a
/// run met (PoseFilterParams' defaults come from these figures).
class PredictionResidual {
 public:
  void observe(const geom::Pose& truth, const geom::Vec2& velocity, double omega, double step_seconds);
  double position_rms() const;  ///< px, per coordinate
  double heading_rms() const;   ///< rad
 private:
  std::optional<geom::Pose> last_;
  double sum_xy_ = 0.0, sum_theta_ = 0.0;
  std::size_t n_ = 0;
};

/// The standard deviation of the error of what the controller steers by:
/// 0 for an exact camera, the camera's own without the filter, and the
/// filter's steady state with it. px and rad.
struct EstimateError {
  double position = 0.0;
  double heading = 0.0;
};
EstimateError estimate_error(const scenario::Scenario& s);

/// A threshold tested on a noisy estimate moves this many of its standard
/// deviations past its noise-free value (MonitorParams, StallParams): a
/// true error at the threshold still starts the sub-task, while one a
/// noise-free run would leave alone (exp3 drifts 0.3 px under a 0.5-px
/// epsilon) needs more than 3 deviations of bad luck, not 1.3.
inline constexpr double kNoiseMargin = 2.0;

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterParams p);
  /// The estimate after the camera saw `seen`, M moving at `velocity` (px/s)
  /// and `omega` (rad/s) this step. The first call returns `seen`.
  geom::Pose update(const geom::Pose& seen, const geom::Vec2& velocity, double omega);
  /// The same for a position alone (a robot's of itself), px and px/s.
  geom::Vec2 update(const geom::Vec2& seen, const geom::Vec2& velocity) {
    return update(geom::Pose{seen.x(), seen.y(), 0.0}, velocity, 0.0).position();
  }
  double position_gain() const { return gain_xy_; }
  double heading_gain() const { return gain_theta_; }

 private:
  PoseFilterParams p_;
  double gain_xy_ = 1.0, gain_theta_ = 1.0;
  std::optional<geom::Pose> estimate_;
};

/// The filter a scenario's camera calls for: none when the camera is exact
/// or sensing.filter is false.
std::optional<PoseFilter> camera_filter(const scenario::Scenario& s);

}  // namespace rp
