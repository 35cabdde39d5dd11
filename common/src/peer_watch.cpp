#include "rigorpush/common/peer_watch.hpp"

#include <cstdio>

namespace rp {

namespace {
double seconds(PeerWatch::Clock::time_point a, PeerWatch::Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
std::string fmt_s(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f s", s);
  return buf;
}
}  // namespace

PeerWatch::PeerWatch(std::string peer, std::string where, PeerWatchParams p, Clock::time_point started)
    : peer_(std::move(peer)), where_(std::move(where)), params_(p), started_(started), absent_since_(started) {}

void PeerWatch::observe(bool present, Clock::time_point now) {
  if (present_ && !present) absent_since_ = now;
  present_ = present;
  ever_present_ = ever_present_ || present;
}

std::optional<std::string> PeerWatch::give_up(Clock::time_point now) const {
  if (present_) return std::nullopt;
  if (!ever_present_) {
    if (seconds(started_, now) < params_.join_timeout_s) return std::nullopt;
    return "no " + peer_ + " on " + where_ + " within " + fmt_s(params_.join_timeout_s) + ": no run to join";
  }
  if (seconds(absent_since_, now) < params_.idle_timeout_s) return std::nullopt;
  return "the " + peer_ + " left " + where_ + " " + fmt_s(seconds(absent_since_, now)) + " ago: its run is over";
}

}  // namespace rp
