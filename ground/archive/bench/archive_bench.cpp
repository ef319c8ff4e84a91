// Throughput of the archive paths without DDS: the codec, the recorder's
// queue + batched SQLite writer, and the replay's read + decode. The DDS
// end-to-end figures come from the tools themselves (docs/archive.md).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "mvip/archive/archive_reader.hpp"
#include "mvip/archive/archive_writer.hpp"
#include "mvip/archive/mcap_export.hpp"
#include "mvip/archive/record_queue.hpp"
#include "mvip/bus/cdr.hpp"

namespace mvip::archive {
namespace {

std::string bench_file(const char* name) {
  const auto path = std::filesystem::temp_directory_path() / (std::string("mvip_bench_") + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove(path);
  return path.string();
}

Record sensor_record(std::int64_t topic_id, std::int64_t seq) {
  msg::SensorFrame f;
  f.seq = static_cast<std::uint64_t>(seq);
  f.psd.setConstant(1e-3 * static_cast<double>(seq));
  Record r;
  r.topic_id = topic_id;
  r.seq = seq;
  r.receive_ns = seq * 20'000;
  bus::cdr::serialize_into(f, r.cdr);
  r.columns = columns_of(f);
  return r;
}

void BM_CdrSerializeSensorFrame(benchmark::State& state) {
  msg::SensorFrame f;
  std::vector<std::uint8_t> out;
  for (auto _ : state) {
    bus::cdr::serialize_into(f, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CdrSerializeSensorFrame);

void BM_CdrDeserializeHealthStatus(benchmark::State& state) {
  msg::HealthStatus h;
  h.component_name = "control";
  h.detail = std::string(100, 'd');
  h.fault_codes = {1, 2, 3};
  const auto bytes = bus::cdr::serialize(h);
  for (auto _ : state) {
    bus::cdr::deserialize_into(bytes, h);
    benchmark::DoNotOptimize(h.detail.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CdrDeserializeHealthStatus);

// The recorder's path after the DDS take: one producer queues records, the
// writer thread appends them in batched transactions (as Recorder does).
void BM_RecorderQueueToArchive(benchmark::State& state) {
  const auto path = bench_file("record");
  std::uint64_t overflow = 0;
  for (auto _ : state) {
    std::filesystem::remove(path);
    ArchiveWriter writer(path, {"bench", "none", 0});
    const auto id = writer.topic_id(bus::topics::kSensorFrame.spec);
    RecordQueue queue(200'000);
    std::thread consumer([&] {
      std::vector<Record> batch;
      while (queue.pop_all(batch, std::chrono::milliseconds(50))) {
        for (const auto& r : batch) writer.append(r);
      }
    });
    for (std::int64_t i = 1; i <= state.range(0); ++i) queue.push(sensor_record(id, i));
    queue.close();
    consumer.join();
    writer.close(0);
    overflow += queue.overflowed();
  }
  state.counters["overflow"] = static_cast<double>(overflow);
  state.SetItemsProcessed(state.iterations() * state.range(0));
  std::filesystem::remove(path);
}
BENCHMARK(BM_RecorderQueueToArchive)->Arg(100'000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The replay's path before the DDS write: read in receive order and decode.
void BM_ReplayReadAndDecode(benchmark::State& state) {
  const auto path = bench_file("replay");
  {
    ArchiveWriter writer(path, {"bench", "none", 0});
    const auto id = writer.topic_id(bus::topics::kSensorFrame.spec);
    for (std::int64_t i = 1; i <= state.range(0); ++i) writer.append(sensor_record(id, i));
    writer.close(0);
  }
  ArchiveReader reader(path);
  SampleFilter filter;
  filter.order = SampleFilter::Order::kByReceiveTime;
  msg::SensorFrame f;
  for (auto _ : state) {
    reader.for_each(filter, [&](const StoredSample& s) {
      bus::cdr::deserialize_into(s.cdr, f);
      return true;
    });
    benchmark::DoNotOptimize(f.seq);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReplayReadAndDecode)->Arg(100'000)->Unit(benchmark::kMillisecond);

// mvip-archive export --mcap: archive bytes read per second (SQLite file
// size / time), the figure issue #16 sets a target for (>= 100 MB/s).
void BM_ExportMcap(benchmark::State& state) {
  const auto path = bench_file("export");
  const auto mcap = bench_file("export_mcap");
  {
    ArchiveWriter writer(path, {"bench", "none", 0});
    const auto id = writer.topic_id(bus::topics::kSensorFrame.spec);
    for (std::int64_t i = 1; i <= state.range(0); ++i) writer.append(sensor_record(id, i));
    writer.close(0);
  }
  const auto archive_bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  ArchiveReader reader(path);
  for (auto _ : state) export_mcap(reader, mcap);
  state.SetBytesProcessed(state.iterations() * archive_bytes);
  state.counters["archive_MB"] = static_cast<double>(archive_bytes) / 1e6;
  std::filesystem::remove(path);
  std::filesystem::remove(mcap);
}
BENCHMARK(BM_ExportMcap)->Arg(200'000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace mvip::archive
