#pragma once
// The task path list T of thesis Algorithm 4.1: the planned path turned into
// push, rotate and reposition tasks.
//
// Units: px, radians.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"

#include <vector>

namespace rp::controller {

struct Task {
  TaskType type = TaskType::None;
  geom::Vec2 from{0, 0};      ///< push: segment start; rotate: p_i
  geom::Vec2 to{0, 0};        ///< push: segment end; rotate: p_i
  double theta = 0.0;         ///< heading M holds during a push / starts a rotation at
  double target_theta = 0.0;  ///< heading a rotation ends at (== theta for pushes)
  int rotation_dir = 0;       ///< +1 counter-clockwise, -1 clockwise, 0 none
  /// Unit direction of the stabilizer's main axis L1 at the task's start:
  /// the push direction, or for rotations and repositions the direction of
  /// the push before them (the frame the robots stand in).
  geom::Vec2 axis{1, 0};
  int path_index = 0;  ///< index of the path pose the task starts from

  double length() const { return (to - from).norm(); }
};

/// Builds T from the path poses (each consecutive pair a pure translation or
/// a pure in-place rotation). A reposition precedes the first push, every
/// push whose direction differs from the previous push's, and every rotation.
std::vector<Task> build_tasks(const std::vector<geom::Pose>& path);

}  // namespace rp::controller
