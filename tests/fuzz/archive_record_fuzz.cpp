// One archived record (ground/archive): the DDS-free XCDR1 decoder the
// archive tools read every sample with (bus/cdr.hpp), then the field text
// of export and diff. Bad bytes give a CdrError; a record it accepts
// decodes again, from its own encoding, to the same fields.
#include "mvip/archive/field_text.hpp"
#include "wire_input.hpp"

namespace {

template <class T>
void read_record(mvip::fuzz::Bytes cdr) {
  namespace cdr_codec = mvip::bus::cdr;
  T sample;
  if (mvip::fuzz::rejects_cleanly<cdr_codec::CdrError>([&] { cdr_codec::deserialize_into(cdr, sample); })) return;
  mvip::fuzz::require_valid_sample(sample, "the archive's CDR decoder");
  const auto fields = mvip::archive::flatten(sample);
  (void)mvip::archive::to_json(sample).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  T again;
  mvip::fuzz::must_not_throw([&] { cdr_codec::deserialize_into(cdr_codec::serialize(sample), again); });
  if (mvip::archive::flatten(again) != fields) {
    mvip::fuzz::fail(std::string("a ") + cdr_codec::kTypeName<T> + " changed on its way through the codec");
  }
}

}  // namespace

MVIP_FUZZ_TARGET(bytes) {
  mvip::fuzz::with_wire_input(bytes, [](auto tag, mvip::fuzz::Bytes cdr) { read_record<typename decltype(tag)::type>(cdr); });
}
