// MCAP records as the spec lays them out: opcode (1 byte), content length
// (uint64 LE), content; strings and byte arrays uint32-length-prefixed, maps
// uint32-byte-length-prefixed.
#include "mvip/archive/mcap_writer.hpp"

#include <zlib.h>

#include "mvip/archive/sqlite.hpp"

namespace mvip::archive {
namespace {

enum Opcode : std::uint8_t {
  kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
  kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};
constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

template <class T>
void put(std::string& b, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
}
void put_string(std::string& b, const std::string& s) {
  put<std::uint32_t>(b, static_cast<std::uint32_t>(s.size()));
  b += s;
}
template <class K, class V>
void put_map(std::string& b, const std::map<K, V>& m) {
  std::string entries;
  for (const auto& [k, v] : m) {
    if constexpr (std::is_same_v<K, std::string>) put_string(entries, k); else put<K>(entries, k);
    if constexpr (std::is_same_v<V, std::string>) put_string(entries, v); else put<V>(entries, v);
  }
  put<std::uint32_t>(b, static_cast<std::uint32_t>(entries.size()));
  b += entries;
}
std::uint32_t crc32_of(std::uint32_t crc, const char* data, std::size_t n) {
  return static_cast<std::uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(data), static_cast<uInt>(n)));
}

}  // namespace

McapWriter::McapWriter(const std::string& path, const std::string& library, std::size_t chunk_bytes)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc), chunk_bytes_(chunk_bytes) {
  if (!out_) throw ArchiveError(path + ": cannot create the MCAP file");
  write_bytes({kMagic, sizeof kMagic});
  std::string header;
  put_string(header, "");  // no profile: the schemas say what the bytes are
  put_string(header, library);
  emit(kHeader, {header});
}

McapWriter::~McapWriter() {
  if (!closed_) {
    try {
      close();
    } catch (...) {  // a destructor must not throw; close() reports to callers that call it
    }
  }
}

void McapWriter::write_bytes(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  crc_ = crc32_of(crc_, bytes.data(), bytes.size());
  written_ += bytes.size();
}

// The record's content may come in parts (a chunk's fields, then its
// records): written as they are, never joined into one copy.
void McapWriter::emit(std::uint8_t opcode, std::initializer_list<std::string_view> content) {
  std::uint64_t size = 0;
  for (auto part : content) size += part.size();
  std::string head(1, static_cast<char>(opcode));
  put<std::uint64_t>(head, size);
  write_bytes(head);
  for (auto part : content) write_bytes(part);
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0 means "no schema"
  std::string c;
  put<std::uint16_t>(c, id);
  put_string(c, name);
  put_string(c, encoding);
  put_string(c, data);
  emit(kSchema, {c});
  schema_records_.push_back(c);
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  std::string c;
  put<std::uint16_t>(c, id);
  put<std::uint16_t>(c, schema_id);
  put_string(c, topic);
  put_string(c, message_encoding);
  put_map(c, metadata);
  emit(kChannel, {c});
  channel_records_.push_back(c);
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                               std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  if (!channel_counts_.count(channel_id)) throw ArchiveError(path_ + ": message on unknown MCAP channel");
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  chunk_.push_back(static_cast<char>(kMessage));
  put<std::uint64_t>(chunk_, 2 + 4 + 8 + 8 + data.size());
  put<std::uint16_t>(chunk_, channel_id);
  put<std::uint32_t>(chunk_, sequence);
  put<std::uint64_t>(chunk_, log_time_ns);
  put<std::uint64_t>(chunk_, publish_time_ns);
  chunk_.append(reinterpret_cast<const char*>(data.data()), data.size());
  chunk_start_ = std::min(chunk_start_, log_time_ns);
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  ++channel_counts_[channel_id];
  ++messages_;
  first_time_ = std::min(first_time_, log_time_ns);
  last_time_ = std::max(last_time_, log_time_ns);
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex ix{chunk_start_, chunk_end_, written_, 0, 0, chunk_.size(), {}};
  std::string c;
  put<std::uint64_t>(c, chunk_start_);
  put<std::uint64_t>(c, chunk_end_);
  put<std::uint64_t>(c, chunk_.size());
  put<std::uint32_t>(c, crc32_of(0, chunk_.data(), chunk_.size()));
  put_string(c, "");  // uncompressed: export speed over size; mcap tools can recompress
  put<std::uint64_t>(c, chunk_.size());
  emit(kChunk, {c, chunk_});
  ix.length = written_ - ix.offset;
  const std::uint64_t indexes_start = written_;
  for (const auto& [channel, entries] : chunk_index_) {
    ix.index_offsets[channel] = written_;
    std::string m;
    put<std::uint16_t>(m, channel);
    put<std::uint32_t>(m, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      put<std::uint64_t>(m, time);
      put<std::uint64_t>(m, offset);
    }
    emit(kMessageIndex, {m});
  }
  ix.index_length = written_ - indexes_start;
  chunks_.push_back(std::move(ix));
  chunk_.clear();
  chunk_index_.clear();
  chunk_start_ = UINT64_MAX;
  chunk_end_ = 0;
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  std::string data_end;
  put<std::uint32_t>(data_end, crc_);
  emit(kDataEnd, {data_end});
  write_summary();
  write_bytes({kMagic, sizeof kMagic});
  out_.close();
  if (!out_) throw ArchiveError(path_ + ": writing the MCAP file failed (disk full?)");
}

