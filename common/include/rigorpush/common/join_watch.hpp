#pragma once
// When a robot starts its DDS participant again. Under DDS Security, Fast
// DDS 2.9 sometimes leaves a participant's authentication with its peers
// wedged: no endpoint of it ever matches, though both sides are alive
// (measured: a quarter of the robots of a 12-robot run, and the controller's
// pairs with the planner and physics server in one run of about ten; every
// healthy participant matched all its peers within 2.2 s). No resend
// repairs it; a new participant, with a new GUID, authenticates afresh. So
// a node whose endpoints are not all matched `rejoin_after_s` after its
// participant was made makes a new one, waiting twice as long after each
// (a peer that is merely late costs a restart now and then, not a storm),
// at most `max_rejoins` times, and stops waiting at `give_up_s`, where its
// peer bounds decide. A node no one waits on to start (the controller)
// never rejoins. Pure: link state and time are given to every call.
//
// Units: seconds.

#include <chrono>
#include <functional>
#include <string>

namespace rp {

struct JoinWatchParams {
  double rejoin_after_s = 0.0;  ///< 0: never rejoin (only wait for the link)
  int max_rejoins = 8;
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
  double wait_s_;  ///< from the last participant to the next rejoin
  int rejoins_ = 0;
};

/// A node's JoinWatch in its loop: `step` once a pass until it returns
/// false (linked, or given up). `rejoin` makes the new participant;
/// `detail` says what is matched, for the log line of each restart.
class JoinKeeper {
 public:
  JoinKeeper(JoinWatchParams p, JoinWatch::Clock::time_point started) : params_(p), watch_(p, started) {}
  bool step(bool linked, JoinWatch::Clock::time_point now, const std::function<void()>& rejoin,
            const std::function<std::string()>& detail);
  bool done() const { return done_; }
  int rejoins() const { return watch_.rejoins(); }

 private:
  JoinWatchParams params_;
  JoinWatch watch_;
  bool done_ = false;
};

}  // namespace rp
