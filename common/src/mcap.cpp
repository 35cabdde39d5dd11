#include "rigorpush/common/mcap.hpp"

#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace rp::mcap {

namespace {

constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Little-endian encoding of the spec's primitive types.
class Out {
 public:
  Out& u8(std::uint8_t v) { return raw(&v, 1); }
  Out& u16(std::uint16_t v) { return le(v, 2); }
  Out& u32(std::uint32_t v) { return le(v, 4); }
  Out& u64(std::uint64_t v) { return le(v, 8); }
  Out& str(std::string_view s) { return u32(static_cast<std::uint32_t>(s.size())).raw(s.data(), s.size()); }
  Out& bytes32(std::string_view s) { return str(s); }
  Out& bytes64(std::string_view s) { return u64(s.size()).raw(s.data(), s.size()); }
  Out& map(const KeyValues& m) {
    Out body;
    for (const auto& [k, v] : m) body.str(k).str(v);
    return bytes32(body.buf);
  }
  Out& raw(const void* p, std::size_t n) {
    buf.append(static_cast<const char*>(p), n);
    return *this;
  }
  std::string buf;

 private:
  Out& le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) buf.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    return *this;
  }
};

std::string record(Op op, const std::string& content) {
  Out o;
  o.u8(static_cast<std::uint8_t>(op)).u64(content.size()).raw(content.data(), content.size());
  return std::move(o.buf);
}

std::string schema_record(const Schema& s) {
  Out o;
  o.u16(s.id).str(s.name).str(s.encoding).bytes32(s.data);
  return record(Op::Schema, o.buf);
}

std::string channel_record(const Channel& c) {
  Out o;
  o.u16(c.id).u16(c.schema_id).str(c.topic).str(c.message_encoding).map(c.metadata);
  return record(Op::Channel, o.buf);
}

std::string statistics_record(const Statistics& st) {
  Out counts;
  for (const auto& [id, n] : st.channel_message_counts) counts.u16(id).u64(n);
  Out o;
  o.u64(st.message_count).u16(st.schema_count).u32(st.channel_count).u32(st.attachment_count);
  o.u32(st.metadata_count).u32(st.chunk_count).u64(st.message_start_time).u64(st.message_end_time);
  o.bytes32(counts.buf);
  return record(Op::Statistics, o.buf);
}

}  // namespace

namespace detail {

// Bounds-checked little-endian decoding of one record's content; a field
// that runs past it is a McapError naming the file and the offset.
class In {
 public:
  In(std::string_view s, std::uint64_t at, const std::string& path) : s_(s), at_(at), path_(path) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str() { return std::string(take(u32())); }
  std::string_view bytes64() { return take(u64()); }
  KeyValues map() {
    const std::uint64_t at = at_ + pos_;
    In in(take(u32()), at, path_);
    KeyValues m;
    while (!in.done()) {
      std::string k = in.str();
      m[k] = in.str();
    }
    return m;
  }
  std::string_view take(std::uint64_t n) {
    if (n > s_.size() - pos_) {
      throw McapError(path_ + ": offset " + std::to_string(at_ + pos_) + ": field runs past its record (" +
                      std::to_string(n) + " bytes)");
    }
    const std::string_view v = s_.substr(pos_, n);
    pos_ += n;
    return v;
  }
  std::string_view rest() { return take(s_.size() - pos_); }
  bool done() const { return pos_ == s_.size(); }
  std::size_t pos() const { return pos_; }

 private:
  std::uint64_t le(int n) {
    const std::string_view b = take(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(b[i])) << (8 * i);
    return v;
  }
  std::string_view s_;
  std::uint64_t at_;
  std::size_t pos_ = 0;
  const std::string& path_;
};

}  // namespace detail

namespace {

using detail::In;

[[noreturn]] void fail_at(const std::string& path, std::uint64_t at, const std::string& problem) {
  throw McapError(path + ": offset " + std::to_string(at) + ": " + problem);
}

// Calls f(opcode, content, offset) for each record of `bytes`, whose first
// byte is at file offset `base` (for a chunk's records: the chunk's offset,
// `what` saying so).
template <typename F>
void for_each_record(std::string_view bytes, std::uint64_t base, const std::string& path, const char* what, F f) {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::uint64_t at = base + (what[0] ? 0 : pos);
    const std::string where = what[0] ? std::string(what) + " record at " + std::to_string(pos) + ": " : "";
    if (bytes.size() - pos < 9) fail_at(path, at, where + "truncated record header");
    In head(bytes.substr(pos, 9), at, path);
    const std::uint8_t op = head.u8();
    const std::uint64_t len = head.u64();
    if (len > bytes.size() - pos - 9) fail_at(path, at, where + "record of " + std::to_string(len) + " bytes runs past its end");
    f(op, bytes.substr(pos + 9, len), at);
    pos += 9 + len;
  }
}

