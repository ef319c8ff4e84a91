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

constexpr std::uint32_t kXcdr1 = 1;  // CDR_ENC_VERSION_1 of dds/ddsi/q_protocol.h

struct Encapsulation {
  bool byte_swap;
  std::uint32_t xcdr_version;
};

// What our writers send (every type is @final): XCDR1, either byte order.
// Not XCDR2, although Cyclone 0.10.2 accepts it from a peer, because the
// library itself mishandles it (docs/security.md "Fuzzing",
// regressions/wire_cyclone), a defect of the library, not of our code:
// - big endian (0x0006): it writes past a payload that ends inside a field
//   (it swaps the field in place before checking that it fits, by up to the
//   length of a sequence), and then refuses it;
// - little endian (0x0007): dds_stream_normalize_data accepted a
//   CalibrationResult whose residual_history claims 127 doubles with room
//   for 64, and dds_stream_read then copied 1016 bytes from past the end of
//   the buffer.
// Left out, so that the fuzzer looks for ours.
std::optional<Encapsulation> plain_encoding(mvip::fuzz::Bytes cdr) {
  if (cdr.size() < 4 || cdr[0] != 0) return std::nullopt;
  switch (cdr[1]) {
    case 0x00: return Encapsulation{true, kXcdr1};
    case 0x01: return Encapsulation{false, kXcdr1};
    default: return std::nullopt;
  }
}

// libddsc is not instrumented, so ASan sees none of its stores: every
// buffer Cyclone writes into ends in a guard zone that must stay intact.
constexpr std::size_t kGuard = 64;
constexpr unsigned char kGuardByte = 0xA5;

struct Guarded {
  std::vector<std::uint64_t> words;  // 8-aligned, as Cyclone's buffers are
  std::size_t size;
  explicit Guarded(std::size_t n) : words((n + kGuard) / 8 + 1), size(n) {
    std::memset(words.data(), 0, n);
    std::memset(bytes() + n, kGuardByte, words.size() * 8 - n);
  }
  char* bytes() { return reinterpret_cast<char*>(words.data()); }
  void require_intact(const char* what) {
    for (std::size_t i = size; i < words.size() * 8; ++i) {
      if (static_cast<unsigned char>(bytes()[i]) != kGuardByte) {
        mvip::fuzz::fail(std::string(what) + " wrote past its buffer, at byte " + std::to_string(i) + " of " +
                         std::to_string(size));
      }
    }
  }
};

template <class Domain>
void receive(mvip::fuzz::Bytes cdr) {
  const auto encoding = plain_encoding(cdr);
  if (!encoding) return;
  const std::size_t padding = cdr[3] & 0x3u;  // options: padding the writer appended
  if (cdr.size() - 4 < padding) return;
  const auto size = static_cast<std::uint32_t>(cdr.size() - 4 - padding);
  Guarded data(size);
  std::memcpy(data.bytes(), cdr.data() + 4, size);

  const dds_topic_descriptor_t* desc = mvip::bus::cyclone::WireOf<Domain>::descriptor();
  std::uint32_t end = 0;
  const bool normalized =
      dds_stream_normalize_data(data.bytes(), &end, size, encoding->byte_swap, encoding->xcdr_version, desc->m_ops) != nullptr;
  data.require_intact("dds_stream_normalize_data");
  if (!normalized) return;  // refused: Cyclone drops the sample
  Guarded wire(desc->m_size);
  dds_istream_t in;
  dds_istream_init(&in, end, data.bytes(), encoding->xcdr_version);
  dds_stream_read(&in, wire.bytes(), desc->m_ops);
  dds_istream_fini(&in);
  wire.require_intact("dds_stream_read");

  Domain sample;
  const bool malformed = mvip::fuzz::rejects_cleanly<mvip::bus::wire::MalformedSample>([&] {
    mvip::bus::cyclone::from_wire(*reinterpret_cast<const typename mvip::bus::cyclone::WireOf<Domain>::type*>(wire.bytes()),
                                  sample);
  });
  dds_stream_free_sample(wire.bytes(), desc->m_ops);
  if (!malformed) mvip::fuzz::require_valid_sample(sample, "the Cyclone DDS reader");
}

}  // namespace

MVIP_FUZZ_TARGET(bytes) {
  mvip::fuzz::with_wire_input(bytes, [](auto tag, mvip::fuzz::Bytes cdr) { receive<typename decltype(tag)::type>(cdr); });
}
