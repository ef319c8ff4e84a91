// The writer and reader sides of interop_peer, for one message type.
// Every wait is bounded by the run's deadline.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>

#include "fixtures.hpp"
#include "matcher.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::interop {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct PeerOptions {
  bus::Stack stack = bus::Stack::kFastDds;
  bool writer = true;
  Case kase = Case::kValues;
  DisposeCheck dispose_check = DisposeCheck::kStrict;
  bool demo = false;             // print every sample received
  double linger_s = 0.0;         // keep the participant after a reader's success
  std::string sync_dir;          // match handshake between reader and writer (see below)
  Clock::time_point deadline;    // everything ends before this
};

// Shared by the per-type threads of one process.
struct PeerContext {
  std::mutex mutex;  // serialises endpoint creation and output lines
  void say(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex);
    std::fputs((line + "\n").c_str(), stdout);
    std::fflush(stdout);
  }
};

inline std::chrono::milliseconds remaining(const PeerOptions& o, std::chrono::milliseconds margin = 0ms) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(o.deadline - Clock::now()) - margin;
  return left.count() > 0 ? left : 0ms;
}

// Keep-last 1 readers keep one sample per instance: a second one arriving
// before the reader took the first would replace it, so such topics are
// written at a pace the reader can follow even on a loaded machine.
inline std::chrono::milliseconds pace_for(const bus::QosSpec& q) {
  return q.history == bus::History::kKeepLast && q.depth <= 1 ? 40ms : 2ms;
}

// A writer and a reader match each other a moment apart, and data the writer
// sends before the reader's side matched is lost for good: Cyclone's volatile
// reader starts at the writer's first heartbeat, and a keep-last writer has
// replaced it by then. With --sync-dir the reader reports its match through
// a file DIR/<Type> that the writer waits for; without, the writer waits
// kSettle and hopes.
inline constexpr auto kSettle = 300ms;
inline constexpr auto kReaderMargin = 500ms;  // reader reports before the watchdog fires

inline std::filesystem::path sync_file(const PeerOptions& o, const std::string& type) {
  return std::filesystem::path(o.sync_dir) / type;
}

template <class T>
int run_writer(bus::Participant& p, const bus::Topic<T>& topic, const PeerOptions& o, PeerContext& ctx) {
  const std::string type(topic.spec.type_name);
  const auto steps = script_for<T>(o.kase);
  std::unique_ptr<bus::Writer<T>> w;
  {
    std::lock_guard<std::mutex> lock(ctx.mutex);
    w = p.create_writer(topic);
  }
  const bool late = o.kase == Case::kLateJoin;
  if (!late) {
    if (!w->wait_for_readers(1, remaining(o))) {
      ctx.say("FAIL writer " + type + ": no reader matched before the timeout");
      return 1;
    }
    if (o.sync_dir.empty()) {
      std::this_thread::sleep_for(kSettle);
    } else if (!bus::detail::poll_until([&] { return std::filesystem::exists(sync_file(o, type)); }, remaining(o))) {
      ctx.say("FAIL writer " + type + ": matched, but the reader never reported matching this writer");
      return 1;
    }
  }
  const auto pace = late ? 0ms : pace_for(bus::qos_for(topic.spec.profile));
  for (const auto& s : steps) {
    if (s.action == Step<T>::Action::kDispose) w->dispose(s.sample);
    else w->write(s.sample);
    std::this_thread::sleep_for(pace);
  }
  if (late) {
    ctx.say("WRITTEN " + type + " " + std::to_string(steps.size()) + " steps");
    if (!w->wait_for_readers(1, remaining(o))) {
      ctx.say("FAIL writer " + type + ": no late-joining reader matched before the timeout");
      return 1;
    }
  }
  // The reader leaves once it has everything: that is the acknowledgement.
  const bool left = bus::detail::poll_until([&] { return w->matched_readers() == 0; }, remaining(o, 200ms));
  ctx.say(std::string("OK writer ") + to_string(o.stack) + " " + type + ": " + std::to_string(steps.size()) +
          " steps" + (left ? "" : " (reader still matched at the timeout)"));
  return 0;
}

template <class T>
int run_reader(bus::Participant& p, const bus::Topic<T>& topic, const PeerOptions& o, PeerContext& ctx) {
  const std::string type(topic.spec.type_name);
  const std::string me = std::string("reader ") + to_string(o.stack) + " " + type;
  Matcher<T> m(expected_for<T>(o.kase, bus::qos_for(topic.spec.profile)), o.dispose_check);
  // Samples are taken in the data-available callback, on the middleware's
  // receive thread, before it handles the next datagram: a keep-last 1
  // history never gets to replace an untaken sample, however loaded the
  // machine. The callback is the only taker: a second taking thread would
  // race the middleware's reader lock (a run hung that way).
  struct Inbox {
    std::mutex mutex;
    std::condition_variable arrived;
    std::vector<bus::Sample<T>> samples;
  };
  auto inbox = std::make_shared<Inbox>();
  std::unique_ptr<bus::Reader<T>> r;
  {
    std::lock_guard<std::mutex> lock(ctx.mutex);
    r = p.create_reader(topic);
  }
  r->on_data_available([inbox, raw = r.get()] {
    std::lock_guard<std::mutex> lock(inbox->mutex);
    if (raw->take(inbox->samples) > 0) inbox->arrived.notify_one();
  });
  if (!o.sync_dir.empty() && o.kase != Case::kLateJoin && r->wait_for_writers(1, remaining(o, kReaderMargin)))
    std::ofstream(sync_file(o, type)) << "matched\n";
  std::vector<bus::Sample<T>> batch;
  std::optional<Clock::time_point> complete_at;
  constexpr auto kGrace = 150ms;  // after the last expected sample: anything extra?
  while (remaining(o, kReaderMargin) > 0ms) {
    batch.clear();
    {
      std::unique_lock<std::mutex> lock(inbox->mutex);
      inbox->arrived.wait_for(lock, 20ms, [&] { return !inbox->samples.empty(); });
      batch.swap(inbox->samples);
    }
    for (const auto& s : batch) {
      if (o.demo && s.info.valid_data) ctx.say(std::string("  ") + to_string(o.stack) + " received " + describe(s.data));
      if (auto err = m.accept(s)) {
        ctx.say("FAIL " + me + ": " + *err);
        return 1;
      }
    }
    if (m.complete() && !complete_at) complete_at = Clock::now();
    if (complete_at && Clock::now() - *complete_at > kGrace) break;
  }
  for (const auto& n : m.notes()) ctx.say("NOTE " + me + ": " + n);
  const auto st = r->status();
  if (!m.complete()) {
    ctx.say("FAIL " + me + ": timed out with " + std::to_string(m.data_received()) + " samples received (" +
            std::to_string(st.matched_writers) + " writers matched); first missing: " + m.first_missing());
    return 1;
  }
  if (st.samples_rejected != 0) {
    ctx.say("FAIL " + me + ": " + std::to_string(st.samples_rejected) + " samples rejected as malformed");
    return 1;
  }
  ctx.say("OK " + me + ": " + std::to_string(m.data_received()) + " samples bit-identical, " +
          std::to_string(m.disposals_received()) + " disposals");
  const auto linger = std::chrono::duration<double>(o.linger_s);
  std::this_thread::sleep_for(std::min<std::chrono::duration<double>>(linger, remaining(o, kReaderMargin)));
  return 0;
}

}  // namespace mvip::interop
