#include "rigorpush/common/pose_filter.hpp"

#include "rigorpush/common/noise.hpp"
#include "rigorpush/common/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rp {
namespace {

TEST(PoseFilter, AnExactCameraIsTakenAsItIs) {
  EXPECT_EQ(steady_gain(0.05, 0.0), 1.0);
  EXPECT_EQ(steady_error(0.05, 0.0), 0.0);
  PoseFilter f(PoseFilterParams{0.0, 0.0});
  f.update({1.0, 2.0, 0.1}, {60.0, 0.0}, 0.0);
  const geom::Pose e = f.update({3.0, 4.0, 0.2}, {60.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(e.x, 3.0);
  EXPECT_DOUBLE_EQ(e.theta, 0.2);
}

TEST(PoseFilter, TheGainFallsAsTheCameraWorsens) {
  EXPECT_GT(steady_gain(0.05, 0.1), steady_gain(0.05, 0.5));
  EXPECT_GT(steady_gain(0.05, 0.5), steady_gain(0.05, 2.0));
  // Poor camera: K -> q / r and the error -> sqrt(q r).
  EXPECT_NEAR(steady_gain(0.001, 1.0), 0.001, 1e-4);
  EXPECT_NEAR(steady_error(0.001, 1.0), std::sqrt(0.001), 1e-4);
}

// M moves at a steady velocity and turns; the camera errs by 0.5 px and
// 0.25°; the estimate's error must be what the steady state says, unbiased.
TEST(PoseFilter, ItsErrorIsTheSteadyStatesAndUnbiased) {
  const PoseFilterParams p{0.5, geom::deg_to_rad(0.25)};
  const noise::Camera cam{9, p.position_sd, p.heading_sd};
  PoseFilter f(p);
  const geom::Vec2 v(30.0, -12.0);
  const double omega = 0.4;
  double sum = 0.0, sum2 = 0.0, sum2_theta = 0.0;
  int n = 0;
  for (std::uint32_t k = 0; k < 20000; ++k) {
    const double t = k * p.step_seconds;
    const geom::Pose truth{100.0 + v.x() * t, 50.0 + v.y() * t, geom::wrap_angle(0.3 + omega * t)};
    const geom::Pose e = f.update(cam.object(k, truth), v, omega);
    if (k < 200) continue;  // the start-up transient
    sum += e.x - truth.x;
    sum2 += (e.x - truth.x) * (e.x - truth.x);
    const double dth = geom::wrap_angle(e.theta - truth.theta);  // across the ±π seam too
    sum2_theta += dth * dth;
    ++n;
  }
  const double sd = std::sqrt(sum2 / n), sd_theta = std::sqrt(sum2_theta / n);
  // A constant velocity is predicted exactly: only the camera's error is
  // left, by sqrt(K / (2 - K)) of it.
  const double k_xy = f.position_gain(), k_th = f.heading_gain();
  EXPECT_NEAR(sd, 0.5 * std::sqrt(k_xy / (2.0 - k_xy)), 0.01);
  EXPECT_NEAR(sd_theta, p.heading_sd * std::sqrt(k_th / (2.0 - k_th)), 2e-4);
  EXPECT_LT(sd, 0.5 / 3.0);  // a third of the camera's error or less
  EXPECT_NEAR(sum / n, 0.0, 0.01);
}

// A step in the velocity the prediction does not know of (a push begins
// while the reported velocity lags): the estimate catches up within a few
// time constants, 1/K steps.
TEST(PoseFilter, ItCatchesUpWithAnUnpredictedMove) {
  const PoseFilterParams p{0.5, 0.0};
  PoseFilter f(p);
  f.update({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.0);
  geom::Pose e{};
  const int tau = static_cast<int>(std::ceil(1.0 / f.position_gain()));
  for (int k = 0; k < 5 * tau; ++k) e = f.update({2.0, 0.0, 0.0}, {0.0, 0.0}, 0.0);  // M was put 2 px on
  EXPECT_NEAR(e.x, 2.0, 2.0 * std::exp(-5.0) * 1.5);
}

TEST(PoseFilter, ItsTrustScalesWithTheScenario) {
  scenario::Scenario s;
  s.robots.max_speed = 50.0;
  s.object.vertices = {{-60.0, 0.0}, {60.0, 0.0}, {0.0, 10.0}};
  s.sensing.position_noise = 0.5;
  const PoseFilterParams p = PoseFilterParams::from_scenario(s);
  EXPECT_NEAR(p.position_q, 0.06 * 50.0 / 60.0, 1e-12);  // 0.05 px a step
  EXPECT_NEAR(p.heading_q, p.position_q / 60.0, 1e-12);   // round the 120-px circle
  s.robots.max_speed = 100.0;
  EXPECT_NEAR(PoseFilterParams::from_scenario(s).position_q, 2.0 * p.position_q, 1e-12);
}

TEST(PredictionResidual, IsWhatTheVelocityDidNotPredict) {
  PredictionResidual r;
  r.observe({0.0, 0.0, 0.0}, {60.0, 0.0}, 0.0, 1.0 / 60.0);
  r.observe({1.0, 0.0, 0.0}, {60.0, 0.0}, 0.0, 1.0 / 60.0);  // exactly v dt
  EXPECT_DOUBLE_EQ(r.position_rms(), 0.0);
  r.observe({2.2, 0.0, 0.01}, {60.0, 0.0}, 0.0, 1.0 / 60.0);  // 0.2 px and 0.01 rad beyond it
  EXPECT_NEAR(r.position_rms(), std::sqrt(0.5 * 0.04 / 2.0), 1e-12);
  EXPECT_NEAR(r.heading_rms(), std::sqrt(0.0001 / 2.0), 1e-12);
}

}  // namespace
}  // namespace rp
