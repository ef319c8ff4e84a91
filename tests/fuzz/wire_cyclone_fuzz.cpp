// The Cyclone DDS side of the bus seam on received bytes: what Cyclone does
// with a sample's payload before a reader can take it (check the
// encapsulation, dds_stream_normalize_data: validate and byte-swap in place
// against the type's ops, then dds_stream_read into the idlc C type), then
// the backend's conversion to the domain type (cyclone_wire.hpp). Bad bytes
// must be refused (normalize fails, or MalformedSample, which the reader
// counts); what gets through must respect the IDL. No participant: the
// topic descriptor's ops are all the deserializer needs.
#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "cyclone_wire.hpp"
#include "wire_input.hpp"

namespace {

constexpr std::uint32_t kXcdr1 = 1, kXcdr2 = 2;  // CDR_ENC_VERSION_1/2 of dds/ddsi/q_protocol.h

struct Encapsulation {
  bool byte_swap;
  std::uint32_t xcdr_version;
};

// Cyclone's plain encodings (our types are @final): XCDR1 and XCDR2, either byte order.
std::optional<Encapsulation> plain_encoding(mvip::fuzz::Bytes cdr) {
  if (cdr.size() < 4 || cdr[0] != 0) return std::nullopt;
  switch (cdr[1]) {
    case 0x00: return Encapsulation{true, kXcdr1};
    case 0x01: return Encapsulation{false, kXcdr1};
    case 0x06: return Encapsulation{true, kXcdr2};
    case 0x07: return Encapsulation{false, kXcdr2};
    default: return std::nullopt;
  }
}

template <class Domain>
void receive(mvip::fuzz::Bytes cdr) {
  const auto encoding = plain_encoding(cdr);
  if (!encoding) return;
  const std::size_t padding = cdr[3] & 0x3u;  // options: padding the writer appended
  if (cdr.size() - 4 < padding) return;
  const auto size = static_cast<std::uint32_t>(cdr.size() - 4 - padding);
  std::vector<std::uint64_t> aligned(size / 8 + 1);  // Cyclone's buffers are 8-aligned
  char* data = reinterpret_cast<char*>(aligned.data());
  std::memcpy(data, cdr.data() + 4, size);

  const dds_topic_descriptor_t* desc = mvip::bus::cyclone::WireOf<Domain>::descriptor();
  std::uint32_t end = 0;
  if (dds_stream_normalize_data(data, &end, size, encoding->byte_swap, encoding->xcdr_version, desc->m_ops) == nullptr) {
    return;  // refused: Cyclone drops the sample
  }
  void* wire = std::calloc(1, desc->m_size);
  dds_istream_t in;
  dds_istream_init(&in, end, data, encoding->xcdr_version);
  dds_stream_read(&in, static_cast<char*>(wire), desc->m_ops);
  dds_istream_fini(&in);

  Domain sample;
  const bool malformed = mvip::fuzz::rejects_cleanly<mvip::bus::wire::MalformedSample>([&] {
    mvip::bus::cyclone::from_wire(*static_cast<const typename mvip::bus::cyclone::WireOf<Domain>::type*>(wire), sample);
  });
  dds_stream_free_sample(wire, desc->m_ops);
  std::free(wire);
  if (!malformed) mvip::fuzz::require_valid_sample(sample, "the Cyclone DDS reader");
}

}  // namespace

MVIP_FUZZ_TARGET(bytes) {
  mvip::fuzz::with_wire_input(bytes, [](auto tag, mvip::fuzz::Bytes cdr) { receive<typename decltype(tag)::type>(cdr); });
}
