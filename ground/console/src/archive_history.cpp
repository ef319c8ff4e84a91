#include "mvip/ground/archive_history.hpp"

#include "mvip/archive/archive_reader.hpp"
#include "mvip/bus/cdr.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::ground {

std::vector<msg::CommandAck> acks_from_archive(const std::string& path) {
  archive::ArchiveReader reader(path);
  std::vector<msg::CommandAck> acks;
  const auto* topic = reader.topic(bus::topics::kCommandAck.spec.name);
  if (topic == nullptr) return acks;  // recorded without the ack topic: no commands
  auto filter = archive::SampleFilter::of_topic(topic->id);
  filter.order = archive::SampleFilter::Order::kByReceiveTime;
  reader.for_each(filter, [&](const archive::StoredSample& s) {
    try {
      acks.push_back(bus::cdr::deserialize<msg::CommandAck>(s.cdr));
    } catch (const std::exception& e) {
      throw archive::ArchiveError(path + ": command_ack sample " + std::to_string(s.id) + ": " + e.what());
    }
    return true;
  });
  return acks;
}

}  // namespace mvip::ground
