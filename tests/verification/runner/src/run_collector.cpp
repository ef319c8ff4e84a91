#include "run_collector.hpp"

#include "mvip/bus/topics.hpp"

namespace mvip::verification {

RunCollector::RunCollector(bus::Participant& participant, std::size_t max_frames) : assembler_(max_frames) {
  estimate_reader_ = participant.create_reader(bus::topics::kStateEstimate);
  wrench_reader_ = participant.create_reader(bus::topics::kWrenchCommand);
  current_reader_ = participant.create_reader(bus::topics::kCoilCurrents);
  // Each callback holds its own reader: unique_ptr::reset clears the member
  // before the reader is deleted, and a callback may still run meanwhile.
  auto* e = estimate_reader_.get();
  auto* w = wrench_reader_.get();
  auto* c = current_reader_.get();
  estimate_reader_->on_data_available([this, e] { drain(*e, estimates_); });
  wrench_reader_->on_data_available([this, w] { drain(*w, wrenches_); });
  current_reader_->on_data_available([this, c] { drain(*c, currents_); });
}

RunCollector::~RunCollector() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  estimate_reader_.reset();
  wrench_reader_.reset();
  current_reader_.reset();
}

template <class T>
void RunCollector::drain(bus::Reader<T>& reader, std::vector<T>& scratch) {
  std::lock_guard lock(mutex_);
  if (closing_) return;
  scratch.clear();
  reader.take_data(scratch, 1024);
  for (const auto& sample : scratch) assembler_.add(sample);
}

RunRecord RunCollector::record() {
  std::lock_guard lock(mutex_);
  return assembler_.record();
}

AssemblyCounts RunCollector::counts() {
  std::lock_guard lock(mutex_);
  return assembler_.counts();
}

std::uint64_t RunCollector::last_frame() {
  std::lock_guard lock(mutex_);
  return assembler_.last_frame();
}

}  // namespace mvip::verification
