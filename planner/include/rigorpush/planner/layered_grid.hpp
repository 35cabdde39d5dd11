#pragma once
// The thesis's layered configuration-space graph (§3.1, Algorithm 3.1) and
// its search (Algorithm 3.2, and A*). The graph is implicit: one flag byte
// per vertex and layer says which of its edges exist; nothing else is stored.

#include "rigorpush/planner/planner.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rp::planner {

/// L = 2π/a layers of nx × ny vertices d apart, layer k at heading k·a (the
/// last layer's rotation edge leads back to the first). Built by asking the
/// checker to classify each layer.
class LayeredGrid {
 public:
  /// Refuses graphs above this many vertices (all layers): about 85 bytes
  /// each during a search, so 2 million stay under 200 MB.
  static constexpr std::uint64_t kMaxVertices = 2'000'000;

  /// width/height: px. heading0: heading of layer 0 when there is a single
  /// layer (angle_step 0 or 2π); otherwise layer k is at k·angle_step.
  /// Throws std::invalid_argument for a bad spacing, a step that does not
  /// divide 2π, or a graph above kMaxVertices.
  LayeredGrid(const ValidityChecker& checker, double width, double height, const PlanParams& params,
              double heading0 = 0.0);

  const GridLayout& layout() const { return layout_; }
  int layers() const { return layers_; }
  /// Heading of layer k, rad.
  double heading(int layer) const;
  /// Pose of C at a vertex: (i·d, j·d, heading(layer)).
  geom::Pose vertex_pose(int layer, std::size_t cell) const {
    return {layout_.column(cell) * layout_.spacing, layout_.row(cell) * layout_.spacing, heading(layer)};
  }
  /// theta in layer units, in [0, layers): layer k sits at k (multi-layer grids).
  double layer_coordinate(double theta) const;
  /// Nearest layer to theta, or -1 if theta is not within 1e-9 of one.
  int layer_of(double theta) const;
  std::uint8_t flags(int layer, std::size_t cell) const {
    return flags_[static_cast<std::size_t>(layer) * layout_.cells() + cell];
  }
  std::uint64_t free_vertices() const { return free_vertices_; }
  /// Bit k set: M may be pushed in grid direction k (east, north, west,
  /// south) in this layer (ValidityChecker::push_allowed).
  std::uint8_t push_mask(int layer) const { return push_mask_[static_cast<std::size_t>(layer)]; }

 private:
  GridLayout layout_;
  int layers_ = 1;
  double step_ = 0.0;
  double heading0_ = 0.0;
  std::vector<std::uint8_t> flags_;
  std::vector<std::uint8_t> push_mask_;
  std::uint64_t free_vertices_ = 0;
};

enum class GridSearch {
  kDijkstra,  ///< Algorithm 3.2
  kAStar,     ///< same optimum, a consistent heuristic: grid distance + rotation_cost · layer distance
};

/// Plans on the layered grid: vertex-to-vertex moves cost 1 (translation by
/// d) or rotation_cost (turn by a); among equal-cost paths the one with the
/// fewest pushes (straight runs) wins, so paths are rectilinear with few
/// turns. Start and goal off the grid join it by checked straight moves and
/// in-place rotations (decompose_motion) to the corners of their cell in the
/// nearest layers; a direct checked motion start -> goal competes too.
class LayeredGridPlanner final : public Planner {
 public:
  LayeredGridPlanner(std::shared_ptr<const ValidityChecker> checker, double width, double height, PlanParams params,
                     GridSearch search);
  std::string name() const override { return search_ == GridSearch::kAStar ? "astar" : "dijkstra"; }

 protected:
  void solve(const geom::Pose& start, const geom::Pose& goal, Termination& budget, PlanResult& r) override;

 private:
  double width_, height_;
  PlanParams params_;
  GridSearch search_;
};

}  // namespace rp::planner
