// The progress line's figures: M's share of its path, monotone, and the ETA.
#include "rigorpush/controller/progress.hpp"

#include <gtest/gtest.h>

using namespace rp::controller;
using rp::geom::Pose;
using rp::geom::Vec2;

TEST(PathProgress, IsTheArcLengthToTheNearestPointOfThePath) {
  // An L: 100 px east, a turn in place, 100 px north.
  PathProgress p({{0, 0, 0}, {100, 0, 0}, {100, 0, 1.57}, {100, 100, 1.57}});
  EXPECT_DOUBLE_EQ(p.update({0, 5}), 0.0);
  EXPECT_DOUBLE_EQ(p.update({50, -3}), 0.25);
  EXPECT_DOUBLE_EQ(p.update({104, 50}), 0.75);
  EXPECT_DOUBLE_EQ(p.update({100, 120}), 1.0);
}

TEST(PathProgress, NeverGoesBackWhereThePathPassesNearItself) {
  // Out east and back west just beside the way out.
  PathProgress p({{0, 0, 0}, {100, 0, 0}, {100, 10, 0}, {0, 10, 0}});
  EXPECT_NEAR(p.update({90, 9}), (110.0 + 10.0) / 210.0, 1e-9);
  EXPECT_NEAR(p.update({50, 4}), (110.0 + 50.0) / 210.0, 1e-9)
      << "nearer the way out, but M is on the way back";
  EXPECT_NEAR(p.update({50, 4}), p.fraction(), 1e-12);
  EXPECT_GE(p.update({95, 2}), (110.0 + 50.0) / 210.0) << "never less than before";
}

TEST(PathProgress, APlanWithoutLengthStaysAtZero) {
  PathProgress p({{10, 10, 0}, {10, 10, 1.0}});
  EXPECT_DOUBLE_EQ(p.update({10, 10}), 0.0);
}

TEST(Progress, EtaIsTheStepsLeftAtThePresentRate) {
  Progress p;
  p.step = 1000;
  p.path_fraction = 0.25;
  p.steps_per_second = 500;
  EXPECT_DOUBLE_EQ(eta_seconds(p), 6.0);  // 3000 steps left at 500 a second
  p.path_fraction = 0.005;
  EXPECT_LT(eta_seconds(p), 0.0) << "too little done to say";
}

TEST(Progress, TheLineNamesEveryFigure) {
  Progress p;
  p.step = 1234;
  p.task = 3;
  p.tasks = 7;
  p.path_fraction = 0.41;
  p.deviation_px = 0.6;
  p.diameter_px = 120;
  p.steps_per_second = 812;
  EXPECT_EQ(progress_line(p), "step 1234 · task 3/7 · 41% of the path · deviation 0.50% · 812 steps/s · ETA 3 s");
  p.path_fraction = 0.0;
  const std::string line = progress_line(p);
  EXPECT_EQ(line.substr(line.rfind("ETA")), "ETA –") << line;
}
