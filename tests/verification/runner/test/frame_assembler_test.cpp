// FrameAssembler: the three loop streams joined by sensor frame, in any
// arrival order, with gaps counted and memory bounded.
#include "frame_assembler.hpp"

#include <gtest/gtest.h>

namespace mvip::verification {
namespace {

msg::StateEstimate estimate(std::uint64_t frame, double x) {
  msg::StateEstimate e;
  e.sensor_seq = frame;
  e.pose[0] = x;
  e.floater_accel[1] = 2 * x;
  e.stator_accel[2] = 3 * x;
  return e;
}

msg::WrenchCommand wrench(std::uint64_t frame, double fx) {
  msg::WrenchCommand w;
  w.sensor_seq = frame;
  w.wrench[0] = fx;
  w.mode = msg::Mode::kIsolate;
  return w;
}

msg::CoilCurrents currents(std::uint64_t frame, double i1) {
  msg::CoilCurrents c;
  c.sensor_seq = frame;
  c.current[0] = i1;
  return c;
}

TEST(FrameAssembler, JoinsTheStreamsByFrameWhateverTheArrivalOrder) {
  FrameAssembler a(100);
  a.add(estimate(10, 1.0));
  a.add(estimate(12, 3.0));
  a.add(currents(12, 0.3));
  a.add(wrench(12, 30.0));
  a.add(estimate(11, 2.0));
  a.add(wrench(10, 10.0));
  const RunRecord r = a.record();
  ASSERT_EQ(r.frames.size(), 3u);
  EXPECT_EQ(r.frames[1].frame, 11u);
  EXPECT_EQ(r.frames[1].pose[0], 2.0);
  EXPECT_EQ(r.frames[2].floater_accel[1], 6.0);
  EXPECT_EQ(r.frames[2].stator_accel[2], 9.0);
  EXPECT_EQ(r.frames[2].wrench[0], 30.0);
  EXPECT_EQ(r.frames[2].current[0], 0.3);
  EXPECT_EQ(r.frames[2].mode, static_cast<std::uint8_t>(msg::Mode::kIsolate));
  EXPECT_EQ(r.frames[0].wrench[0], 10.0);
  EXPECT_EQ(a.last_frame(), 12u);
  const AssemblyCounts c = a.counts();
  EXPECT_EQ(c.frames, 3u);
  EXPECT_EQ(c.missing_wrench, 1u) << "frame 11";
  EXPECT_EQ(c.missing_currents, 2u) << "frames 10 and 11";
}

TEST(FrameAssembler, LeavesOutFramesWithoutAnEstimateAndRefusesWhatItCannotHold) {
  FrameAssembler a(3);
  a.add(estimate(5, 1.0));
  a.add(wrench(6, 1.0));      // its estimate was lost
  a.add(estimate(4, 1.0));    // before the first frame
  a.add(estimate(8, 1.0));    // past the capacity of 3 frames
  const RunRecord r = a.record();
  ASSERT_EQ(r.frames.size(), 1u);
  EXPECT_EQ(r.frames[0].frame, 5u);
  EXPECT_EQ(a.counts().refused, 2u);
  EXPECT_THROW(FrameAssembler(0), std::invalid_argument);
}

}  // namespace
}  // namespace mvip::verification
