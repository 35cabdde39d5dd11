#include "rigorpush/common/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rp::geom;

namespace {
Polygon rect(double w, double h) { return {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}}; }
}  // namespace

TEST(Geometry, AreaAndCentroidOfRectangle) {
  const Polygon r = translate(rect(100, 66), {10, 20});
  EXPECT_NEAR(signed_area(r), 6600.0, 1e-9);
  EXPECT_NEAR(centroid(r).x(), 10.0, 1e-9);
  EXPECT_NEAR(centroid(r).y(), 20.0, 1e-9);
}

TEST(Geometry, ClockwiseAreaIsNegative) {
  Polygon r = rect(2, 2);
  std::reverse(r.begin(), r.end());
  EXPECT_NEAR(signed_area(r), -4.0, 1e-12);
}

TEST(Geometry, CentroidOfDegeneratePolygonIsVertexMean) {
  const Polygon line{{0, 0}, {2, 0}, {4, 0}};
  EXPECT_NEAR(centroid(line).x(), 2.0, 1e-12);
  EXPECT_NEAR(centroid({}).x(), 0.0, 1e-12);
}

TEST(Geometry, TransformRotatesAboutOriginThenTranslates) {
  const Polygon p = transform({{1, 0}}, Pose{5, 5, kPi / 2});
  EXPECT_NEAR(p[0].x(), 5.0, 1e-12);
  EXPECT_NEAR(p[0].y(), 6.0, 1e-12);
}

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.25), 0.25, 1e-15);
}

TEST(Geometry, SmallestEnclosingCircleOfRectangleIsHalfDiagonal) {
  const Circle c = smallest_enclosing_circle(rect(100, 66));
  EXPECT_NEAR(c.radius, std::hypot(50.0, 33.0), 1e-9);
  EXPECT_NEAR(c.center.norm(), 0.0, 1e-9);
}

TEST(Geometry, SmallestEnclosingCircleObtuseTriangleUsesLongestSide) {
  const Circle c = smallest_enclosing_circle({{0, 0}, {10, 0}, {5, 1}});
  EXPECT_NEAR(c.radius, 5.0, 1e-9);
  EXPECT_NEAR(c.center.x(), 5.0, 1e-9);
}

TEST(Geometry, SmallestEnclosingCircleDegenerateInputs) {
  EXPECT_EQ(smallest_enclosing_circle({}).radius, 0.0);
  EXPECT_EQ(smallest_enclosing_circle({{3, 4}}).radius, 0.0);
  EXPECT_NEAR(smallest_enclosing_circle({{0, 0}, {1, 0}, {2, 0}, {3, 0}}).radius, 1.5, 1e-9);
}

TEST(Geometry, SmallestEnclosingCircleContainsRandomPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 40; ++i) pts.emplace_back(u(rng), u(rng));
    const Circle c = smallest_enclosing_circle(pts);
    int on_boundary = 0;
    for (const Vec2& p : pts) {
      EXPECT_LE((p - c.center).norm(), c.radius + 1e-7);
      if (std::abs((p - c.center).norm() - c.radius) < 1e-6) ++on_boundary;
    }
    EXPECT_GE(on_boundary, 2);  // a minimal circle touches at least two points
  }
}

TEST(Geometry, ConvexHullDropsInteriorAndCollinearPoints) {
  const Polygon h = convex_hull({{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 2}, {1, 1}, {0, 2}});
  ASSERT_EQ(h.size(), 4u);
  EXPECT_GT(signed_area(h), 0.0);
  EXPECT_EQ(h[0], Vec2(0, 0));  // lowest, then leftmost
}

TEST(Geometry, ConvexHullDegenerate) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_EQ(convex_hull({{0, 0}, {1, 1}, {2, 2}}).size(), 2u);
}

