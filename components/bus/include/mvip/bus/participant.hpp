// The one typed seam between the components and DDS. Components create a
// Participant, then typed writers and readers on the topics of topics.hpp;
// each DDS stack implements the virtual factory functions once per message
// type (generated from MVIP_MESSAGE_TYPES), so component code never names a
// vendor type.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "mvip/bus/participant_config.hpp"
#include "mvip/bus/topics.hpp"

namespace mvip::bus {

struct SampleInfo {
  bool valid_data = true;             // false: an instance-state change only (e.g. disposal)
  bool disposed = false;              // instance disposed by its writer
  bool no_writers = false;            // instance has no live writer
  std::uint64_t source_timestamp_ns = 0;
};

template <class T>
struct Sample {
  T data;  // for invalid samples only the key fields are meaningful
  SampleInfo info;
};

struct ReaderStatus {
  int matched_writers = 0;
  int alive_writers = 0;                     // per liveliness QoS
  std::uint64_t samples_lost = 0;
  std::uint64_t samples_rejected = 0;        // malformed on arrival (e.g. enum out of range)
};

template <class T>
class Writer {
 public:
  virtual ~Writer() = default;
  // Throws BusError if the sample cannot be represented (a string or
  // sequence over its IDL bound) or the middleware refuses it.
  virtual void write(const T& sample) = 0;
  // Disposes the instance whose key fields `key` holds. Keyed types only.
  virtual void dispose(const T& key) = 0;
  virtual int matched_readers() const = 0;

  // Blocks until at least `count` readers matched; false on timeout.
  bool wait_for_readers(int count, std::chrono::milliseconds timeout) const;
};

template <class T>
class Reader {
 public:
  virtual ~Reader() = default;
  // Appends up to `max` samples (oldest first) to `out`; returns how many.
  virtual std::size_t take(std::vector<Sample<T>>& out, std::size_t max = 256) = 0;
  // Blocks until data is available or the timeout passes; true when data is there.
  virtual bool wait(std::chrono::nanoseconds timeout) = 0;
  // Called on a middleware thread whenever data arrives (keep it short).
  virtual void on_data_available(std::function<void()> callback) = 0;
  virtual ReaderStatus status() const = 0;

  // Convenience: takes and appends valid samples' data only.
  std::size_t take_data(std::vector<T>& out, std::size_t max = 256);

  // Blocks until at least `count` writers matched; false on timeout.
  bool wait_for_writers(int count, std::chrono::milliseconds timeout) const;

 private:
  std::vector<Sample<T>> scratch_;
};

template <class T>
struct TypeTag {};

class Participant {
 public:
  virtual ~Participant() = default;
  virtual Stack stack() const = 0;
  virtual const ParticipantConfig& config() const = 0;

  template <class T>
  std::unique_ptr<Writer<T>> create_writer(const Topic<T>& topic) {
    return make_writer(topic.spec, TypeTag<T>{});
  }
  template <class T>
  std::unique_ptr<Reader<T>> create_reader(const Topic<T>& topic) {
    return make_reader(topic.spec, TypeTag<T>{});
  }

 protected:
#define MVIP_DECLARE_ENDPOINT_FACTORIES(T, FIELDS)                                                 \
  virtual std::unique_ptr<Writer<msg::T>> make_writer(const TopicSpec&, TypeTag<msg::T>) = 0; \
  virtual std::unique_ptr<Reader<msg::T>> make_reader(const TopicSpec&, TypeTag<msg::T>) = 0;
  MVIP_MESSAGE_TYPES(MVIP_DECLARE_ENDPOINT_FACTORIES)
#undef MVIP_DECLARE_ENDPOINT_FACTORIES
};

// Creates a participant on config.stack after checking that its network
// configuration is confined (throws ConfinementError otherwise) and valid
// (BusError).
std::unique_ptr<Participant> create_participant(const ParticipantConfig& config);

}  // namespace mvip::bus

#include "mvip/bus/participant_inl.hpp"
