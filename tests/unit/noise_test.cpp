#include "rigorpush/common/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rp::noise {
namespace {

struct Moments {
  double mean = 0.0, sd = 0.0;
};

Moments moments(const std::vector<double>& v) {
  Moments m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(v.size() - 1));
  return m;
}

std::vector<double> draws(std::uint64_t seed, Channel c, std::uint32_t id, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(gauss(seed, c, static_cast<std::uint32_t>(k), id));
  return v;
}

TEST(Noise, ADrawIsAFunctionOfItsCounters) {
  EXPECT_EQ(gauss(7, Channel::RobotX, 120, 3), gauss(7, Channel::RobotX, 120, 3));
  EXPECT_NE(gauss(7, Channel::RobotX, 120, 3), gauss(8, Channel::RobotX, 120, 3));
  EXPECT_NE(gauss(7, Channel::RobotX, 120, 3), gauss(7, Channel::RobotY, 120, 3));
  EXPECT_NE(gauss(7, Channel::RobotX, 120, 3), gauss(7, Channel::RobotX, 121, 3));
  EXPECT_NE(gauss(7, Channel::RobotX, 120, 3), gauss(7, Channel::RobotX, 120, 4));
}

TEST(Noise, DrawsAreStandardNormal) {
  // 1e5 draws: the standard error of the mean is 0.003 and of the sd 0.002;
  // the bounds are many of those, and the draws are fixed by the seed.
  const auto v = draws(1, Channel::ObjectX, 0, 100000);
  const Moments m = moments(v);
  EXPECT_NEAR(m.mean, 0.0, 0.02);
  EXPECT_NEAR(m.sd, 1.0, 0.02);
  int beyond_2sd = 0;
  for (double x : v) beyond_2sd += std::abs(x) > 2.0;
  EXPECT_NEAR(beyond_2sd / 1e5, 0.0455, 0.005);  // a normal's two tails
}

TEST(Noise, StreamsAreUncorrelated) {
  const int n = 100000;
  const auto x = draws(3, Channel::RobotX, 5, n), y = draws(3, Channel::RobotY, 5, n);
  const auto other_robot = draws(3, Channel::RobotX, 6, n), other_seed = draws(4, Channel::RobotX, 5, n);
  auto corr = [&](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += a[k] * b[k];
    return s / n;
  };
  EXPECT_LT(std::abs(corr(x, y)), 0.02);
  EXPECT_LT(std::abs(corr(x, other_robot)), 0.02);
  EXPECT_LT(std::abs(corr(x, other_seed)), 0.02);
  std::vector<double> next(x.begin() + 1, x.end());
  next.push_back(x.front());
  EXPECT_LT(std::abs(corr(x, next)), 0.02);  // step k against step k + 1
}

TEST(Noise, AnExactCameraSeesTheTruth) {
  const Camera exact{42, 0.0, 0.0};
  const geom::Pose p{100.25, 200.5, 0.75};
  const geom::Pose seen = exact.object(9, p);
  EXPECT_EQ(seen.x, p.x);
  EXPECT_EQ(seen.y, p.y);
  EXPECT_EQ(seen.theta, p.theta);
  EXPECT_EQ(exact.robot(9, 2, {3.5, 4.5}), geom::Vec2(3.5, 4.5));
  EXPECT_EQ(carried_out(42, 0.0, 9, 2, {1.5, -2.0}), geom::Vec2(1.5, -2.0));
}

TEST(Noise, TheCameraErrsByItsStandardDeviation) {
  const Camera cam{5, 0.5, 0.01};
  std::vector<double> dx, dth, rx;
  for (std::uint32_t k = 0; k < 50000; ++k) {
    const geom::Pose s = cam.object(k, {10.0, 20.0, 1.0});
    dx.push_back(s.x - 10.0);
    dth.push_back(s.theta - 1.0);
    rx.push_back(cam.robot(k, 7, {30.0, 40.0}).x() - 30.0);
  }
  EXPECT_NEAR(moments(dx).sd, 0.5, 0.01);
  EXPECT_NEAR(moments(dth).sd, 0.01, 0.0002);
  EXPECT_NEAR(moments(rx).sd, 0.5, 0.01);
  // The same camera, asked twice about one robot at one step, says one thing:
  // the physics server and the controller agree on what robot 7 is seen at.
  EXPECT_EQ(cam.robot(17, 7, {30.0, 40.0}), cam.robot(17, 7, {30.0, 40.0}));
}

TEST(Noise, AForceIsCarriedOutWithinItsRelativeError) {
  const geom::Vec2 f(6.0, 8.0);  // 10 N
  std::vector<double> along, across;
  for (std::uint32_t k = 0; k < 50000; ++k) {
    const geom::Vec2 a = carried_out(11, 0.05, k, 3, f);
    along.push_back(a.dot(f.normalized()) / 10.0 - 1.0);
    across.push_back(geom::cross(f.normalized(), a) / 10.0);
  }
  EXPECT_NEAR(moments(along).mean, 0.0, 0.002);
  EXPECT_NEAR(moments(along).sd, 0.05, 0.002);
  EXPECT_NEAR(moments(across).sd, 0.05, 0.002);
  EXPECT_EQ(carried_out(11, 0.05, 9, 3, {0.0, 0.0}), geom::Vec2(0.0, 0.0));  // no command, no force
}

}  // namespace
}  // namespace rp::noise
