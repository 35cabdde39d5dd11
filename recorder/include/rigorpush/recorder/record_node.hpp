#pragma once
// rp_record: joins a domain, subscribes to every rp/ topic (the per-robot
// ones of every robot in the fleet) and writes what it hears to an MCAP
// file (recording.hpp). A DDS thread only takes and serializes samples; a
// writer thread compresses and writes them, so a slow disk never holds up
// the taking (the readers are best-effort where the run is, and never slow
// its writers).

#include "rigorpush/common/dds/node_options.hpp"

#include <atomic>
#include <memory>
#include <string>

namespace rp::recorder {

struct RecordOptions {
  dds::CommonFlags common;
  std::string out = "run.mcap";
  std::string scenario_file;  ///< empty: no /scene channel, no scenario attachment
  int robots = 0;             ///< per-robot topics of ids 1..robots subscribed from the start
  double seconds = 0.0;       ///< stop after this long; 0: at SIGINT/SIGTERM
  std::string compression = "zstd";
  std::size_t chunk_kib = 1024;
};

class RecordNode {
 public:
  explicit RecordNode(const RecordOptions& opts);
  ~RecordNode();
  int run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rp::recorder
