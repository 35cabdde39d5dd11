#include "rigorpush/common/mcap.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

namespace {

using namespace rp::mcap;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rp_mcap_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::uint64_t le64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

// Writes 2 channels x n messages with small chunks, an attachment and metadata.
void write_sample(const std::string& path, Compression c, int n, std::size_t chunk_size = 256) {
  WriterOptions o;
  o.compression = c;
  o.chunk_size = chunk_size;
  o.profile = "test";
  Writer w(path, o);
  const auto s = w.add_schema("rp::msg::World", "omgidl", "struct World { uint32 step; };");
  const auto a = w.add_channel(s, "rp/world", "cdr", {{"qos", "lockstep"}});
  const auto b = w.add_channel(0, "/scene", "json");
  for (int i = 0; i < n; ++i) {
    const std::string pa = "payload-a-" + std::to_string(i), pb = "{\"i\":" + std::to_string(i) + "}";
    w.write(a, static_cast<std::uint32_t>(i), 1000 + 10 * static_cast<std::uint64_t>(i), 999, pa.data(), pa.size());
    w.write(b, static_cast<std::uint32_t>(i), 1005 + 10 * static_cast<std::uint64_t>(i), 999, pb.data(), pb.size());
  }
  w.attach({5, 6, "scenario.yaml", "application/yaml", "name: x\n"});
  w.add_metadata("run", {{"robots", "3"}, {"seed", "1"}});
  w.close();
}

TEST(Mcap, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("6789", 4, crc32("12345", 5)), 0xCBF43926u);  // continues
}

TEST(Mcap, MessagesComeBackInOrderWithTheirFields) {
  for (Compression c : {Compression::Zstd, Compression::None}) {
    const std::string path = temp_path("order");
    write_sample(path, c, 50);
    Reader r(path);
    EXPECT_EQ(r.profile(), "test");
    ASSERT_EQ(r.channels().size(), 2u);
    ASSERT_NE(r.channel("rp/world"), nullptr);
    EXPECT_EQ(r.channel("rp/world")->metadata.at("qos"), "lockstep");
    EXPECT_EQ(r.schemas().at(r.channel("rp/world")->schema_id).encoding, "omgidl");
    int i = 0;
    r.for_each_message([&](const MessageView& m) {
      const int k = i / 2;
      EXPECT_EQ(m.channel_id, i % 2);
      EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(k));
      EXPECT_EQ(m.log_time, 1000u + 10u * k + (i % 2 ? 5u : 0u));
      EXPECT_EQ(m.publish_time, 999u);
      EXPECT_EQ(std::string(m.data), i % 2 ? "{\"i\":" + std::to_string(k) + "}" : "payload-a-" + std::to_string(k));
      ++i;
    });
    EXPECT_EQ(i, 100);
    std::remove(path.c_str());
  }
}

TEST(Mcap, SmallChunksSplitTheMessagesAndTheStatisticsCountThem) {
  const std::string path = temp_path("stats");
  write_sample(path, Compression::Zstd, 50, 256);
  Reader r(path);
  Statistics st;
  ASSERT_TRUE(r.statistics(st));
  EXPECT_EQ(st.message_count, 100u);
  EXPECT_GT(st.chunk_count, 5u);  // ~1.8 kB of records in 256-byte chunks
  EXPECT_EQ(st.schema_count, 1);
  EXPECT_EQ(st.channel_count, 2u);
  EXPECT_EQ(st.attachment_count, 1u);
  EXPECT_EQ(st.metadata_count, 1u);
  EXPECT_EQ(st.message_start_time, 1000u);
  EXPECT_EQ(st.message_end_time, 1005u + 490u);
  EXPECT_EQ(st.channel_message_counts.at(0), 50u);
  EXPECT_EQ(r.count_messages(), st.channel_message_counts);
  ASSERT_EQ(r.attachments().size(), 1u);
  EXPECT_EQ(r.attachments()[0].data, "name: x\n");
  ASSERT_EQ(r.metadata().size(), 1u);
  EXPECT_EQ(r.metadata()[0].second.at("robots"), "3");
  std::remove(path.c_str());
}

