#include "rigorpush/recorder/scene_cdr.hpp"

#include "rigorpush/common/dds/convert.hpp"
#include "rigorpush/common/dds/topics.hpp"

#include <nlohmann/json.hpp>

namespace rp::recorder {

namespace {

constexpr std::string_view kRobotPrefix = "rp/robot_";

std::string_view robot_suffix(const std::string& topic) {
  if (topic.rfind(kRobotPrefix, 0) != 0) return {};
  const std::size_t slash = topic.find('/', kRobotPrefix.size());
  return slash == std::string::npos ? std::string_view{} : std::string_view(topic).substr(slash);
}

}  // namespace

SceneFrame frame_of(const msg::World& w) {
  SceneFrame f;
  f.step = w.step();
  f.object = {w.object_position().x(), w.object_position().y(), w.object_theta()};
  for (const auto& r : w.robots()) f.robots.push_back({r.id(), r.behavior(), r.lost(), dds::from_msg(r.position())});
  return f;
}

std::string type_of_topic(const std::string& topic) {
  static const std::map<std::string, std::string> types{
      {topics::kPlanRequest, "rp::msg::PlanRequest"}, {topics::kPlanReply, "rp::msg::PlanReply"},
      {topics::kFleet, "rp::msg::Fleet"},             {topics::kWorld, "rp::msg::World"},
      {topics::kContact, "rp::msg::Contacts"},        {topics::kRobotCommand, "rp::msg::RobotCommand"},
      {topics::kGcRequest, "rp::msg::GcRequest"},     {topics::kRunStatus, "rp::msg::RunStatus"},
      {topics::kNodeReport, "rp::msg::NodeReport"}};
  if (auto it = types.find(topic); it != types.end()) return it->second;
  const std::string_view suffix = robot_suffix(topic);
  if (robot_of_topic(topic) < 0) return "";
  if (suffix == "/state") return "rp::msg::RobotState";
  if (suffix == "/gc_reply") return "rp::msg::GcReply";
  return "";
}

int robot_of_topic(const std::string& topic) {
  const std::string_view suffix = robot_suffix(topic);
  if (suffix.empty()) return -1;
  const std::string digits = topic.substr(kRobotPrefix.size(), topic.size() - kRobotPrefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  const int id = std::stoi(digits);
  return id <= 0xFFFF ? id : -1;
}

std::optional<SceneFrame> feed(SceneTracker& tracker, const std::string& topic, std::string_view cdr, bool* bad) {
  auto decode = [&](auto& sample) {
    const bool ok = from_cdr(cdr, sample);
    if (!ok && bad) *bad = true;
    return ok;
  };
  if (topic == topics::kWorld) {
    msg::World w;
    if (decode(w)) return tracker.on_world(frame_of(w));
  } else if (topic == topics::kPlanReply) {
    msg::PlanReply r;
    if (decode(r) && r.ok()) {
      std::vector<geom::Pose> plan;
      for (const auto& p : r.poses()) plan.push_back(dds::from_msg(p));
      tracker.on_plan(std::move(plan));
    }
  } else if (topic == topics::kRunStatus) {
    msg::RunStatus s;
    if (decode(s)) tracker.on_status(s.phase(), s.task_index(), s.task_count());
  } else if (robot_suffix(topic) == "/gc_reply" && robot_of_topic(topic) >= 0) {
    msg::GcReply r;
    if (decode(r)) {
      std::vector<SceneTarget> targets;
      for (const auto& t : r.targets()) targets.push_back({t.type(), dds::from_msg(t.point())});
      tracker.on_targets(static_cast<std::uint16_t>(robot_of_topic(topic)), std::move(targets));
    }
  }
  return std::nullopt;
}

std::string plan_json(const msg::PlanReply& r) {
  nlohmann::json poses = nlohmann::json::array();
  for (const auto& p : r.poses()) poses.push_back({p.x(), p.y(), p.theta()});
  return nlohmann::json{{"request_id", r.request_id()}, {"ok", r.ok()},         {"error", r.error()},
                        {"planner", r.planner()},       {"cost", r.cost()},     {"length", r.length()},
                        {"segments", r.segments()},     {"rotations", r.rotations()},
                        {"planning_ms", r.planning_ms()}, {"poses", poses}}
      .dump(1);
}

}  // namespace rp::recorder