MessageView parse_message(std::string_view body, std::uint64_t at, const std::string& path) {
  In m(body, at, path);
  MessageView v;
  v.channel_id = m.u16();
  v.sequence = m.u32();
  v.log_time = m.u64();
  v.publish_time = m.u64();
  v.data = m.rest();
  return v;
}

}  // namespace

std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc) {
  const auto* p = static_cast<const Bytef*>(data);
  // zlib takes uInt lengths: feed a long buffer in pieces.
  while (n > 0) {
    const auto part = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    crc = static_cast<std::uint32_t>(::crc32(crc, p, part));
    p += part;
    n -= part;
  }
  return crc;
}

// ---- Writer -------------------------------------------------------------------

Writer::Writer(const std::string& path, WriterOptions options) : path_(path), options_(std::move(options)) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw McapError(path + ": cannot open for writing: " + std::strerror(errno));
  put(std::string(kMagic, sizeof kMagic));
  Out h;
  h.str(options_.profile).str(options_.library);
  put(record(Op::Header, h.buf));
}

Writer::~Writer() {
  if (closed_) return;
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
  }
}

void Writer::put(const std::string& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw McapError(path_ + ": offset " + std::to_string(offset_) + ": write failed: " + std::strerror(errno));
  }
  data_crc_ = crc32(bytes.data(), bytes.size(), data_crc_);
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  // Outside chunks, before any message that needs it: a streaming reader
  // meets every schema and channel before their first message.
  put(schema_record(s));
  schemas_.push_back(std::move(s));
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& encoding,
                                  const KeyValues& metadata) {
  if (schema_id > schemas_.size()) throw McapError(path_ + ": channel " + topic + ": no schema " + std::to_string(schema_id));
  Channel c{static_cast<std::uint16_t>(channels_.size()), schema_id, topic, encoding, metadata};
  put(channel_record(c));
  channels_.push_back(std::move(c));
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return channels_.back().id;
}

void Writer::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                   std::uint64_t publish_time, const void* data, std::size_t size) {
  if (channel_id >= channels_.size()) throw McapError(path_ + ": message on unknown channel " + std::to_string(channel_id));
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  Out o;
  o.u16(channel_id).u32(sequence).u64(log_time).u64(publish_time).raw(data, size);
  chunk_ += record(Op::Message, o.buf);
  if (stats_.message_count == 0) stats_.message_start_time = stats_.message_end_time = log_time;
  stats_.message_start_time = std::min(stats_.message_start_time, log_time);
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  std::string compressed;
  std::string compression;
  if (options_.compression == Compression::Zstd) {
    compression = "zstd";
    compressed.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), options_.zstd_level);
    if (ZSTD_isError(n)) throw McapError(path_ + ": zstd: " + ZSTD_getErrorName(n));
    compressed.resize(n);
  } else {
    compressed = chunk_;
  }
  Out c;
  c.u64(chunk_start_).u64(chunk_end_).u64(chunk_.size()).u32(crc32(chunk_.data(), chunk_.size()));
  c.str(compression).bytes64(compressed);
  const std::uint64_t chunk_offset = offset_;
  const std::string chunk_record = record(Op::Chunk, c.buf);
  put(chunk_record);
  // The chunk's message indexes follow it, one per channel it holds.
  Out offsets;
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Out entries_out;
    for (const auto& [time, at] : entries) entries_out.u64(time).u64(at);
    Out mi;
    mi.u16(channel).bytes32(entries_out.buf);
    offsets.u16(channel).u64(offset_);
    put(record(Op::MessageIndex, mi.buf));
  }
  Out ci;
  ci.u64(chunk_start_).u64(chunk_end_).u64(chunk_offset).u64(chunk_record.size()).bytes32(offsets.buf);
  ci.u64(offset_ - index_start).str(compression).u64(compressed.size()).u64(chunk_.size());
  chunk_indexes_.push_back(record(Op::ChunkIndex, ci.buf));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
}

void Writer::attach(const Attachment& a) {
  flush_chunk();  // attachments live outside chunks
  Out o;
  o.u64(a.log_time).u64(a.create_time).str(a.name).str(a.media_type).bytes64(a.data);
  o.u32(crc32(o.buf.data(), o.buf.size()));
  const std::uint64_t at = offset_;
  const std::string rec = record(Op::Attachment, o.buf);
  put(rec);
  Out idx;
  idx.u64(at).u64(rec.size()).u64(a.log_time).u64(a.create_time).u64(a.data.size()).str(a.name).str(a.media_type);
  attachment_indexes_.push_back(record(Op::AttachmentIndex, idx.buf));
  ++stats_.attachment_count;
}

