#pragma once
// A small MCAP (https://mcap.dev/spec, major version 0) writer and reader.
// No MCAP library is packaged in Debian 12; the format is a short spec.
//
// The writer puts messages into chunks (zstd-compressed, or uncompressed),
// each followed by its message indexes, and closes the file with a summary
// section (schemas, channels, statistics, chunk / attachment / metadata
// indexes), summary offsets and a footer with CRCs, so that indexed readers
// (Foxglove, the mcap CLI, @mcap/core) seek without scanning.
//
// The reader reads any file of this major version record by record (chunks
// decompressed and CRC-checked); it is what rp_replay and rp_view use.
//
// Times are nanoseconds (any epoch; ours: since the Unix epoch).

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rp::mcap {

/// A malformed file or a failed write: what() is one line naming the file,
/// the byte offset where it matters, and the problem.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Compression { None, Zstd };

/// Record opcodes of the spec.
enum class Op : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

using KeyValues = std::map<std::string, std::string>;

struct Schema {
  std::uint16_t id = 0;
  std::string name;      ///< e.g. "rp::msg::World"
  std::string encoding;  ///< e.g. "omgidl", "jsonschema"
  std::string data;      ///< the schema text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  ///< e.g. "cdr", "json"
  KeyValues metadata;
};

struct Attachment {
  std::uint64_t log_time = 0;     ///< ns
  std::uint64_t create_time = 0;  ///< ns
  std::string name;
  std::string media_type;
  std::string data;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;  ///< ns, earliest log time
  std::uint64_t message_end_time = 0;    ///< ns, latest log time
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

/// CRC-32 (ISO-HDLC, as zlib) of `n` bytes, continuing from `crc`.
std::uint32_t crc32(const void* data, std::size_t n, std::uint32_t crc = 0);

struct WriterOptions {
  Compression compression = Compression::Zstd;
  std::size_t chunk_size = 1 << 20;  ///< bytes of uncompressed records that close a chunk
  int zstd_level = 3;
  std::string profile;  ///< the Header's profile ("" = none)
  std::string library = "rigorpush";
};

/// Writes one MCAP file. Not thread-safe: one thread writes.
class Writer {
 public:
  /// Opens (truncates) `path` and writes the magic and the Header.
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer();  ///< closes if close() was not called (errors then only logged to stderr)
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Returns the new schema's id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Returns the new channel's id (from 0). schema_id 0: no schema.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const KeyValues& metadata = {});
  /// Appends one message to the open chunk (closing it when full).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
             const void* data, std::size_t size);
  void attach(const Attachment& a);
  void add_metadata(const std::string& name, const KeyValues& values);
  /// Flushes the last chunk and writes DataEnd, the summary and the footer.
  void close();

  const Statistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  void put(const std::string& bytes);  ///< into the data section, counting offset and CRC
  void flush_chunk();
  std::string summary(std::uint64_t summary_start, std::string& offsets) const;

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics stats_;
  // The open chunk.
  std::string chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<std::string> chunk_indexes_;       ///< ChunkIndex records, encoded
  std::vector<std::string> attachment_indexes_;  ///< AttachmentIndex records, encoded
  std::vector<std::string> metadata_indexes_;    ///< MetadataIndex records, encoded
  bool closed_ = false;
};

/// One message as read: `data` points into the reader's buffers, valid
/// during the callback.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::string_view data;
};

/// Reads a whole MCAP file into memory and checks it: magic, record
/// framing, every chunk's CRC, every attachment's CRC, the data-section CRC
/// and the summary CRC where the writer set them.
namespace detail {
class In;
}

class Reader {
 public:
  explicit Reader(const std::string& path);

  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::vector<Attachment>& attachments() const { return attachments_; }
  const std::vector<std::pair<std::string, KeyValues>>& metadata() const { return metadata_; }
  /// The summary's Statistics record; false if the file has none.
  bool statistics(Statistics& out) const;
  const std::string& profile() const { return profile_; }
  /// The channel of `topic`, or nullptr.
  const Channel* channel(const std::string& topic) const;

  /// Calls `f` for every message in file order (the order they were
  /// written, which for our recorder is log-time order).
  void for_each_message(const std::function<void(const MessageView&)>& f) const;
  /// Messages counted per channel by reading them.
  std::map<std::uint16_t, std::uint64_t> count_messages() const;

 private:
  void scan();
  void read_data_record(std::uint8_t op, std::string_view body, std::uint64_t at);
  void read_statistics(detail::In& in);
  void read_chunk(std::string_view body, std::uint64_t at, const std::function<void(const MessageView&)>* f) const;
  [[noreturn]] void fail(std::uint64_t at, const std::string& problem) const;

  std::string path_;
  std::string bytes_;
  std::string profile_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::vector<Attachment> attachments_;
  std::vector<std::pair<std::string, KeyValues>> metadata_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> data_records_;  ///< (offset, end) of chunks and messages
  Statistics stats_;
  bool have_stats_ = false;
};

}  // namespace rp::mcap
