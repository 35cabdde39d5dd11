#include "rigorpush/common/join_watch.hpp"

#include <spdlog/spdlog.h>

namespace rp {

namespace {
double seconds(JoinWatch::Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

JoinWatch::JoinWatch(JoinWatchParams p, Clock::time_point started)
    : params_(p), started_(started), attempt_(started), wait_s_(p.rejoin_after_s) {}

JoinWatch::Verdict JoinWatch::observe(bool linked, Clock::time_point now) const {
  if (linked) return Verdict::Linked;
  if (seconds(now - started_) >= params_.give_up_s) return Verdict::GiveUp;
  const bool may_rejoin = params_.rejoin_after_s > 0.0 && rejoins_ < params_.max_rejoins;
  if (may_rejoin && seconds(now - attempt_) >= wait_s_) return Verdict::Rejoin;
  return Verdict::Wait;
}

void JoinWatch::rejoined(Clock::time_point now) {
  ++rejoins_;
  attempt_ = now;
  wait_s_ *= 2.0;
}

bool JoinKeeper::step(bool linked, JoinWatch::Clock::time_point now, const std::function<void()>& rejoin,
                      const std::function<std::string()>& detail) {
  if (done_) return false;
  switch (watch_.observe(linked, now)) {
    case JoinWatch::Verdict::Wait:
      return true;
    case JoinWatch::Verdict::Rejoin:
      spdlog::warn("not linked to every peer ({}): starting the participant again", detail());
      rejoin();
      watch_.rejoined(now);
      return true;
    case JoinWatch::Verdict::GiveUp:
      spdlog::warn("not linked to every peer after {} s ({}); going on", params_.give_up_s, detail());
      break;
    case JoinWatch::Verdict::Linked:
      if (watch_.rejoins() > 0) spdlog::info("linked to every peer after {} restarts", watch_.rejoins());
      break;
  }
  done_ = true;
  return false;
}

}  // namespace rp
