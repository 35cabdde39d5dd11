#pragma once
// Planar geometry on Eigen for rigorpush: convex polygons, poses, the
// collision tests the planner and controller share.
//
// Units: lengths are scenario units (the thesis's pixels, typically 1-1000),
// angles are radians, counter-clockwise positive. Polygons are vertex lists,
// counter-clockwise unless a function says otherwise.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace rp::geom {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

/// Tolerance for "on the line" decisions, in scenario units. Coordinates are
/// at most a few thousand, so 1e-9 is far below anything meaningful.
inline constexpr double kEps = 1e-9;
inline constexpr double kPi = 3.14159265358979323846;

/// A placement of a body: position of its reference point C and heading.
struct Pose {
  double x = 0.0;      ///< scenario units
  double y = 0.0;      ///< scenario units
  double theta = 0.0;  ///< radians, CCW
  Vec2 position() const { return {x, y}; }
};

struct Circle {
  Vec2 center{0.0, 0.0};
  double radius = 0.0;
};

struct Aabb {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
};

/// z component of the 3-D cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// Orientation of c relative to the directed line a->b: >0 left, <0 right.
inline double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }
/// Rotates v by angle (radians, CCW) about the origin.
Vec2 rotate(const Vec2& v, double angle);
/// Normalizes an angle to (-pi, pi].
double wrap_angle(double angle);
double deg_to_rad(double deg);
double rad_to_deg(double rad);

/// Rotates every vertex about the origin by angle (radians), then translates.
Polygon transform(const Polygon& poly, const Pose& pose);
Polygon translate(const Polygon& poly, const Vec2& offset);

/// Signed area: positive for counter-clockwise polygons. Units²
double signed_area(const Polygon& poly);
/// Area centroid of a simple polygon (vertex mean for degenerate polygons).
Vec2 centroid(const Polygon& poly);
Aabb bounding_box(const Polygon& poly);

/// Smallest circle enclosing every point (Welzl, deterministic order).
/// Empty input gives radius 0 at the origin.
Circle smallest_enclosing_circle(const std::vector<Vec2>& points);

/// Convex hull, counter-clockwise, collinear points dropped, starting from the
/// lowest (then leftmost) point. Fewer than 3 distinct non-collinear points
/// give the distinct extreme points (0, 1 or 2 of them).
Polygon convex_hull(std::vector<Vec2> points);
/// Convex hull of two polygons together: what a convex polygon sweeps moving
/// straight from `a` to `b` (the same polygon translated).
Polygon convex_hull(const Polygon& a, const Polygon& b);

/// True if the polygon has >= 3 vertices, is simple and turns only left
/// (collinear vertices allowed). Clockwise polygons are not convex here.
bool is_convex_ccw(const Polygon& poly);
/// True if no two non-adjacent edges touch and no adjacent edges overlap.
bool is_simple(const Polygon& poly);

/// Minkowski sum of two convex CCW polygons (edge merge, thesis Alg. 3.3 with
/// its loop condition corrected). Result is CCW, collinear vertices removed.
Polygon minkowski_sum(const Polygon& a, const Polygon& b);

/// Point inside or on the boundary of a convex CCW polygon.
bool point_in_convex(const Vec2& p, const Polygon& poly, double eps = kEps);
/// Point strictly inside a convex CCW polygon, by more than eps.
bool point_strictly_in_convex(const Vec2& p, const Polygon& poly, double eps = kEps);
/// Point inside a simple polygon of any shape (crossing number).
bool point_in_polygon(const Vec2& p, const Polygon& poly);

/// Separating-axis test for two convex polygons. True when their interiors
/// overlap by more than eps along every axis; touching polygons do not overlap.
bool convex_overlap(const Polygon& a, const Polygon& b, double eps = kEps);
/// Penetration depth along the best separating axis (negative: gap).
double convex_penetration(const Polygon& a, const Polygon& b);

/// Parameter interval [t0, t1] of segment p + t(q - p), t in [0,1], lying in
/// the convex polygon (Cyrus-Beck), or nothing if the segment misses it.
std::optional<std::pair<double, double>> clip_segment(const Vec2& p, const Vec2& q, const Polygon& poly);
/// True if the segment passes through the polygon's interior for a length
/// greater than eps (grazing a vertex or running along an edge does not count).
bool segment_crosses_interior(const Vec2& p, const Vec2& q, const Polygon& poly, double eps = 1e-7);
/// True if the segment touches the closed polygon at all.
bool segment_intersects_convex(const Vec2& p, const Vec2& q, const Polygon& poly);
/// True if two closed segments share a point.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b);
/// Distance from p to the polygon's boundary (0 on the boundary).
double distance_point_boundary(const Vec2& p, const Polygon& poly);
/// Distance from p to a convex polygon, 0 inside or on it.
double distance_point_convex(const Vec2& p, const Polygon& poly);
/// Distance from a segment to a convex polygon, 0 if they touch or overlap.
double distance_segment_convex(const Vec2& p, const Vec2& q, const Polygon& poly);
/// Distance between two convex polygons, 0 if they touch or overlap.
double distance_convex(const Polygon& a, const Polygon& b);
/// Closest point on the polygon's boundary to p.
Vec2 closest_boundary_point(const Vec2& p, const Polygon& poly);

/// First hit of the ray origin + t*dir (t >= 0) with the polygon's boundary,
/// leaving from an interior origin. Returns the hit point and edge index
/// (edge i runs from vertex i to vertex i+1).
struct RayHit {
  Vec2 point;
  std::size_t edge = 0;
  double t = 0.0;
};
std::optional<RayHit> ray_exit(const Vec2& origin, const Vec2& dir, const Polygon& poly);
/// The edge the stabilizer gives the ray from the polygon's centre (the
/// origin) along dir, thesis Figure 19: the edge the ray leaves through, or
/// the next one when it leaves within `margin` px of the edge's end (at most
/// a quarter of the edge, or a short edge would be swallowed whole). The hit
/// point stays where the ray left.
std::optional<RayHit> figure19_hit(const Vec2& dir, const Polygon& poly, double margin);

/// Offsets a convex CCW polygon outward by distance d (edges moved out, miter
/// corners). d >= 0.
Polygon offset_convex(const Polygon& poly, double d);
/// Same with round corners: every point of the result is at least d from
/// the polygon (a mitred corner would leave a chord cutting it closer). Each
/// corner's arc is split into pieces of at most max_step rad; the points lie
/// on the circumscribing arcs so the polygon contains the true offset.
Polygon offset_convex_round(const Polygon& poly, double d, double max_step = 0.35);

/// Axis-aligned square of half-size h centred at the origin, CCW.
Polygon square(double half_size);
/// Distance from `centre` to the farthest vertex of `poly` (px): the radius of
/// the disk the polygon sweeps turning about `centre`.
double sweep_radius(const Polygon& poly, const Vec2& centre = Vec2{0, 0});
/// Mean distance of the polygon's area from its centroid (px): the lever arm
/// of a friction force spread uniformly under it.
double mean_radius(const Polygon& poly);
/// Squared radius of gyration of the uniform lamina about its centroid (px²):
/// its moment of inertia is mass × this.
double gyration_sq(const Polygon& poly);
/// Regular n-gon circumscribing a circle of radius r (so it contains the disk).
Polygon disk_polygon(double radius, int sides);

}  // namespace rp::geom
