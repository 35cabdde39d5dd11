#include "rigorpush/common/join_watch.hpp"

namespace rp {

namespace {
double seconds(JoinWatch::Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

JoinWatch::JoinWatch(JoinWatchParams p, Clock::time_point started) : params_(p), started_(started), attempt_(started) {}

JoinWatch::Verdict JoinWatch::observe(bool linked, Clock::time_point now) const {
  if (linked) return Verdict::Linked;
  if (seconds(now - started_) >= params_.give_up_s) return Verdict::GiveUp;
  const bool may_rejoin = params_.rejoin_after_s > 0.0 && rejoins_ < params_.max_rejoins;
  if (may_rejoin && seconds(now - attempt_) >= params_.rejoin_after_s) return Verdict::Rejoin;
  return Verdict::Wait;
}

void JoinWatch::rejoined(Clock::time_point now) {
  ++rejoins_;
  attempt_ = now;
}

}  // namespace rp
