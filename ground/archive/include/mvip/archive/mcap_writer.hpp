// Writes an MCAP file (https://mcap.dev/spec, version 0): the container that
// Foxglove, PlotJuggler and the mcap tools open. Messages go into
// uncompressed chunks of about `chunk_bytes`, each followed by its message
// indexes; the summary repeats schemas and channels and holds statistics,
// chunk indexes and summary offsets, so readers can seek by time and
// channel. CRCs (zlib's CRC-32, the one MCAP specifies) cover every chunk,
// the data section and the summary. No MCAP library is packaged in Debian;
// the format is small and a test reads the output with the reference reader.
#pragma once

#include <cstdint>
#include <fstream>
#include <map>
#include <initializer_list>
#include <span>
#include <string_view>
#include <string>
#include <vector>

namespace mvip::archive {

class McapWriter {
 public:
  // Creates (truncates) `path` and writes the magic and the header; throws
  // ArchiveError naming the file when it cannot.
  McapWriter(const std::string& path, const std::string& library, std::size_t chunk_bytes = 1 << 20);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);
  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                     std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
  // Flushes the open chunk, writes data end, summary and footer. Throws
  // ArchiveError when the file could not be written completely.
  void close();

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, records_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void flush_chunk();
  void write_bytes(std::string_view bytes);
  void emit(std::uint8_t opcode, std::initializer_list<std::string_view> content);
  void write_summary();

  std::string path_;
  std::ofstream out_;
  std::uint64_t written_ = 0;  // bytes so far: the next record's file offset
  std::uint32_t crc_ = 0;      // running CRC-32 of the current section
  std::size_t chunk_bytes_;
  bool closed_ = false;

  std::vector<std::string> schema_records_, channel_records_;  // contents, for the summary
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t messages_ = 0, first_time_ = UINT64_MAX, last_time_ = 0;

  std::string chunk_;  // message records of the open chunk
  std::uint64_t chunk_start_ = UINT64_MAX, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // time, offset
  std::vector<ChunkIndex> chunks_;
};

}  // namespace mvip::archive
