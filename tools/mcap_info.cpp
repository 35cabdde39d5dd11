// rp_mcap_info FILE.mcap: what a recording holds, as `ros2 bag info` or
// `mcap info` would say it: duration, messages per channel with their
// schema, chunks and compression, attachments, metadata. Reads the whole
// file and checks its CRCs (exit 2 naming the offset if one is wrong).

#include "rigorpush/common/mcap.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  std::string file;
  CLI::App app{"describe an MCAP recording", "rp_mcap_info"};
  app.add_option("file", file, "MCAP file (rp_record writes them)")->required()->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  try {
    const rp::mcap::Reader r(file);
    rp::mcap::Statistics st;
    const auto counts = r.count_messages();
    std::uint64_t total = 0;
    for (const auto& [id, n] : counts) total += n;
    const bool stats = r.statistics(st);
    std::printf("file:        %s\nprofile:     %s\n", file.c_str(), r.profile().c_str());
    if (stats) {
      std::printf("duration:    %.3f s\nchunks:      %u\n", static_cast<double>(st.message_end_time - st.message_start_time) * 1e-9,
                  st.chunk_count);
    }
    std::printf("messages:    %llu on %zu channels\n", static_cast<unsigned long long>(total), r.channels().size());
    for (const auto& [id, c] : r.channels()) {
      const auto s = r.schemas().find(c.schema_id);
      const auto n = counts.find(id);
      std::printf("  %-28s %10llu  %s (%s / %s)\n", c.topic.c_str(),
                  static_cast<unsigned long long>(n == counts.end() ? 0 : n->second),
                  s == r.schemas().end() ? "-" : s->second.name.c_str(), c.message_encoding.c_str(),
                  s == r.schemas().end() ? "-" : s->second.encoding.c_str());
    }
    std::printf("attachments: %zu\n", r.attachments().size());
    for (const auto& a : r.attachments()) std::printf("  %-28s %10zu bytes  %s\n", a.name.c_str(), a.data.size(), a.media_type.c_str());
    std::printf("metadata:    %zu\n", r.metadata().size());
    for (const auto& [name, kv] : r.metadata()) {
      std::printf("  %s:", name.c_str());
      for (const auto& [k, v] : kv) std::printf(" %s=%s", k.c_str(), v.c_str());
      std::printf("\n");
    }
    if (stats && st.message_count != total) {
      std::fprintf(stderr, "rp_mcap_info: %s: the statistics say %llu messages, the chunks hold %llu\n", file.c_str(),
                   static_cast<unsigned long long>(st.message_count), static_cast<unsigned long long>(total));
      return 2;
    }
    return 0;
  } catch (const rp::mcap::McapError& e) {
    std::fprintf(stderr, "rp_mcap_info: %s\n", e.what());
    return 2;
  }
}
