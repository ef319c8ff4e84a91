// mvip-archive-synth: publishes the interop edge-value script of every
// message type (16 samples each, round robin over the topics, paced), after
// every writer matched a reader; the recorder tests record it. With
// --write-archive it writes such samples straight into an archive instead
// (no DDS), with a fixed spacing: the load for the throughput measurements.
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <thread>

#include "fixtures.hpp"
#include "mvip/archive/archive_writer.hpp"
#include "mvip/archive/tool_main.hpp"
#include "mvip/bus/cdr.hpp"
#include "mvip/archive/typed_topics.hpp"
#include "mvip/bus/participant.hpp"
#include "mvip/runtime/component_options.hpp"

using namespace mvip;

namespace {
struct ScriptedTopic {
  std::function<bool(std::chrono::milliseconds)> wait_for_reader;
  std::function<void(int)> write;  // sample i of the script
  std::shared_ptr<void> writer;    // keeps the typed writer alive
};

template <class T>
ScriptedTopic scripted(bus::Participant& p, const bus::Topic<T>& topic) {
  auto writer = std::shared_ptr<bus::Writer<T>>(p.create_writer(topic));
  auto script = std::make_shared<std::vector<interop::Step<T>>>(interop::script_for<T>(interop::Case::kValues));
  return {[writer](std::chrono::milliseconds t) { return writer->wait_for_readers(1, t); },
          [writer, script](int i) { writer->write((*script)[static_cast<std::size_t>(i)].sample); }, writer};
}
// `count` samples round robin over `topics`, receive times `spacing_us` apart.
void write_archive(const std::string& path, const std::vector<bus::TopicSpec>& topics, std::int64_t count, double spacing_us) {
  archive::ArchiveWriter writer(path, {"mvip-archive-synth", "none", 0});
  std::vector<std::function<archive::Record(std::int64_t)>> makers;
  for (const auto& spec : topics) {
    const auto id = writer.topic_id(spec);
    archive::with_topic(spec.name, [&](const auto& topic) {
      using T = archive::message_of<decltype(topic)>;
      auto script = std::make_shared<std::vector<interop::Step<T>>>(interop::script_for<T>(interop::Case::kValues));
      makers.push_back([id, script](std::int64_t seq) {
        archive::Record r;
        const auto& sample = (*script)[static_cast<std::size_t>(seq) % script->size()].sample;
        r.topic_id = id;
        r.seq = seq;
        r.cdr = bus::cdr::serialize(sample);
        r.columns = archive::columns_of(sample);
        return r;
      });
    });
  }
  std::vector<std::int64_t> seqs(makers.size(), 0);
  for (std::int64_t i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i) % makers.size();
    auto r = makers[k](++seqs[k]);
    r.receive_ns = 1'000'000'000 + static_cast<std::int64_t>(static_cast<double>(i) * spacing_us * 1e3);
    r.source_ns = r.receive_ns;
    writer.append(r);
  }
  writer.close(0);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Publishes a scripted sample set of every type (archive tests)", "mvip-archive-synth");
  runtime::CommonOptions common;
  runtime::add_common_options(app, common, "synth");
  int period_ms = 5;
  double wait_s = 8;
  app.add_option("--period-ms", period_ms, "pause between two samples")->capture_default_str();
  app.add_option("--wait-s", wait_s, "bound on waiting for the recorder to match")->capture_default_str();
  bool paused = false;
  app.add_flag("--start-paused", paused, "once matched, start on a line from standard input");
  std::string archive_path, topic_list;
  std::int64_t count = 100'000;
  double spacing_us = 20;
  app.add_option("--write-archive", archive_path, "write samples into this new archive instead of publishing");
  app.add_option("--count", count, "with --write-archive: number of samples")->capture_default_str();
  app.add_option("--spacing-us", spacing_us, "with --write-archive: receive-time spacing")->capture_default_str();
  app.add_option("--topics", topic_list, "with --write-archive: topics to cycle through (default all)");
  std::string foreign_path;
  app.add_option("--write-foreign-sqlite", foreign_path, "create an SQLite file that is not an archive (bad-file tests)");
  return archive::tool_main(app, argc, argv, [&] {
    if (!foreign_path.empty()) {
      archive::Database(foreign_path, archive::Database::Mode::kCreate).exec("CREATE TABLE songs (title TEXT)");
      return 0;
    }
    if (!archive_path.empty()) {
      write_archive(archive_path, archive::select_topics(topic_list), count, spacing_us);
      return 0;
    }
    auto participant = bus::create_participant(runtime::participant_config(common));
    std::vector<ScriptedTopic> topics;
#define MVIP_SYNTH_TOPIC(K) topics.push_back(scripted(*participant, bus::topics::K));
    MVIP_TOPIC_LIST(MVIP_SYNTH_TOPIC)
#undef MVIP_SYNTH_TOPIC
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(wait_s * 1000));
    for (auto& t : topics) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (!t.wait_for_reader(std::max(left, std::chrono::milliseconds(0)))) {
        std::cerr << "mvip-archive-synth: no reader matched within " << wait_s << " s\n";
        return 1;
      }
    }
    // A writer matches a reader a moment before the reader matches it back
    // (docs/interop.md); volatile samples sent in between would be lost.
    if (paused) {
      archive::wait_for_start_line("mvip-archive-synth");
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    int sent = 0;
    for (int i = 0; i < interop::kValueSamples; ++i) {
      for (auto& t : topics) {
        t.write(i);
        ++sent;
        std::this_thread::sleep_for(std::chrono::milliseconds(period_ms));
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let reliable repairs finish
    std::cout << "mvip-archive-synth: sent " << sent << " samples" << std::endl;
    return 0;
  });
}
