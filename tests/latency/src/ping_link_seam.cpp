// The ping-pong on our bus seam: Writer/Reader<msg::CoilCurrents> with the
// loop's QoS profile, created through bus::create_participant.
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"
#include "ping_link.hpp"

namespace mvip::latency {

namespace {

constexpr bus::Topic<msg::CoilCurrents> kPing{{kPingTopic, "mvip::CoilCurrents", bus::QosProfile::kControlLoop}};
constexpr bus::Topic<msg::CoilCurrents> kPong{{kPongTopic, "mvip::CoilCurrents", bus::QosProfile::kControlLoop}};

class SeamLink final : public PingLink {
 public:
  SeamLink(const bus::ParticipantConfig& config, Role role)
      : participant_(bus::create_participant(config)),
        writer_(participant_->create_writer(role == Role::kPinger ? kPing : kPong)),
        reader_(participant_->create_reader(role == Role::kPinger ? kPong : kPing)) {
    received_.reserve(256);
  }

  bool wait_for_peer(std::chrono::milliseconds timeout) override {
    return writer_->wait_for_readers(1, timeout) && reader_->wait_for_writers(1, timeout);
  }

  void send(const Ping& ping) override {
    sample_.seq = ping.seq;
    sample_.stamp_ns = ping.stamp_ns;
    writer_->write(sample_);
  }

  std::optional<Ping> receive(std::chrono::nanoseconds timeout) override {
    if (received_.empty() && reader_->wait(timeout)) reader_->take_data(received_);
    if (received_.empty()) return std::nullopt;
    const Ping ping{received_.front().seq, received_.front().stamp_ns};
    received_.erase(received_.begin());
    return ping;
  }

 private:
  std::unique_ptr<bus::Participant> participant_;
  std::unique_ptr<bus::Writer<msg::CoilCurrents>> writer_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> reader_;
  msg::CoilCurrents sample_;
  std::vector<msg::CoilCurrents> received_;  // taken, not yet handed out (keep-last 1: rarely more than one)
};

}  // namespace

std::unique_ptr<PingLink> make_seam_link(const bus::ParticipantConfig& config, Role role) {
  return std::make_unique<SeamLink>(config, role);
}

std::unique_ptr<PingLink> make_link(const bus::ParticipantConfig& config, Layer layer, Role role) {
  if (layer == Layer::kSeam) return make_seam_link(config, role);
  return config.stack == bus::Stack::kFastDds ? make_bare_fastdds_link(config, role)
                                              : make_bare_cyclone_link(config, role);
}

}  // namespace mvip::latency
