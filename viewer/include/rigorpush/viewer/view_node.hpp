#pragma once
// rp_view: a run in the browser. Live (--domain D --scenario FILE): reads
// the world, plan, status and replies of a running domain with best-effort
// deep-history readers (it never slows the lockstep) into the page's
// frames. From a recording (--replay FILE.mcap): the scenario from the
// file's attachment, every frame made at start; the page plays, pauses,
// seeks and changes speed.

#include "rigorpush/common/dds/node_options.hpp"

#include <memory>
#include <string>

namespace rp::viewer {

struct ViewOptions {
  dds::CommonFlags common;
  std::string scenario_file;  ///< live: the run's scenario
  std::string replay_file;    ///< a recording; empty: live
  int robots = 0;             ///< live: robots 1..N's replies read from the start
  int port = 8765;            ///< 0: a free port
};

class ViewNode {
 public:
  explicit ViewNode(const ViewOptions& opts);
  ~ViewNode();
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::viewer
