#pragma once
// A robot's side of the lockstep protocol (DESIGN.md "Time-steps"), pure:
// the state of a new step is decided once; a repeat of the current step
// means the physics server may have lost the command (send it again); an
// older one is dropped. Each request to the controller has a sequence
// number, only the reply with that number answers it, and a request left
// unanswered for the retry interval goes again. No clock inside.

#include <chrono>
#include <cstdint>
#include <optional>

namespace rp::robot {

class LockstepFollower {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;

  /// `retry_s`: a request unanswered this long is sent again, s.
  explicit LockstepFollower(double retry_s) : retry_(std::chrono::duration<double>(retry_s)) {}

  enum class State {
    New,     ///< a step not seen before: decide it
    Repeat,  ///< the current step again: re-send its command
    Old,     ///< an earlier step: drop it
  };
  State on_state(std::uint32_t step);
  /// The step being decided (the last new state), if any.
  std::optional<std::uint32_t> step() const { return step_; }

  /// A request goes out at `now`; returns its sequence number.
  std::uint32_t send(TimePoint now);
  /// True for the reply to the request in flight (older ones answered
  /// earlier rounds).
  bool answers(std::uint32_t seq) const { return seq == seq_; }
  /// True when the request in flight is due again at `now`; it then counts
  /// as re-sent at `now`.
  bool resend_due(TimePoint now);

 private:
  std::chrono::duration<double> retry_;
  std::optional<std::uint32_t> step_;
  std::uint32_t seq_ = 0;
  TimePoint sent_{};
};

}  // namespace rp::robot
