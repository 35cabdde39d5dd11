#include "rigorpush/robot/boundary.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/protocol.hpp"

#include <vector>

namespace rp::robot {

void merge_reply(const msg::GcReply& r, const Needs& asked, ControllerInfo& info) {
  if (asked.queries & query::kTask) {
    info.have_task = true;
    info.task = static_cast<TaskType>(r.task_type());
    info.subtask = static_cast<SubTask>(r.subtask());
    info.rotation_dir = r.rotation_dir();
    info.speed_scale = r.speed_scale();
    info.standby = r.standby();
    if (r.specialty() < kSpecialties.size()) info.specialty = static_cast<Specialty>(r.specialty());
  }
  for (const auto& tp : r.targets()) {
    if (tp.type() < static_cast<std::uint8_t>(PointType::Count)) {
      info.points[static_cast<PointType>(tp.type())] = dds::from_msg(tp.point());
    }
  }
  if (asked.queries & query::kVisibility) {
    info.visibility_of = asked.visibility_target;
    info.visible = r.visible();
  }
  std::vector<geom::Vec2> path;
  for (const auto& p : r.path()) path.push_back(dds::from_msg(p));
  if (asked.queries & query::kRepositionPath) info.reposition_path = path;
  if (asked.queries & query::kTaxiPath) info.taxi_path = path;
  if (asked.queries & query::kCollision) info.collision = r.collision();
}

msg::GcRequest to_request(std::uint16_t id, std::uint32_t step, std::uint32_t seq, const Needs& n,
                          const geom::Vec2& pos) {
  msg::GcRequest q;
  q.robot_id(id);
  q.step(step);
  q.seq(seq);
  q.queries(n.queries);
  q.position(dds::to_msg(pos));
  for (PointType t : n.targets) q.target_types().push_back(static_cast<std::uint8_t>(t));
  q.visibility_target(static_cast<std::uint8_t>(n.visibility_target));
  return q;
}

}  // namespace rp::robot
