#include "rigorpush/common/dds/stop_signal.hpp"

#include <pthread.h>
#include <signal.h>

#include <mutex>

namespace rp::dds {

namespace {
std::mutex g_fn_mutex;

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

StopSignal::StopSignal() {
  sigset_t set = stop_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  thread_ = std::thread([this] {
    sigset_t s = stop_set();
    while (true) {
      int sig = 0;
      if (sigwait(&s, &sig) != 0) continue;
      if (closing_.load()) return;
      received_.store(sig);
      std::function<void()> fn;
      {
        std::lock_guard<std::mutex> lock(g_fn_mutex);
        fn = fn_;
      }
      if (fn) fn();
    }
  });
}

StopSignal::~StopSignal() {
  closing_.store(true);
  pthread_kill(thread_.native_handle(), SIGTERM);
  thread_.join();
}

void StopSignal::on_stop(std::function<void()> fn) {
  std::lock_guard<std::mutex> lock(g_fn_mutex);
  fn_ = std::move(fn);
}

}  // namespace rp::dds
