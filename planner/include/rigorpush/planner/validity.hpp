#pragma once
// What the planners know of the world: whether a placement of the moving
// shape (M') is allowed, and whether a pure translation or a pure in-place
// rotation between two placements is. Planners see the world only through
// ValidityChecker (the OMPL model); the geometry behind it is swappable.
//
// Units: px and radians.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/push_rule.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace rp::planner {

/// Vertex (i, j) of a grid layer sits at (i·spacing, j·spacing), 0 <= i < nx,
/// 0 <= j < ny; cell index j·nx + i.
struct GridLayout {
  int nx = 0;
  int ny = 0;
  double spacing = 10.0;  ///< d, px (typically 5-50)
  std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
  }
  int column(std::size_t cell) const { return static_cast<int>(cell % static_cast<std::size_t>(nx)); }
  int row(std::size_t cell) const { return static_cast<int>(cell / static_cast<std::size_t>(nx)); }
};

/// C moves between a and b (by more than 1e-9 px): a translation part.
inline bool moves(const geom::Pose& a, const geom::Pose& b) { return (b.position() - a.position()).norm() > 1e-9; }
/// The heading changes between a and b (by more than 1e-12 rad): a rotation part.
inline bool turns(const geom::Pose& a, const geom::Pose& b) {
  return std::abs(geom::wrap_angle(b.theta - a.theta)) > 1e-12;
}

/// Bits of one vertex's entry in a classified layer.
enum CellFlag : std::uint8_t {
  kCellFree = 1,    ///< M' placed here fits
  kEdgeEast = 2,    ///< the translation to (i+1, j) is free (both ends free, swept hull free)
  kEdgeNorth = 4,   ///< the translation to (i, j+1) is free
  kRotateNext = 8,  ///< the in-place rotation from this layer's heading by the layer step is free
};

class ValidityChecker {
 public:
  virtual ~ValidityChecker() = default;
  /// Shape placed at pose lies inside the workspace and overlaps no obstacle
  /// (touching is allowed).
  virtual bool pose_valid(const geom::Pose& pose) const = 0;
  /// Every placement on the straight move a -> b at a's heading is valid.
  virtual bool translation_valid(const geom::Pose& a, const geom::Pose& b) const = 0;
  /// Every placement while turning in place about a's position from a.theta
  /// by wrap_angle(b.theta - a.theta) (the shorter way; +π turns CCW) is valid.
  virtual bool rotation_valid(const geom::Pose& a, const geom::Pose& b) const = 0;

  /// Classifies every vertex of one grid layer at heading theta (rad):
  /// flags[cell] gets the CellFlag bits; kRotateNext refers to turning by
  /// rotate_by (rad, 0 = no rotation edges). The default asks the three
  /// predicates above per vertex and edge; a checker that knows the geometry
  /// can do it far faster, but must give the same answer.
  virtual void classify_layer(const GridLayout& grid, double theta, double rotate_by, std::uint8_t* flags) const;

  /// M at heading theta (rad) may be pushed by the world vector dir (px;
  /// the controller's push rule, push_rule.hpp). The default allows every push;
  /// the grid planners ask it per layer and direction, the sampling planners
  /// do not (their pushes run in any direction).
  virtual bool push_allowed(double theta, const geom::Vec2& dir) const {
    (void)theta;
    (void)dir;
    return true;
  }
};

/// Convex polygons (relative to the rotation centre, at the origin) that
/// together cover every placement of shape while it turns from theta by
/// delta (rad, signed): the hull of each pair of copies at most 2° apart,
/// grown by the sagitta r·(1 − cos(step/2)) of the farthest vertex's arc.
/// Conservative: the true swept region is inside their union.
std::vector<geom::Polygon> rotation_sweep(const geom::Polygon& shape, double theta, double delta);

/// Checks M' placements against a scenario's rectangular workspace and convex
/// obstacles with the geometry core; classifies whole layers from the
/// C-obstacles (each obstacle ⊕ −M' at the layer's heading, and ⊕ −sweep for
/// rotations), rasterized row by row, so a 290k-vertex graph builds in
/// milliseconds.
class PolygonValidityChecker final : public ValidityChecker {
 public:
  /// shape: M', convex CCW, relative to C. width/height: px.
  PolygonValidityChecker(geom::Polygon shape, double width, double height, std::vector<geom::Polygon> obstacles);
  bool pose_valid(const geom::Pose& pose) const override;
  bool translation_valid(const geom::Pose& a, const geom::Pose& b) const override;
  bool rotation_valid(const geom::Pose& a, const geom::Pose& b) const override;
  void classify_layer(const GridLayout& grid, double theta, double rotate_by, std::uint8_t* flags) const override;
  bool push_allowed(double theta, const geom::Vec2& dir) const override;
  /// Restricts pushes to what rule allows (default: every push).
  void set_push_rule(PushRule rule) { push_rule_ = std::move(rule); }

  const geom::Polygon& shape() const { return shape_; }

 private:
  bool placed_valid(const geom::Polygon& placed) const;
  geom::Polygon shape_;
  double width_, height_;
  std::vector<geom::Polygon> obstacles_;
  std::vector<geom::Aabb> obstacle_boxes_;
  std::optional<PushRule> push_rule_;
};

/// The poses of one checked decomposition of the motion a -> b into pure
/// moves: translate at a's heading then turn at b's position, or turn at a's
/// position then translate, whichever is free first (in that order). Poses
/// repeat nothing: a pure translation or rotation gives two. nullopt if
/// neither is free.
std::optional<std::vector<geom::Pose>> decompose_motion(const ValidityChecker& checker, const geom::Pose& a,
                                                        const geom::Pose& b);

/// Like decompose_motion, but every translation must also be push_allowed:
/// when the straight move is not, it tries the axis-parallel pieces (x then
/// y, y then x, the turn first or last). nullopt if no order is free.
std::optional<std::vector<geom::Pose>> pushable_motion(const ValidityChecker& checker, const geom::Pose& a,
                                                       const geom::Pose& b);

}  // namespace rp::planner
