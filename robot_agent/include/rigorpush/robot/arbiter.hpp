#pragma once
// The subsumption arbiter of thesis Figure 30 (Algorithm 4.7): behaviours in
// priority order, the highest that applies wins and its motion drives the
// robot. A command has two channels, as in Behaviour 4.10: the seek force,
// and the spin. Avoiding owns the spin: it proposes no force of its own but
// rides on the motion of the behaviour that won the force, and outranks it
// in the report unless that behaviour is Taxiing (which outranks Avoiding).

#include "rigorpush/common/protocol.hpp"
#include "rigorpush/robot/behaviors.hpp"

#include <array>
#include <variant>

namespace rp::robot {

/// Figure 30's priority order, highest first.
inline constexpr std::array<Behavior, 8> kPriority{
    Behavior::Taxiing,     Behavior::Avoiding, Behavior::Repositioning, Behavior::Reorientation,
    Behavior::Realignment, Behavior::Pushing,  Behavior::Rotating,      Behavior::Waiting};

/// Place of `b` in kPriority (0: highest).
constexpr int priority_of(Behavior b) {
  for (std::size_t i = 0; i < kPriority.size(); ++i) {
    if (kPriority[i] == b) return static_cast<int>(i);
  }
  return static_cast<int>(kPriority.size());
}

struct Arbitration {
  Behavior winner = Behavior::Waiting;  ///< reported in the command
  Motion motion;                        ///< what the drive seeks
  bool spin = false;                    ///< Avoiding applies
};

class Arbiter {
 public:
  /// Asks `propose(b)` for each behaviour but Avoiding, in priority order,
  /// until one needs more (returned as is) or proposes a motion; then asks
  /// `avoid(motion)` whether Avoiding applies on top of it. Lower behaviours
  /// are not asked once one has an outcome.
  template <typename Propose, typename Avoid>
  static std::variant<Needs, Arbitration> arbitrate(Propose&& propose, Avoid&& avoid) {
    for (Behavior b : kPriority) {
      if (b == Behavior::Avoiding) continue;
      Outcome out = propose(b);
      if (auto* n = std::get_if<Needs>(&out)) return *n;
      if (auto* p = std::get_if<Proposal>(&out)) return compose(*p, avoid(p->motion));
    }
    return Needs{};  // nothing applies: cannot happen while Waiting closes the list
  }

  /// The winner of a force proposal with Avoiding (`avoiding`) on top.
  static Arbitration compose(const Proposal& p, bool avoiding) {
    Arbitration a;
    a.motion = p.motion;
    a.spin = avoiding;
    a.winner = avoiding && priority_of(Behavior::Avoiding) < priority_of(p.behavior) ? Behavior::Avoiding : p.behavior;
    return a;
  }
};

}  // namespace rp::robot
