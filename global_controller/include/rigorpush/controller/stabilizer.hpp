#pragma once
// The stabilizer tool of thesis §4.2 (Figures 18-21): rays from C along the
// main axis L1 (forward), L2 (back), L3 (left), L4 (right) meet M's edges;
// the target-balance points on those edges, their rest points, the
// orientation points and the rotation points at ±γ.
//
// The axis is fixed in M's body for the duration of a task, so the points
// ride on the same edges while M drifts or turns. Units: px, radians.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"

#include <array>
#include <optional>
#include <utility>

namespace rp::controller {

struct StabilizerParams {
  double robot_diameter = 10.0;  ///< px: the Figure 19 vertex margin and the contact inset
  double rest_distance = 25.0;   ///< px beyond a balance point (thesis: 2.5 diameters)
  double gamma = 0.349066;       ///< rad, rotation rays at ±γ from L3/L4 (thesis: 20°)

  /// robots.diameter, the scenario's rest distance, controller.rotation_gamma.
  static StabilizerParams from_scenario(const scenario::Scenario& s);
};

class Stabilizer {
 public:
  /// `shape` is M relative to C (convex, CCW).
  Stabilizer(geom::Polygon shape, StabilizerParams params);

  /// Recomputes every point for M at `pose` with the main axis `axis_body`
  /// (unit vector in M's body frame). Keeps the edge each ray chose last
  /// time while the ray still meets that edge within a robot diameter, so
  /// the points do not flip-flop between two edges (Figure 19). With
  /// `vertex_couples` (a rotation's frame) the rotation points may form a
  /// vertex couple; a push's reorientation keeps the edges' couple.
  void update(const geom::Pose& pose, const geom::Vec2& axis_body, bool vertex_couples = false);
  /// Forgets the remembered edges (a new task, a new frame).
  void reset_memory();

  /// World position of a point, px.
  const geom::Vec2& point(PointType t) const { return world_[static_cast<std::size_t>(t)]; }
  /// Same in M's body frame.
  const geom::Vec2& body_point(PointType t) const { return body_[static_cast<std::size_t>(t)]; }
  /// A point of M's body frame in the world at the last update, px.
  geom::Vec2 body_to_world(const geom::Vec2& b) const { return geom::rotate(b, pose_.theta) + pose_.position(); }
  /// Outward unit normal (world) at the point: of the edge it lies on, or
  /// for a couple's vertex point the reverse of the direction it is pushed.
  geom::Vec2 world_normal(PointType t) const;
  /// True while the rotation points form a vertex couple: one side on its
  /// edge, the other at the vertex of M opposite that edge, pushed along the
  /// edge's outward normal, so the two pushes cancel (see couple_at_vertex).
  bool vertex_couple() const { return vertex_couple_; }
  /// True for the vertex point of a vertex couple.
  bool at_vertex(PointType t) const { return at_vertex_[static_cast<std::size_t>(t)]; }
  /// Edge index (edge i joins vertex i and i+1) the point lies on.
  std::size_t edge_of(PointType t) const { return edge_[static_cast<std::size_t>(t)]; }
  /// Angle of L1 in the world, rad.
  double axis_angle() const { return axis_angle_; }
  /// The γ actually used after shrinking it to keep rotation points on the
  /// balance points' edges (Figure 21b).
  double gamma_used() const { return gamma_used_; }
  const geom::Polygon& shape() const { return shape_; }

 private:
  using Rays = std::array<geom::Vec2, 4>;    ///< L1..L4 in M's body frame
  using Edges = std::array<std::size_t, 4>;  ///< the edge each ray meets
  std::size_t choose_edge(int ray, const geom::Vec2& dir);
  /// γ halved until every rotation ray stays on its balance point's edge.
  double shrink_gamma(const Rays& dirs, const Edges& edges) const;
  /// The rotation point of `side` (2: left, 3: right) turning M
  /// counter-clockwise when `sign` > 0, and its edge.
  std::pair<geom::Vec2, std::size_t> rotation_point(int side, double sign, const Rays& dirs, const Edges& edges,
                                                    double g) const;
  /// Moves the rotation points onto a vertex couple where the two balance
  /// edges' normals are not opposite.
  void couple_at_vertex(const Rays& dirs, const Edges& edges);
  geom::Vec2 body_normal(std::size_t edge) const;
  geom::Vec2 balance_on_edge(std::size_t edge) const;
  geom::Vec2 rest_for(const geom::Vec2& balance) const;
  geom::Vec2 inset_vertex(std::size_t edge, bool end) const;

  geom::Polygon shape_;
  StabilizerParams params_;
  std::array<std::optional<std::size_t>, 4> memory_{};
  std::array<geom::Vec2, static_cast<std::size_t>(PointType::Count)> body_{};
  std::array<geom::Vec2, static_cast<std::size_t>(PointType::Count)> world_{};
  std::array<std::size_t, static_cast<std::size_t>(PointType::Count)> edge_{};
  std::array<geom::Vec2, static_cast<std::size_t>(PointType::Count)> normal_{};  ///< outward, body frame
  std::array<bool, static_cast<std::size_t>(PointType::Count)> at_vertex_{};
  bool vertex_couple_ = false;
  double axis_angle_ = 0.0;
  geom::Pose pose_{};  ///< M's pose at the last update
  double gamma_used_ = 0.0;
};

}  // namespace rp::controller