void Writer::add_metadata(const std::string& name, const KeyValues& values) {
  flush_chunk();
  Out o;
  o.str(name).map(values);
  const std::uint64_t at = offset_;
  const std::string rec = record(Op::Metadata, o.buf);
  put(rec);
  Out idx;
  idx.u64(at).u64(rec.size()).str(name);
  metadata_indexes_.push_back(record(Op::MetadataIndex, idx.buf));
  ++stats_.metadata_count;
}

// The summary section (groups of records) and, in `offsets`, the summary
// offset section pointing at each group.
std::string Writer::summary(std::uint64_t summary_start, std::string& offsets) const {
  std::string out;
  auto group = [&](Op op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + out.size();
    for (const auto& r : records) out += r;
    Out so;
    so.u8(static_cast<std::uint8_t>(op)).u64(start).u64(summary_start + out.size() - start);
    offsets += record(Op::SummaryOffset, so.buf);
  };
  std::vector<std::string> schemas, channels;
  for (const auto& s : schemas_) schemas.push_back(schema_record(s));
  for (const auto& c : channels_) channels.push_back(channel_record(c));
  group(Op::Schema, schemas);
  group(Op::Channel, channels);
  group(Op::Statistics, {statistics_record(stats_)});
  group(Op::ChunkIndex, chunk_indexes_);
  group(Op::AttachmentIndex, attachment_indexes_);
  group(Op::MetadataIndex, metadata_indexes_);
  return out;
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  Out de;
  de.u32(data_crc_);
  put(record(Op::DataEnd, de.buf));
  const std::uint64_t summary_start = offset_;
  std::string offsets;
  std::string tail = summary(summary_start, offsets);
  const std::uint64_t offsets_start = summary_start + tail.size();
  tail += offsets;
  // The footer's CRC covers the summary, the offsets and the footer up to itself.
  Out footer_head;
  footer_head.u8(static_cast<std::uint8_t>(Op::Footer)).u64(20).u64(summary_start).u64(offsets_start);
  tail += footer_head.buf;
  Out crc;
  crc.u32(crc32(tail.data(), tail.size()));
  tail += crc.buf;
  tail.append(kMagic, sizeof kMagic);
  put(tail);
  if (std::fclose(file_) != 0) throw McapError(path_ + ": close failed: " + std::strerror(errno));
  file_ = nullptr;
}

// ---- Reader -------------------------------------------------------------------

Reader::Reader(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw McapError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  bytes_ = std::move(ss).str();
  scan();
}

void Reader::fail(std::uint64_t at, const std::string& problem) const { fail_at(path_, at, problem); }

