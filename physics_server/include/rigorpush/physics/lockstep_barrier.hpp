#pragma once
// The lockstep protocol of DESIGN.md "Time-steps", as a pure unit: the
// physics server publishes step k, collects one command of step k from
// every member, re-sends the step to the silent ones on a schedule, and
// after a timeout declares the still-silent members lost so the step can go
// on. Members that join enter at a step boundary. No clock inside: every
// call that needs the time is given it.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace rp::physics {

struct LockstepParams {
  /// A member silent this long for one step is lost, s.
  double robot_timeout_s = 5.0;
  /// A step still waiting after this long is published again to the members
  /// that have not answered, and again each interval after, s.
  double resend_s = 0.2;
  /// Step 0 follows discovery (a robot's reader may not know the physics
  /// writer yet when the writer already knows it): its resend interval is
  /// at most this, s.
  double first_resend_s = 0.02;
  /// Step 0 waits this long for a member that has never answered, s (at
  /// least robot_timeout_s): its state reader and command writer may still
  /// be matching the physics server's endpoints (at 192 robots 4 to 90 of
  /// them had not within 5 s, and were lost for their discovery alone).
  double first_answer_timeout_s = 60.0;
};

class LockstepBarrier {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;

  /// What a command sample for `step` from member `id` is.
  enum class Verdict {
    Answer,   ///< the member's answer to the current step: apply it
    Repeat,   ///< a repeat of an answer already taken (after a re-send): ignore, no fault
    Unknown,  ///< not a member
    Lost,     ///< from a member declared lost
    Past,     ///< for a step already done, and not a repeat
    Future,   ///< for a step not published yet
  };

  /// What the server does now.
  struct Decision {
    enum class Kind { Wait, Resend, Step } kind = Kind::Wait;
    /// Resend: the members that have not answered (they get their state
    /// again; everybody gets the world again).
    std::vector<std::uint16_t> silent;
    /// Step: members declared lost by this decision (silent past the timeout).
    std::vector<std::uint16_t> lost;
    double timeout_s = 0.0;  ///< Step with losses: the timeout they were silent past, s

  };

  explicit LockstepBarrier(LockstepParams params = {});

  /// A new member; it enters the barrier at the next begin_step().
  void join(std::uint16_t id);
  bool is_member(std::uint16_t id) const { return members_.count(id) > 0 || joining_.count(id) > 0; }
  bool is_lost(std::uint16_t id) const { return lost_.count(id) > 0; }
  /// Members that are not lost, ascending.
  std::vector<std::uint16_t> active() const;

  /// Step `step` has been published at `now`: from here its answers count.
  void begin_step(std::uint32_t step, TimePoint now);
  /// Classifies a command sample and, for an Answer, records it.
  Verdict offer(std::uint16_t id, std::uint32_t step);
  /// True once every active member answered the current step.
  bool complete() const;
  /// What to do at `now`: wait, re-send (recorded as sent at `now`), or step
  /// (after declaring lost whoever is silent past the timeout).
  Decision poll(TimePoint now);

  std::optional<std::uint32_t> step() const { return step_; }
  std::uint64_t resends() const { return resends_; }

 private:
  std::chrono::steady_clock::duration resend_interval() const;

  LockstepParams params_;
  std::set<std::uint16_t> members_;
  std::set<std::uint16_t> joining_;
  std::set<std::uint16_t> lost_;
  std::set<std::uint16_t> answered_;                    ///< of the current step
  std::map<std::uint16_t, std::uint32_t> last_answer_;  ///< per member: the last step it answered
  std::optional<std::uint32_t> step_;
  TimePoint published_{};
  TimePoint last_send_{};
  std::uint64_t resends_ = 0;
};

/// The physics server's start: step 0 goes out once every robot matched
/// both ways (its state reader, its command writer), so none starts a step
/// late, or after the robot timeout
/// (a robot that never matches is lost later by the barrier).
class StartGate {
 public:
  explicit StartGate(double timeout_s) : timeout_s_(timeout_s) {}
  /// The fleet was dealt at `now` (first call counts).
  void request(LockstepBarrier::TimePoint now);
  bool requested() const { return requested_.has_value(); }
  /// True when step 0 may go out.
  bool open(bool all_matched, LockstepBarrier::TimePoint now) const;

 private:
  double timeout_s_;
  std::optional<LockstepBarrier::TimePoint> requested_;
};

}  // namespace rp::physics
