#pragma once
// One robot's mind (thesis §4.3.1): its behaviours (behaviors.hpp), their
// arbitration in Figure 30's order (arbiter.hpp), Reynolds seek (seek.hpp)
// and the drive that turns the seek's steering into a force (drive.hpp).
//
// A robot knows only its specialty, its own state, and what the controller
// tells it. Each time-step the node asks the brain what it needs to know,
// asks the controller, and lets the brain decide; a decision that needs an
// answer the brain did not predict asks again (rare: task changes).
//
// Units: px, px/s, N, s.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/robot/arbiter.hpp"
#include "rigorpush/robot/behaviors.hpp"
#include "rigorpush/robot/drive.hpp"

#include <cstdint>
#include <optional>
#include <variant>

namespace rp::robot {

struct Decision {
  geom::Vec2 force{0, 0};  ///< N
  std::uint8_t flags = 0;  ///< rp::command_flags
  Behavior behavior = Behavior::Waiting;
  std::optional<geom::Vec2> target;  ///< where the robot is heading, px (for logs and tests)
};

class RobotBrain {
 public:
  RobotBrain(Specialty specialty, RobotParams params);

  /// What to ask in the first round of a step: predicted from the last step.
  Needs initial_needs() const;
  /// Runs the arbiter. Returns what it still needs to know, or the command.
  std::variant<Needs, Decision> decide(const SelfState& self, const ControllerInfo& info);

  Specialty specialty() const { return specialty_; }
  bool taxiing() const { return taxiing_.phase() != Taxiing::Phase::Done; }

 private:
  /// Behaviour `b`'s outcome this step; `want` is filled on the first
  /// behaviour at M that is asked.
  Outcome propose(Behavior b, const Situation& s, std::optional<Want>& want);
  Decision drive(const Situation& s, const Arbitration& a);
  /// Takes specialty `s` the controller switched the robot to.
  void switch_to(Specialty s);
  /// This step's want: the behaviours' point, or the rest point on the way
  /// to a balance point that M hides; Needs while a point is not known yet.
  std::variant<Needs, Want> choose_want(const Situation& s);

  Specialty specialty_;
  RobotParams params_;
  Taxiing taxiing_;
  Repositioning repositioning_;
  Drive drive_;
  PointType last_want_ = PointType::PushRest;
  /// A balance point M hid from the robot: it goes round to its rest point
  /// first (once), so the way in runs along the push, not across M.
  struct Detour {
    PointType balance;
    bool reached_rest = false;
  };
  std::optional<Detour> detour_;
  /// The point the robot parked on last step, to carry its motion.
  struct Station {
    DriveKey key;
    geom::Vec2 target;
  };
  std::optional<Station> station_;
};

}  // namespace rp::robot
