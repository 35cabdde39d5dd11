#pragma once
// When a node stops waiting for its run (issue 12): no process waits for
// ever. A node watches whether its peer (the run's controller) is present
// (DDS discovery matched it) and leaves with a reason if the peer never
// came within the join bound, or left and stayed away for the idle bound.
// Pure: presence and time are given to every call.
//
// Units: seconds.

#include <chrono>
#include <optional>
#include <string>

namespace rp {

struct PeerWatchParams {
  double join_timeout_s = 60.0;  ///< the peer must appear within this of the start
  double idle_timeout_s = 10.0;  ///< a peer that left and stays away this long ends the wait
};

class PeerWatch {
 public:
  using Clock = std::chrono::steady_clock;

  /// `peer` names it in reasons ("controller"); `where` says where it was
  /// looked for ("domain 7").
  PeerWatch(std::string peer, std::string where, PeerWatchParams p, Clock::time_point started);
  /// Whether the peer is present at `now`.
  void observe(bool present, Clock::time_point now);
  /// A one-line reason to leave at `now`, or nullopt to keep waiting.
  std::optional<std::string> give_up(Clock::time_point now) const;

 private:
  std::string peer_, where_;
  PeerWatchParams params_;
  Clock::time_point started_;
  bool present_ = false;
  bool ever_present_ = false;
  Clock::time_point absent_since_;
};

}  // namespace rp
