#pragma once
// When a robot starts its DDS participant again. Under DDS Security, Fast
// DDS 2.9 sometimes leaves a participant's authentication with its peers
// wedged: no endpoint of it ever matches, though both sides are alive
// (measured: one robot of 12 in about half the runs of 12 robots with
// simple discovery; each healthy robot matched everything within 3 s). No
// resend repairs it; a new participant, with a new GUID, authenticates
// afresh. So a robot whose endpoints are not all matched `rejoin_after_s`
// after its participant was made makes a new one, at most `max_rejoins`
// times, then goes on and lets its peer bounds decide. Pure: link state and
// time are given to every call.
//
// Units: seconds.

#include <chrono>

namespace rp {

struct JoinWatchParams {
  double rejoin_after_s = 0.0;  ///< 0: never rejoin (only wait for the link)
  int max_rejoins = 3;
  double give_up_s = 60.0;      ///< stop waiting for the link this long after the first start
};

class JoinWatch {
 public:
  using Clock = std::chrono::steady_clock;
  enum class Verdict {
    Linked,  ///< every endpoint matched: go on
    Wait,
    Rejoin,  ///< make a new participant now (then call rejoined())
    GiveUp,  ///< go on unlinked: the peer bounds decide from here
  };

  JoinWatch(JoinWatchParams p, Clock::time_point started);
  Verdict observe(bool linked, Clock::time_point now) const;
  /// The new participant was made at `now`.
  void rejoined(Clock::time_point now);
  int rejoins() const { return rejoins_; }

 private:
  JoinWatchParams params_;
  Clock::time_point started_, attempt_;
  int rejoins_ = 0;
};

}  // namespace rp
