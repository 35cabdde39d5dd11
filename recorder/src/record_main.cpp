// rp_record --domain D --out FILE.mcap [--scenario FILE] [--robots N]
#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/recorder/record_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;
  rp::recorder::RecordOptions o;
  CLI::App app{"record every rp/ topic of a domain to an MCAP file", "rp_record"};
  o.common.add_to(app);
  app.add_option("--out", o.out, "MCAP file to write")->capture_default_str();
  app.add_option("--scenario", o.scenario_file, "the run's scenario: attached, and drawn on the /scene channel")
      ->check(CLI::ExistingFile);
  app.add_option("--robots", o.robots, "subscribe to robots 1..N's topics from the start (later ones: from rp/fleet)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--seconds", o.seconds, "stop after this long (default: at Ctrl-C / SIGTERM)")->check(CLI::NonNegativeNumber);
  app.add_option("--compression", o.compression, "chunk compression")->check(CLI::IsMember({"zstd", "none"}))->capture_default_str();
  app.add_option("--chunk-kib", o.chunk_kib, "uncompressed KiB per chunk")->check(CLI::Range(1, 65536))->capture_default_str();
  return rp::dds::run_node<rp::recorder::RecordNode>(argc, argv, signals, app, o, [] { return "record"; });
}