void Reader::scan() {
  const std::size_t n = bytes_.size();
  if (n < 2 * sizeof kMagic || std::memcmp(bytes_.data(), kMagic, sizeof kMagic) != 0) fail(0, "not an MCAP file (bad magic)");
  if (std::memcmp(bytes_.data() + n - sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    fail(n - sizeof kMagic, "no trailing magic (the recording was cut short?)");
  }
  bool in_summary = false;
  const std::string_view records = std::string_view(bytes_).substr(sizeof kMagic, n - 2 * sizeof kMagic);
  for_each_record(records, sizeof kMagic, path_, "", [&](std::uint8_t op, std::string_view body, std::uint64_t at) {
    In in(body, at + 9, path_);
    if (op == static_cast<std::uint8_t>(Op::DataEnd)) {
      const std::uint32_t want = in.u32();
      if (want != 0 && want != crc32(bytes_.data(), at)) fail(at, "data section CRC mismatch");
      in_summary = true;
    } else if (op == static_cast<std::uint8_t>(Op::Footer)) {
      const std::uint64_t summary_start = in.u64();
      in.u64();
      const std::uint32_t want = in.u32();
      if (want != 0 && summary_start != 0 && want != crc32(bytes_.data() + summary_start, at + 9 + 16 - summary_start)) {
        fail(at, "summary CRC mismatch");
      }
    } else if (op == static_cast<std::uint8_t>(Op::Statistics) && in_summary) {
      read_statistics(in);
    } else if (!in_summary) {
      read_data_record(op, body, at);
    }
  });
}

void Reader::read_statistics(In& in) {
  stats_.message_count = in.u64();
  stats_.schema_count = in.u16();
  stats_.channel_count = in.u32();
  stats_.attachment_count = in.u32();
  stats_.metadata_count = in.u32();
  stats_.chunk_count = in.u32();
  stats_.message_start_time = in.u64();
  stats_.message_end_time = in.u64();
  In counts(in.take(in.u32()), 0, path_);
  while (!counts.done()) {
    const std::uint16_t id = counts.u16();
    stats_.channel_message_counts[id] = counts.u64();
  }
  have_stats_ = true;
}

void Reader::read_data_record(std::uint8_t op, std::string_view body, std::uint64_t at) {
  In in(body, at + 9, path_);
  switch (static_cast<Op>(op)) {
    case Op::Header:
      profile_ = in.str();
      break;
    case Op::Schema: {
      Schema s;
      s.id = in.u16();
      s.name = in.str();
      s.encoding = in.str();
      s.data = std::string(in.take(in.u32()));
      schemas_[s.id] = std::move(s);
      break;
    }
    case Op::Channel: {
      Channel c;
      c.id = in.u16();
      c.schema_id = in.u16();
      c.topic = in.str();
      c.message_encoding = in.str();
      c.metadata = in.map();
      channels_[c.id] = std::move(c);
      break;
    }
    case Op::Message:
      data_records_.emplace_back(at, at + 9 + body.size());
      break;
    case Op::Chunk:
      read_chunk(body, at, nullptr);  // checks it, registers its schemas and channels
      data_records_.emplace_back(at, at + 9 + body.size());
      break;
    case Op::Attachment: {
      Attachment a;
      a.log_time = in.u64();
      a.create_time = in.u64();
      a.name = in.str();
      a.media_type = in.str();
      a.data = std::string(in.bytes64());
      const std::size_t covered = in.pos();
      const std::uint32_t want = in.u32();
      if (want != 0 && want != crc32(body.data(), covered)) fail(at, "attachment " + a.name + ": CRC mismatch");
      attachments_.push_back(std::move(a));
      break;
    }
    case Op::Metadata: {
      std::string name = in.str();
      metadata_.emplace_back(std::move(name), in.map());
      break;
    }
    default:
      break;  // indexes and unknown records: skipped, as the spec allows
  }
}

// The chunk's records, decompressed. Without `f`: checks the CRC and
// registers the schemas and channels it holds; with `f`: its messages.
void Reader::read_chunk(std::string_view body, std::uint64_t at, const std::function<void(const MessageView&)>* f) const {
  In in(body, at + 9, path_);
  in.u64();
  in.u64();
  const std::uint64_t size = in.u64();
  const std::uint32_t want = in.u32();
  const std::string compression = in.str();
  const std::string_view stored = in.bytes64();
  std::string plain;
  if (compression.empty()) {
    plain = std::string(stored);
  } else if (compression == "zstd") {
    plain.resize(size);
    const std::size_t got = ZSTD_decompress(plain.data(), size, stored.data(), stored.size());
    if (ZSTD_isError(got) || got != size) fail(at, "chunk does not decompress to its " + std::to_string(size) + " bytes");
  } else {
    fail(at, "chunk compression \"" + compression + "\" is not supported (zstd or none)");
  }
  if (plain.size() != size) fail(at, "chunk holds " + std::to_string(plain.size()) + " bytes, says " + std::to_string(size));
  if (!f && want != 0 && want != crc32(plain.data(), plain.size())) fail(at, "chunk CRC mismatch");
  for_each_record(plain, at, path_, "chunk", [&](std::uint8_t op, std::string_view rec, std::uint64_t) {
    if (op == static_cast<std::uint8_t>(Op::Message) && f) {
      (*f)(parse_message(rec, at, path_));
    } else if (!f && (op == static_cast<std::uint8_t>(Op::Schema) || op == static_cast<std::uint8_t>(Op::Channel))) {
      const_cast<Reader*>(this)->read_data_record(op, rec, at);
    }
  });
}

void Reader::for_each_message(const std::function<void(const MessageView&)>& f) const {
  for (const auto& [at, end] : data_records_) {
    const std::string_view body = std::string_view(bytes_).substr(at + 9, end - at - 9);
    if (static_cast<std::uint8_t>(bytes_[at]) == static_cast<std::uint8_t>(Op::Chunk)) {
      read_chunk(body, at, &f);
    } else {
      f(parse_message(body, at, path_));
    }
  }
}

std::map<std::uint16_t, std::uint64_t> Reader::count_messages() const {
  std::map<std::uint16_t, std::uint64_t> counts;
  for_each_message([&counts](const MessageView& m) { ++counts[m.channel_id]; });
  return counts;
}

bool Reader::statistics(Statistics& out) const {
  if (have_stats_) out = stats_;
  return have_stats_;
}

const Channel* Reader::channel(const std::string& topic) const {
  for (const auto& [id, c] : channels_) {
    if (c.topic == topic) return &c;
  }
  return nullptr;
}

}  // namespace rp::mcap
