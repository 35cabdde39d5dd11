#pragma once
// rp_replay: publishes a recording's DDS samples again on a domain, on their
// original topics with the system's QoS, at their recorded spacing scaled
// by --rate, so rp_traffic, rp_view or any DDS tool sees the run again.

#include "rigorpush/common/dds/node_options.hpp"

#include <memory>
#include <string>

namespace rp::recorder {

struct ReplayOptions {
  dds::CommonFlags common;
  std::string file;
  double rate = 1.0;
  std::uint32_t from_step = 0;
  double wait_s = 5.0;  ///< wait up to this long for a reader of rp/world before playing
};

class ReplayNode {
 public:
  explicit ReplayNode(const ReplayOptions& opts);
  ~ReplayNode();
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::recorder