void McapWriter::write_summary() {
  const std::uint64_t summary_start = written_;
  crc_ = 0;
  struct Group {
    std::uint8_t opcode;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](std::uint8_t opcode, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const std::uint64_t start = written_;
    for (const auto& c : contents) emit(opcode, {c});
    groups.push_back({opcode, start, written_ - start});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  std::string stats;
  put<std::uint64_t>(stats, messages_);
  put<std::uint16_t>(stats, static_cast<std::uint16_t>(schema_records_.size()));
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(channel_records_.size()));
  put<std::uint32_t>(stats, 0);  // attachments
  put<std::uint32_t>(stats, 0);  // metadata
  put<std::uint32_t>(stats, static_cast<std::uint32_t>(chunks_.size()));
  put<std::uint64_t>(stats, messages_ ? first_time_ : 0);
  put<std::uint64_t>(stats, messages_ ? last_time_ : 0);
  put_map(stats, channel_counts_);
  group(kStatistics, {stats});
  std::vector<std::string> indexes;
  for (const auto& ix : chunks_) {
    std::string c;
    put<std::uint64_t>(c, ix.start_time);
    put<std::uint64_t>(c, ix.end_time);
    put<std::uint64_t>(c, ix.offset);
    put<std::uint64_t>(c, ix.length);
    put_map(c, ix.index_offsets);
    put<std::uint64_t>(c, ix.index_length);
    put_string(c, "");
    put<std::uint64_t>(c, ix.records_size);  // compressed size: uncompressed chunks
    put<std::uint64_t>(c, ix.records_size);
    indexes.push_back(std::move(c));
  }
  group(kChunkIndex, indexes);
  const std::uint64_t offsets_start = written_;
  for (const auto& g : groups) {
    std::string c;
    put<std::uint8_t>(c, g.opcode);
    put<std::uint64_t>(c, g.start);
    put<std::uint64_t>(c, g.length);
    emit(kSummaryOffset, {c});
  }
  // The summary CRC covers the footer's own opcode, length and two offsets.
  std::string footer;
  put<std::uint64_t>(footer, summary_start);
  put<std::uint64_t>(footer, offsets_start);
  std::string head(1, static_cast<char>(kFooter));
  put<std::uint64_t>(head, footer.size() + 4);
  head += footer;
  const std::uint32_t crc = crc32_of(crc_, head.data(), head.size());
  put<std::uint32_t>(footer, crc);
  emit(kFooter, {footer});
}

}  // namespace mvip::archive