TEST(Geometry, ConvexityAndSimplicity) {
  EXPECT_TRUE(is_convex_ccw(rect(2, 2)));
  Polygon cw = rect(2, 2);
  std::reverse(cw.begin(), cw.end());
  EXPECT_FALSE(is_convex_ccw(cw));
  const Polygon dart{{0, 0}, {4, 0}, {2, 1}, {4, 4}, {0, 4}};
  EXPECT_TRUE(is_simple(dart));
  EXPECT_FALSE(is_convex_ccw(dart));
  const Polygon bowtie{{0, 0}, {4, 4}, {4, 0}, {0, 4}};
  EXPECT_FALSE(is_simple(bowtie));
  EXPECT_FALSE(is_convex_ccw({{0, 0}, {1, 0}}));
  EXPECT_FALSE(is_simple({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));             // repeated vertex
  EXPECT_TRUE(is_convex_ccw({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}));  // collinear vertex allowed
}

TEST(Geometry, MinkowskiSumOfSquaresAddsSides) {
  const Polygon s = minkowski_sum(rect(100, 66), square(30));
  ASSERT_EQ(s.size(), 4u);
  const Aabb b = bounding_box(s);
  EXPECT_NEAR(b.max.x(), 80, 1e-9);
  EXPECT_NEAR(b.max.y(), 63, 1e-9);
  EXPECT_NEAR(signed_area(s), 160.0 * 126.0, 1e-6);
}

TEST(Geometry, MinkowskiSumTriangleAndSquareHasAllEdges) {
  const Polygon tri{{0, 0}, {4, 0}, {0, 3}};
  const Polygon s = minkowski_sum(tri, square(1));
  // Area of A ⊕ B for convex A, B: |A| + |B| + mixed term (perimeter of A x 1 for a unit half-square).
  EXPECT_NEAR(signed_area(s), 6.0 + 4.0 + 2.0 * (4.0 + 3.0), 1e-9);
  EXPECT_TRUE(is_convex_ccw(s));
  for (const Vec2& v : tri) {
    for (const Vec2& w : square(1)) EXPECT_TRUE(point_in_convex(v + w, s, 1e-9));
  }
}

TEST(Geometry, MinkowskiWithEmptyIsIdentity) { EXPECT_EQ(minkowski_sum({}, square(1)).size(), 4u); }

TEST(Geometry, MinkowskiWithASideLessPolygonIsTheOther) {
  // Regression (fuzz_samples, a plan request's buffer of 1e-320): the tiny
  // square dropped to no vertex, and the sum divided by its size.
  const Polygon sum = minkowski_sum(square(50), square(1e-320));
  EXPECT_EQ(sum.size(), 4u);
  EXPECT_EQ(minkowski_sum(square(1e-320), square(50)).size(), 4u);
  EXPECT_FALSE(minkowski_sum(square(1e-320), square(1e-320)).empty());
}

TEST(Geometry, SatOverlapSeparatedTouchingOverlapping) {
  const Polygon a = rect(2, 2);
  EXPECT_TRUE(convex_overlap(a, translate(a, {1, 1})));
  EXPECT_FALSE(convex_overlap(a, translate(a, {2, 0})));  // touching edge
  EXPECT_FALSE(convex_overlap(a, translate(a, {3, 0})));
  // Separated only along a diagonal axis: needs the second polygon's normals.
  const Polygon diamond{{0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  EXPECT_FALSE(convex_overlap(a, translate(diamond, {2.2, 2.2})));
  EXPECT_TRUE(convex_overlap(a, translate(diamond, {1.5, 1.0})));
  EXPECT_NEAR(convex_penetration(a, translate(a, {3, 0})), -1.0, 1e-12);
}

TEST(Geometry, PointInPolygon) {
  const Polygon a = rect(2, 2);
  EXPECT_TRUE(point_in_convex({0, 0}, a));
  EXPECT_TRUE(point_in_convex({1, 0}, a));  // boundary
  EXPECT_FALSE(point_strictly_in_convex({1, 0}, a));
  EXPECT_FALSE(point_in_convex({1.01, 0}, a));
  const Polygon dart{{0, 0}, {4, 0}, {2, 1}, {4, 4}, {0, 4}};
  EXPECT_TRUE(point_in_polygon({1, 1}, dart));
  EXPECT_FALSE(point_in_polygon({3, 1}, dart));  // in the notch
}

TEST(Geometry, SegmentPolygonTests) {
  const Polygon a = rect(2, 2);
  EXPECT_TRUE(segment_crosses_interior({-2, 0}, {2, 0}, a));
  EXPECT_FALSE(segment_crosses_interior({-2, 1}, {2, 1}, a));  // along an edge
  EXPECT_FALSE(segment_crosses_interior({0, 2}, {2, 0}, a));   // grazes the corner (1,1)
  EXPECT_TRUE(segment_intersects_convex({0, 2}, {2, 0}, a));
  EXPECT_FALSE(segment_intersects_convex({0, 3}, {3, 0}, a));
  EXPECT_TRUE(segment_intersects_convex({0, 0}, {0.1, 0.1}, a));  // fully inside
  const auto clip = clip_segment({-2, 0}, {2, 0}, a);
  ASSERT_TRUE(clip);
  EXPECT_NEAR(clip->first, 0.25, 1e-12);
  EXPECT_NEAR(clip->second, 0.75, 1e-12);
  EXPECT_NEAR(distance_segment_convex({-3, 2}, {3, 2}, a), 1.0, 1e-12);
}

TEST(Geometry, SegmentsIntersectCollinearOverlapAndEndpoints) {
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {2, 2}, {3, 0}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
}

TEST(Geometry, Distances) {
  const Polygon a = rect(2, 2);
  EXPECT_NEAR(distance_point_segment({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distance_point_segment({3, 0}, {-1, 0}, {1, 0}), 2.0, 1e-12);
  EXPECT_NEAR(distance_point_boundary({0, 0}, a), 1.0, 1e-12);
  EXPECT_EQ(distance_point_convex({0, 0}, a), 0.0);  // inside: 0, not the way to the boundary
  EXPECT_EQ(distance_point_convex({1, 0.5}, a), 0.0);
  EXPECT_NEAR(distance_point_convex({4, 0}, a), 3.0, 1e-12);
  EXPECT_NEAR(distance_convex(a, translate(a, {5, 0})), 3.0, 1e-12);
  EXPECT_EQ(distance_convex(a, translate(a, {1, 0})), 0.0);
  const Vec2 c = closest_boundary_point({5, 0.5}, a);
  EXPECT_NEAR(c.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.5, 1e-12);
}

TEST(Geometry, RayExitFindsEdgeAndPoint) {
  const Polygon a = rect(4, 2);
  const auto hit = ray_exit({0, 0}, {-1, 0}, a);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x(), -2.0, 1e-12);
  EXPECT_EQ(hit->edge, 3u);  // edge from (-2,1) to (-2,-1)
  const auto diag = ray_exit({0, 0}, {1, 1}, a);
  ASSERT_TRUE(diag);
  EXPECT_NEAR(diag->point.y(), 1.0, 1e-12);
  EXPECT_FALSE(ray_exit({0, 0}, {0, 0}, a));
}

TEST(Geometry, OffsetConvexMovesEdgesOut) {
  const Polygon o = offset_convex(rect(2, 2), 1.0);
  const Aabb b = bounding_box(o);
  EXPECT_NEAR(b.max.x(), 2.0, 1e-12);
  EXPECT_NEAR(b.min.y(), -2.0, 1e-12);
  EXPECT_EQ(offset_convex(rect(2, 2), 0.0).size(), 4u);
}

TEST(Geometry, DiskPolygonContainsDisk) {
  const Polygon d = disk_polygon(5.0, 8);
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * kPi * i / 64;
    EXPECT_TRUE(point_in_convex({5 * std::cos(a), 5 * std::sin(a)}, d, 1e-9));
  }
}

TEST(Geometry, MeanRadiusOfSquareMatchesClosedForm) {
  // Mean distance from the centre over a square of side 2: (√2 + asinh(1)) / 3.
  const double expected = (std::sqrt(2.0) + std::asinh(1.0)) / 3.0;
  EXPECT_NEAR(mean_radius(square(1.0)), expected, 2e-3);
}

TEST(Geometry, GyrationOfRectangleAndDiskMatchClosedForms) {
  // A w x h rectangle: (w² + h²) / 12, wherever it lies; a disk: r² / 2.
  const Polygon rect{{10, 20}, {16, 20}, {16, 22}, {10, 22}};
  EXPECT_NEAR(gyration_sq(rect), (36.0 + 4.0) / 12.0, 1e-9);
  EXPECT_NEAR(gyration_sq(disk_polygon(3.0, 256)), 4.5, 1e-2);
  Polygon cw(rect.rbegin(), rect.rend());
  EXPECT_NEAR(gyration_sq(cw), (36.0 + 4.0) / 12.0, 1e-9);
}