// The footer points at the summary offsets; each offset names a group whose
// records all carry the group's opcode, and the groups tile the summary.
TEST(Mcap, SummaryOffsetsPointAtTheirGroups) {
  const std::string path = temp_path("offsets");
  write_sample(path, Compression::Zstd, 20, 128);
  const std::string f = slurp(path);
  const std::size_t footer = f.size() - 8 - 29;
  ASSERT_EQ(static_cast<unsigned char>(f[footer]), 0x02);
  const std::uint64_t summary_start = le64(f, footer + 9), offsets_start = le64(f, footer + 17);
  ASSERT_GT(offsets_start, summary_start);
  ASSERT_EQ(static_cast<unsigned char>(f[summary_start - 13]), 0x0F);  // DataEnd just before
  std::uint64_t at = offsets_start, expect_start = summary_start;
  std::set<int> groups;
  while (at < footer) {
    ASSERT_EQ(static_cast<unsigned char>(f[at]), 0x0E);
    const int op = static_cast<unsigned char>(f[at + 9]);
    const std::uint64_t start = le64(f, at + 10), length = le64(f, at + 18);
    EXPECT_EQ(start, expect_start);
    for (std::uint64_t p = start; p < start + length; p += 9 + le64(f, p + 1)) {
      EXPECT_EQ(static_cast<unsigned char>(f[p]), op) << "group " << op << " at " << p;
    }
    expect_start = start + length;
    groups.insert(op);
    at += 9 + le64(f, at + 1);
  }
  EXPECT_EQ(expect_start, offsets_start);
  EXPECT_EQ(groups, (std::set<int>{0x03, 0x04, 0x08, 0x0A, 0x0B, 0x0D}));
  std::remove(path.c_str());
}

// Chunk indexes give the chunks' offsets and lengths, and the message index
// offsets of each chunk point at MessageIndex records.
TEST(Mcap, ChunkIndexesPointAtChunksAndTheirMessageIndexes) {
  const std::string path = temp_path("chunks");
  write_sample(path, Compression::None, 20, 128);
  const std::string f = slurp(path);
  const std::size_t footer = f.size() - 8 - 29;
  const std::uint64_t summary_start = le64(f, footer + 9), offsets_start = le64(f, footer + 17);
  int chunks = 0;
  for (std::uint64_t p = summary_start; p < offsets_start; p += 9 + le64(f, p + 1)) {
    if (static_cast<unsigned char>(f[p]) != 0x08) continue;
    const std::uint64_t chunk_at = le64(f, p + 9 + 16), chunk_len = le64(f, p + 9 + 24);
    EXPECT_EQ(static_cast<unsigned char>(f[chunk_at]), 0x06);
    EXPECT_EQ(chunk_len, 9 + le64(f, chunk_at + 1));
    const std::uint32_t map_len = static_cast<std::uint32_t>(le64(f, p + 9 + 32) & 0xFFFFFFFFu);
    for (std::uint64_t q = p + 9 + 36; q < p + 9 + 36 + map_len; q += 10) {
      EXPECT_EQ(static_cast<unsigned char>(f[le64(f, q + 2)]), 0x07);
    }
    ++chunks;
  }
  EXPECT_GT(chunks, 3);
  std::remove(path.c_str());
}

TEST(Mcap, ACorruptedChunkIsRefusedNamingTheOffset) {
  const std::string path = temp_path("corrupt");
  write_sample(path, Compression::None, 20, 100000);
  std::string f = slurp(path);
  const std::size_t at = f.find("payload-a-7");
  ASSERT_NE(at, std::string::npos);
  f[at] = 'P';
  std::ofstream(path, std::ios::binary) << f;
  try {
    Reader r(path);
    FAIL() << "a corrupted chunk was read";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC mismatch"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Mcap, ACutShortFileAndANonMcapFileAreRefused) {
  const std::string path = temp_path("short");
  write_sample(path, Compression::Zstd, 20);
  const std::string f = slurp(path);
  std::ofstream(path, std::ios::binary) << f.substr(0, f.size() / 2);
  EXPECT_THROW(Reader{path}, McapError);
  std::ofstream(path, std::ios::binary) << "name: not an mcap file\n";
  try {
    Reader r(path);
    FAIL();
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("bad magic"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(Reader{path}, McapError);  // missing
}

TEST(Mcap, AnEmptyRecordingIsStillAValidFile) {
  const std::string path = temp_path("empty");
  { Writer w(path); }
  Reader r(path);
  Statistics st;
  ASSERT_TRUE(r.statistics(st));
  EXPECT_EQ(st.message_count, 0u);
  EXPECT_TRUE(r.count_messages().empty());
  std::remove(path.c_str());
}

}  // namespace
