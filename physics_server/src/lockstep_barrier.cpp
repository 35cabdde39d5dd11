#include "rigorpush/physics/lockstep_barrier.hpp"

#include <algorithm>

namespace rp::physics {

namespace {
std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

LockstepBarrier::LockstepBarrier(LockstepParams params) : params_(params) {}

void LockstepBarrier::join(std::uint16_t id) {
  if (!members_.count(id)) joining_.insert(id);
}

std::vector<std::uint16_t> LockstepBarrier::active() const {
  std::vector<std::uint16_t> ids;
  for (std::uint16_t id : members_) {
    if (!lost_.count(id)) ids.push_back(id);
  }
  return ids;
}

void LockstepBarrier::begin_step(std::uint32_t step, TimePoint now) {
  members_.insert(joining_.begin(), joining_.end());
  joining_.clear();
  step_ = step;
  answered_.clear();
  published_ = last_send_ = now;
}

LockstepBarrier::Verdict LockstepBarrier::offer(std::uint16_t id, std::uint32_t step) {
  if (!members_.count(id)) return Verdict::Unknown;
  if (!step_ || step > *step_) return Verdict::Future;
  if (step < *step_) {
    // A member answering a re-sent step again is no fault.
    const auto last = last_answer_.find(id);
    return last != last_answer_.end() && last->second == step ? Verdict::Repeat : Verdict::Past;
  }
  if (answered_.count(id)) return Verdict::Repeat;
  if (lost_.count(id)) return Verdict::Lost;
  answered_.insert(id);
  last_answer_[id] = step;
  return Verdict::Answer;
}

bool LockstepBarrier::complete() const {
  if (!step_) return false;
  return std::all_of(members_.begin(), members_.end(),
                     [&](std::uint16_t id) { return lost_.count(id) || answered_.count(id); });
}

std::chrono::steady_clock::duration LockstepBarrier::resend_interval() const {
  const auto resend = seconds(params_.resend_s);
  return step_ && *step_ == 0 ? std::min(resend, seconds(params_.first_resend_s)) : resend;
}

LockstepBarrier::Decision LockstepBarrier::poll(TimePoint now) {
  Decision d;
  if (!step_) return d;
  if (complete()) {
    d.kind = Decision::Kind::Step;
    return d;
  }
  std::vector<std::uint16_t> silent;
  for (std::uint16_t id : active()) {
    if (!answered_.count(id)) silent.push_back(id);
  }
  const bool first = *step_ == 0 && std::any_of(silent.begin(), silent.end(), [&](std::uint16_t id) {
    return !last_answer_.count(id);
  });
  const double timeout = first ? std::max(params_.robot_timeout_s, params_.first_answer_timeout_s)
                               : params_.robot_timeout_s;
  if (now - published_ > seconds(timeout)) {
    lost_.insert(silent.begin(), silent.end());
    d.kind = Decision::Kind::Step;
    d.lost = std::move(silent);
    d.timeout_s = timeout;
    return d;
  }
  if (now - last_send_ > resend_interval()) {
    d.kind = Decision::Kind::Resend;
    d.silent = std::move(silent);
    last_send_ = now;
    ++resends_;
  }
  return d;
}

void StartGate::request(LockstepBarrier::TimePoint now) {
  if (!requested_) requested_ = now;
}

bool StartGate::open(bool all_matched, LockstepBarrier::TimePoint now) const {
  return requested_ && (all_matched || now - *requested_ > seconds(timeout_s_));
}

}  // namespace rp::physics
