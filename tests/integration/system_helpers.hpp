#pragma once
// What every integration test file shares: running the launcher, a run in
// the background, reading its results, shell commands.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace std::chrono_literals;

namespace rp_test {

inline const std::string kSource = RP_SOURCE_DIR;
inline const std::string kRuns = RP_RUNS_DIR;

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string out_dir(const std::string& name) {
  const fs::path d = fs::path(kRuns) / name;
  fs::remove_all(d);
  fs::create_directories(d.parent_path());
  return d.string();
}

inline std::string launcher(const std::string& args, const std::string& out) {
  // exec: the process the tests signal is the launcher itself.
  return "cd '" + kSource + "' && exec launch_scripts/run_experiment.sh --out '" + out + "' " + args;
}

struct RunResult {
  int exit_code = -1;
  std::string output;  // the launcher's stdout + stderr
  json summary;
};

inline RunResult finish(int status, const std::string& out, const std::string& log) {
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.output = read_file(log);
  if (fs::exists(fs::path(out) / "summary.json")) r.summary = json::parse(read_file(fs::path(out) / "summary.json"));
  return r;
}

inline RunResult run_experiment(const std::string& name, const std::string& args) {
  const std::string out = out_dir(name);
  const std::string log = out + ".launcher.log";
  const int status = std::system((launcher(args, out) + " >'" + log + "' 2>&1").c_str());
  return finish(status, out, log);
}

// A launcher running in the background, for tests that act during the run.
class BackgroundRun {
 public:
  BackgroundRun(const std::string& name, const std::string& args) : out_(out_dir(name)), log_(out_ + ".launcher.log") {
    fs::create_directories(out_);
    const std::string cmd = launcher(args, out_) + " >'" + log_ + "' 2>&1";
    pid_ = fork();
    if (pid_ == 0) {
      execl("/bin/bash", "bash", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~BackgroundRun() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGINT);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& out() const { return out_; }
  void interrupt() const { kill(pid_, SIGINT); }

  /// Waits until the controller logs that the run started.
  bool wait_for_start(std::chrono::seconds limit) { return wait_for_log("run starts", limit); }

  /// Waits until the run has stepped past `step` (its progress file), at
  /// most `limit`: "run starts" comes before step 0, which waits for every
  /// robot's first command.
  bool wait_for_step(unsigned step, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      const std::string p = read_file(fs::path(out_) / "progress.txt");
      if (p.rfind("step ", 0) == 0 && std::stoul(p.substr(5)) > step) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

  /// Waits until the controller's log says `text`, at most `limit`.
  bool wait_for_log(const std::string& text, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (read_file(fs::path(out_) / "logs" / "controller.log").find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

  /// Waits for the launcher to exit, at most `limit`.
  std::optional<RunResult> wait(std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        done_ = true;
        return finish(status, out_, log_);
      }
      std::this_thread::sleep_for(100ms);
    }
    return std::nullopt;
  }

 private:
  std::string out_, log_;
  pid_t pid_ = -1;
  bool done_ = false;
};

inline std::string shell(const std::string& cmd) {
  std::string out;
  if (FILE* f = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (fgets(buf, sizeof buf, f)) out += buf;
    pclose(f);
  }
  return out;
}

// SIGKILLs the first process matching a pgrep -f pattern, a fifth of a second
// into a started run: a crash, not a shutdown. The runs it kills into are the
// maze's (about 8000 steps, 2 s): half a second into exp1 at 3 robots (3245
// steps, 0.6 s) was once after its end on a CI machine.
inline ::testing::AssertionResult kill_process(const std::string& pattern) {
  std::this_thread::sleep_for(200ms);
  const std::string pid = shell("pgrep -f '" + pattern + "' | head -1");
  if (pid.empty()) return ::testing::AssertionFailure() << "no process matches " << pattern;
  if (kill(std::stoi(pid), SIGKILL) != 0) return ::testing::AssertionFailure() << "cannot kill " << pid;
  return ::testing::AssertionSuccess();
}

inline std::size_t count_lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace rp_test

using namespace rp_test;
