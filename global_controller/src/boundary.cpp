#include "rigorpush/controller/boundary.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/protocol.hpp"

#include <cmath>

namespace rp::controller {

using geom::Vec2;

bool request_valid(const msg::GcRequest& r) {
  if (!std::isfinite(r.position().x()) || !std::isfinite(r.position().y())) return false;
  for (std::uint8_t t : r.target_types()) {
    if (t >= static_cast<std::uint8_t>(PointType::Count)) return false;
  }
  return r.visibility_target() < static_cast<std::uint8_t>(PointType::Count);
}

Request from_msg(const msg::GcRequest& r) {
  Request out;
  Query& q = out.query;
  q.robot_id = r.robot_id();
  q.step = r.step();
  q.queries = r.queries();
  q.position = dds::from_msg(r.position());
  for (std::uint8_t t : r.target_types()) q.targets.push_back(static_cast<PointType>(t));
  q.visibility_target = static_cast<PointType>(r.visibility_target());
  out.seq = r.seq();
  return out;
}

PlanResult from_msg(const msg::PlanReply& r) {
  PlanResult p{
      r.request_id(), r.ok(),   r.error().to_string(), r.planner().to_string(), {}, r.segments(), r.rotations(),
      r.length(),     r.cost(), r.planning_ms()};
  for (const auto& pose : r.poses()) p.poses.push_back(dds::from_msg(pose));
  return p;
}

WorldView from_msg(const msg::World& w) {
  WorldView v;
  v.step = w.step();
  v.object = {w.object_position().x(), w.object_position().y(), w.object_theta()};
  v.object_velocity = dds::from_msg(w.object_velocity());
  v.object_omega = w.object_omega();
  for (const auto& rk : w.robots()) {
    v.robots.push_back({rk.id(), dds::from_msg(rk.position()), rk.lost(), static_cast<Behavior>(rk.behavior())});
  }
  return v;
}

std::vector<ContactRecord> from_msg(const msg::Contacts& c) {
  std::vector<ContactRecord> out;
  for (const auto& e : c.events()) {
    out.push_back({static_cast<ContactKind>(e.kind()), static_cast<Behavior>(e.behavior_a()),
                   static_cast<Behavior>(e.behavior_b())});
  }
  return out;
}

NodeTraffic from_msg(const msg::NodeReport& r) {
  NodeTraffic t;
  t.node = r.node().to_string();
  t.robot_id = r.robot_id();
  for (const auto& tb : r.topics()) t.topics[tb.topic().to_string()] = {tb.samples(), tb.bytes()};
  t.dropped = r.dropped_samples();
  t.behavior_steps.assign(r.behavior_steps().begin(), r.behavior_steps().end());
  return t;
}

msg::GcReply to_msg(const Reply& rep) {
  const Answer& a = rep.answer;
  msg::GcReply m;
  m.step(rep.step);
  m.seq(rep.seq);
  m.status(static_cast<std::uint8_t>(a.status));
  m.specialty(a.specialty ? static_cast<std::uint8_t>(*a.specialty) : 0xFF);
  m.spawn(dds::to_msg(a.spawn));
  if (rep.registration) return m;
  m.task_index(a.task_index);
  m.task_type(static_cast<std::uint8_t>(a.task_type));
  m.subtask(static_cast<std::uint8_t>(a.subtask));
  m.rotation_dir(static_cast<std::int8_t>(a.rotation_dir));
  m.object_theta(static_cast<float>(a.object_theta));
  m.axis_angle(static_cast<float>(a.axis_angle));
  m.speed_scale(static_cast<float>(a.speed_scale));
  m.standby(a.standby);
  for (const auto& [type, p] : a.points) {
    if (m.targets().size() >= 8) break;
    msg::TargetPoint tp;
    tp.type(static_cast<std::uint8_t>(type));
    tp.point(dds::to_msg(p));
    m.targets().push_back(tp);
  }
  m.visible(a.visible);
  m.collision(a.collision);
  for (const Vec2& p : a.path) {
    if (m.path().size() >= 64) break;
    m.path().push_back(dds::to_msg(p));
  }
  return m;
}

msg::RunStatus to_msg(const StatusView& s) {
  msg::RunStatus st;
  st.phase(static_cast<std::uint8_t>(s.phase));
  st.step(s.step);
  st.task_index(s.task_index);
  st.task_count(s.task_count);
  st.task_type(static_cast<std::uint8_t>(s.task_type));
  st.progress(static_cast<float>(s.progress));
  st.reason(s.reason);
  return st;
}

msg::Fleet to_msg(const FleetView& f) {
  msg::Fleet out;
  out.revision(f.revision);
  out.started(f.started);
  for (const Member& m : f.members) {
    msg::FleetMember fm;
    fm.id(m.id);
    fm.specialty(static_cast<std::uint8_t>(*m.specialty));
    fm.spawn(dds::to_msg(m.spawn));
    out.members().push_back(fm);
  }
  return out;
}

}  // namespace rp::controller
