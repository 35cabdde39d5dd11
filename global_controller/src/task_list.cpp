#include "rigorpush/controller/task_list.hpp"

#include <cmath>

namespace rp::controller {

std::vector<Task> build_tasks(const std::vector<geom::Pose>& path) {
  std::vector<Task> tasks;
  if (path.size() < 2) return tasks;
  // The frame robots stand in before any push: the first push's direction.
  geom::Vec2 axis{1, 0};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const geom::Vec2 d = path[i].position() - path[i - 1].position();
    if (d.norm() > 1e-9) {
      axis = d.normalized();
      break;
    }
  }
  bool have_push = false;
  geom::Vec2 last_dir{0, 0};
  bool rotated_since_push = false;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const geom::Pose& a = path[i - 1];
    const geom::Pose& b = path[i];
    const geom::Vec2 d = b.position() - a.position();
    Task t;
    t.path_index = static_cast<int>(i - 1);
    t.from = a.position();
    t.to = b.position();
    t.theta = a.theta;
    if (d.norm() > 1e-9) {
      const geom::Vec2 dir = d.normalized();
      const bool same_direction = have_push && !rotated_since_push && dir.dot(last_dir) > 1.0 - 1e-9;
      if (!same_direction) {
        Task r = t;
        r.type = TaskType::Reposition;
        r.to = a.position();
        r.axis = dir;
        r.target_theta = a.theta;
        tasks.push_back(r);
      }
      t.type = TaskType::Push;
      t.axis = dir;
      t.target_theta = a.theta;
      tasks.push_back(t);
      have_push = true;
      last_dir = dir;
      axis = dir;
      rotated_since_push = false;
    } else {
      const double dtheta = geom::wrap_angle(b.theta - a.theta);
      if (std::abs(dtheta) < 1e-12) continue;
      Task r = t;
      r.type = TaskType::Reposition;
      r.axis = axis;
      r.target_theta = a.theta;
      r.rotation_dir = dtheta > 0 ? 1 : -1;
      tasks.push_back(r);
      t.type = TaskType::Rotate;
      t.axis = axis;
      t.target_theta = a.theta + dtheta;
      t.rotation_dir = dtheta > 0 ? 1 : -1;
      tasks.push_back(t);
      // The robots' frame turns with M.
      axis = geom::rotate(axis, dtheta);
      rotated_since_push = true;
    }
  }
  return tasks;
}

}  // namespace rp::controller
