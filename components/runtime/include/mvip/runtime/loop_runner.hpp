// The one runtime shape of an input-driven loop component (sensing, control,
// allocation; the plant, paced by the clock, uses the same pieces around its
// Pacer). A dedicated loop thread waits on the input reader (Reader::wait:
// a condition variable in Fast DDS, a waitset in Cyclone), takes everything
// that arrived and keeps the newest sample, and then:
//   stage.poll(now)            the mailboxes (LatestInput) into the logic
//   a lock-step resend         the last answer written again (ResendAnswer)
//   stage.step(in, now, out)   the compute; true: `out` is written
//   every 20th output          posted for the 100 Hz monitor topic
//   stage.after_output(out)    e.g. control's telemetry hand-off
// and every kStatusEvery inputs (and when idle) stage.publish_status() hands
// a copy of the logic's state to the housekeeping thread. The housekeeping
// thread (run_nodes, 100 Hz, the process's normal priority) writes the
// monitor samples, lets the stage fill in health from that copy, and
// publishes HealthStatus with the loop statistics. The two threads share
// nothing but wait-free structures: the loop thread neither allocates nor
// takes a lock nor logs after start-up (tested with counting probes).
#pragma once

#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mvip/bus/participant.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/hand_off.hpp"
#include "mvip/runtime/loop_report.hpp"
#include "mvip/runtime/loop_thread.hpp"
#include "mvip/runtime/node.hpp"
#include "mvip/runtime/resend_answer.hpp"

namespace mvip::runtime {

inline constexpr std::uint64_t kMonitorEvery = 20;  // 2 kHz outputs -> 100 Hz monitor topic
inline constexpr std::uint64_t kStatusEvery = 20;   // state copies to housekeeping at 100 Hz
inline constexpr std::int64_t kIdleWakeNs = 10'000'000;  // no input: wake to poll mailboxes and stop

// What a component implements for LoopRunner. Loop thread: poll, step,
// after_output, publish_status. Housekeeping thread: report.
template <class In, class Out>
class LoopStage {
 public:
  virtual ~LoopStage() = default;
  virtual void poll(std::uint64_t /*now_ns*/) {}
  virtual bool step(const In& in, std::uint64_t now_ns, Out& out) = 0;
  virtual void after_output(const Out& /*out*/) {}
  virtual void publish_status(std::uint64_t now_ns) = 0;
  virtual void report(std::uint64_t now_ns, LoopReport& report) = 0;
};

template <class In, class Out>
struct LoopTopics {
  bus::Topic<In> input;
  bus::Topic<Out> output;
  bus::Topic<Out> monitor;
};

template <class In, class Out>
class LoopRunner {
 public:
  // Starts the loop thread; throws RealtimeError when the context's required
  // real-time settings cannot be had.
  LoopRunner(const NodeContext& ctx, const LoopTopics<In, Out>& topics, LoopStage<In, Out>& stage)
      : name_(ctx.instance_name),
        stage_(stage),
        report_(ctx.participant, ctx.instance_name, loop_period_ns(ctx.platform)),
        writer_(ctx.participant.create_writer(topics.output)),
        monitor_(ctx.participant, topics.monitor),
        reader_(ctx.participant.create_reader(topics.input)),
        inputs_(reserved(kMaxTake)),
        thread_("loop-" + ctx.instance_name, ctx.realtime, [this](const std::atomic<bool>& stop) { run(stop); }) {}

  ~LoopRunner() { thread_.stop(); }

  // Housekeeping thread.
  void housekeeping(std::uint64_t now_ns) {
    monitor_.flush();
    stage_.report(now_ns, report_);
    report_.publish(now_ns);
  }

  // Stops the loop thread; the last health report says STOPPING.
  void stop(std::uint64_t now_ns) {
    thread_.stop();
    housekeeping(now_ns);
    report_.report_stopping(now_ns);
  }

  LoopReport& report() { return report_; }

 private:
  static constexpr std::size_t kMaxTake = 64;

  static std::vector<bus::Sample<In>> reserved(std::size_t n) {
    std::vector<bus::Sample<In>> v;
    v.reserve(n);
    return v;
  }

  void run(const std::atomic<bool>& stop) {
    std::uint64_t since_status = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      try {
        const bool woke = reader_->wait(std::chrono::nanoseconds(kIdleWakeNs));
        const bool got = woke && take_newest();
        stage_.poll(monotonic_ns());
        if (got) handle(newest_);
        if (!got || ++since_status >= kStatusEvery) {
          stage_.publish_status(monotonic_ns());
          since_status = 0;
        }
      } catch (const std::exception& e) {
        report_.count_error(e.what());
      } catch (...) {  // would otherwise end the process (std::terminate on the loop thread)
        report_.count_error("an exception not derived from std::exception");
      }
    }
  }

  // Drains the reader into newest_: the last valid sample to arrive (a
  // backlog is skipped; only the newest counts).
  bool take_newest() {
    bool got = false;
    std::size_t n = 0;
    do {
      inputs_.clear();
      n = reader_->take(inputs_, kMaxTake);
      for (auto it = inputs_.rbegin(); it != inputs_.rend(); ++it) {
        if (!it->info.valid_data) continue;
        newest_ = it->data;
        got = true;
        break;
      }
    } while (n == kMaxTake);
    return got;
  }

  void handle(const In& in) {
    if (resend_.answer_repeat(in.seq, *writer_, last_)) return;
    if (!stage_.step(in, monotonic_ns(), last_)) return;
    writer_->write(last_);
    resend_.answered(in.seq);
    report_.record(in.stamp_ns, monotonic_ns());
    if (++outputs_ % kMonitorEvery == 0) monitor_.post(last_);
    stage_.after_output(last_);
  }

  std::string name_;
  LoopStage<In, Out>& stage_;
  LoopReport report_;
  ResendAnswer resend_;  // lock-step: a resent input is answered again, not recomputed
  Out last_{};
  In newest_{};
  std::uint64_t outputs_ = 0;
  std::unique_ptr<bus::Writer<Out>> writer_;
  HandOff<Out> monitor_;
  std::unique_ptr<bus::Reader<In>> reader_;
  std::vector<bus::Sample<In>> inputs_;  // reserved: take() never grows it
  LoopThread thread_;  // last: starts when everything above exists, stops first
};

}  // namespace mvip::runtime
