#include "rigorpush/controller/traffic_model.hpp"

#include <string>

namespace rp::controller {

namespace {
constexpr std::uint64_t kRequest = 1, kPoint = 2, kBool = 1, kAngle = 1, kTaskType = 1;
}

ModelSplit thesis_model_bytes(const Query& q, const Answer& a) {
  ModelSplit s;
  if (q.queries & query::kTask) {
    s.arbitration.send += kRequest;
    s.arbitration.receive += kTaskType;
    if (a.task_type == TaskType::Rotate) s.arbitration.receive += kAngle;  // the rotation's target angle
  }
  ModelBytes& b = s.behavior;
  constexpr std::uint8_t kPositional =
      query::kTargets | query::kVisibility | query::kRepositionPath | query::kTaxiPath | query::kCollision;
  if (q.queries & kPositional) b.send += kPoint;  // the robot's position goes with them
  if (q.queries & query::kTargets) {
    b.send += kRequest * q.targets.size();
    b.receive += kPoint * a.points.size();
  }
  if (q.queries & query::kVisibility) {
    b.send += kRequest;
    b.receive += kBool;
  }
  if (q.queries & (query::kRepositionPath | query::kTaxiPath)) {
    b.send += kRequest;
    b.receive += kPoint * a.path.size();
  }
  if (q.queries & query::kCollision) {
    b.send += kRequest;
    b.receive += kBool;
  }
  return s;
}

void ThesisTrafficModel::add(std::uint16_t id, const ModelSplit& s) {
  arbitration_ += s.arbitration;
  pending_[id] += s.behavior;
}

void ThesisTrafficModel::commit(std::uint16_t id, Behavior b) {
  const auto it = pending_.find(id);
  if (it == pending_.end()) return;
  const auto i = static_cast<std::size_t>(b);
  if (i < per_behavior_.size()) per_behavior_[i] += it->second;
  pending_.erase(it);
}

nlohmann::json ThesisTrafficModel::to_json(std::size_t robots, std::uint64_t time_steps) const {
  nlohmann::json per = nlohmann::json::object();
  const double n = robots > 0 ? static_cast<double>(robots) : 1.0;
  double total = 0.0;
  auto row = [&](const ModelBytes& m) {
    total += static_cast<double>(m.send + m.receive) / n;
    return nlohmann::json{{"send", static_cast<double>(m.send) / n}, {"receive", static_cast<double>(m.receive) / n}};
  };
  for (std::size_t i = 0; i < per_behavior_.size(); ++i) {
    per[std::string(to_string(static_cast<Behavior>(i)))] = row(per_behavior_[i]);
  }
  per["behavior_arbitration"] = row(arbitration_);
  nlohmann::json j;
  j["per_behavior"] = per;
  if (time_steps == 0) {
    j["bytes_per_step_per_robot"] = nullptr;
    j["bytes_per_step_all"] = nullptr;
  } else {
    const double per_robot = total / static_cast<double>(time_steps);
    j["bytes_per_step_per_robot"] = per_robot;
    j["bytes_per_step_all"] = per_robot * n;
  }
  return j;
}

}  // namespace rp::controller
