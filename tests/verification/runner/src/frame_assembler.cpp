#include "frame_assembler.hpp"

#include <algorithm>
#include <stdexcept>

namespace mvip::verification {

FrameAssembler::FrameAssembler(std::size_t max_frames, double rate_hz) : max_frames_(max_frames), rate_hz_(rate_hz) {
  if (max_frames == 0) throw std::invalid_argument("FrameAssembler: max_frames must be > 0");
  if (!(rate_hz > 0.0)) throw std::invalid_argument("FrameAssembler: rate_hz must be > 0");
}

// The first sample of any stream fixes frame 0 of the buffer; an estimate is
// always published before the command that answers it, so in practice that is
// an estimate. Anything older, or beyond the capacity, is refused.
FrameRecord* FrameAssembler::slot(std::uint64_t frame, Part part) {
  if (!started_) {
    started_ = true;
    first_frame_ = frame;
  }
  if (frame < first_frame_ || frame - first_frame_ >= max_frames_) {
    ++refused_;
    return nullptr;
  }
  const auto i = static_cast<std::size_t>(frame - first_frame_);
  if (i >= frames_.size()) {
    frames_.resize(i + 1);
    parts_.resize(i + 1, 0);
  }
  parts_[i] |= part;
  frames_[i].frame = frame;
  return &frames_[i];
}

void FrameAssembler::add(const msg::StateEstimate& e) {
  FrameRecord* f = slot(e.sensor_seq, kEstimate);
  if (!f) return;
  for (int i = 0; i < 6; ++i) f->pose[i] = e.pose[i];
  for (int i = 0; i < 3; ++i) {
    f->floater_accel[i] = e.floater_accel[i];
    f->stator_accel[i] = e.stator_accel[i];
  }
  last_frame_ = std::max(last_frame_, e.sensor_seq);
}

void FrameAssembler::add(const msg::WrenchCommand& w) {
  FrameRecord* f = slot(w.sensor_seq, kWrench);
  if (!f) return;
  for (int i = 0; i < 6; ++i) f->wrench[i] = w.wrench[i];
  f->mode = static_cast<std::uint8_t>(w.mode);
}

void FrameAssembler::add(const msg::CoilCurrents& c) {
  FrameRecord* f = slot(c.sensor_seq, kCurrents);
  if (!f) return;
  for (int i = 0; i < 8; ++i) f->current[i] = c.current[i];
}

RunRecord FrameAssembler::record() const {
  RunRecord r;
  r.rate_hz = rate_hz_;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (parts_[i] & kEstimate) r.frames.push_back(frames_[i]);
  }
  return r;
}

AssemblyCounts FrameAssembler::counts() const {
  AssemblyCounts c;
  c.refused = refused_;
  for (const auto p : parts_) {
    if (!(p & kEstimate)) continue;
    ++c.frames;
    if (!(p & kWrench)) ++c.missing_wrench;
    if (!(p & kCurrents)) ++c.missing_currents;
  }
  return c;
}

}  // namespace mvip::verification
