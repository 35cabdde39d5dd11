#pragma once
// The thesis's byte model of the robot-controller conversation (Table 14,
// DESIGN.md "Results of a run"): a request costs 1 byte, a transmitted point
// 2, a boolean 1, an angle 1, a task type 1. Its pushing row (3 bytes sent,
// 2 received per call: the request and the robot's position out, one target
// point back) fixes the reading. The task query is the "behavior
// arbitration" row; everything else a robot asks is booked to the behaviour
// that won its arbitration in that step. Reported beside the real
// serialized bytes, never instead of them.

#include "rigorpush/common/protocol.hpp"
#include "rigorpush/controller/target_provider.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <map>

namespace rp::controller {

struct ModelBytes {
  std::uint64_t send = 0;
  std::uint64_t receive = 0;
  ModelBytes& operator+=(const ModelBytes& o) {
    send += o.send;
    receive += o.receive;
    return *this;
  }
};

/// One request and its answer under the model.
struct ModelSplit {
  ModelBytes arbitration;  ///< the current-task query and its answer
  ModelBytes behavior;     ///< targets, visibility, paths, collision check
};
ModelSplit thesis_model_bytes(const Query& q, const Answer& a);

/// Books a run's conversation per behaviour.
class ThesisTrafficModel {
 public:
  /// A request of robot `id` answered in the current step.
  void add(std::uint16_t id, const ModelSplit& s);
  /// The behaviour robot `id` chose in the step its pending requests were
  /// for (the physics reports it with the next world).
  void commit(std::uint16_t id, Behavior b);
  /// Table 14 averaged over `robots` robots for a run of `time_steps`:
  /// per_behavior.<behaviour>.{send,receive} (incl. behavior_arbitration),
  /// bytes_per_step_per_robot, bytes_per_step_all.
  nlohmann::json to_json(std::size_t robots, std::uint64_t time_steps) const;

 private:
  std::array<ModelBytes, static_cast<std::size_t>(Behavior::Count)> per_behavior_{};
  ModelBytes arbitration_;
  std::map<std::uint16_t, ModelBytes> pending_;
};

}  // namespace rp::controller
