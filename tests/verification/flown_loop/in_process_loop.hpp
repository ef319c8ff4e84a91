// The flight loop of the campaign's lock-step runs, in one process and
// without DDS: the plant, sensing, control and allocation stages the
// components run (PlantSimulator, StateEstimator, ControlLaw,
// AllocationStage), chained frame by frame as the lock-step pacer chains the
// processes: frame k is sampled, estimated, commanded and allocated, and its
// currents are held on the plant over [t_k, t_k+1]. The mode manager is
// replaced by set_mode(). Deterministic (the plant's seeded noise), bounded
// (run_until stops at the time asked), so a test can compare the linear
// analysis with the loop it describes in a few seconds.
#pragma once

#include <cstdint>
#include <string>

#include "mvip/allocation/allocation_stage.hpp"
#include "mvip/control/control_law.hpp"
#include "mvip/plant/plant_simulator.hpp"
#include "mvip/sensing/state_estimator.hpp"
#include "mvip/verification/run_record.hpp"

namespace mvip::verification {

class InProcessLoop {
 public:
  // excitation: the plant's --excitation (core::make_excitation grammar).
  // Throws std::invalid_argument (from the stages) on a bad platform or spec.
  InProcessLoop(const core::PlatformConfig& platform, const std::string& excitation, std::uint64_t seed = 1);

  // What the mode manager's ModeState says to every stage (all coils healthy).
  void set_mode(msg::Mode mode);
  // Frames until the platform time reaches t_s, each appended to record()
  // as the campaign's recorder keeps it. Throws std::runtime_error if a stage
  // drops a frame (no estimate, command or currents): the chain would no
  // longer be the flown one.
  void run_until(double t_s);

  double time_s() const { return plant_.time_s(); }
  const RunRecord& record() const { return record_; }
  const plant::PlantSimulator& plant() const { return plant_; }

 private:
  void step();

  plant::PlantSimulator plant_;
  sensing::StateEstimator sensing_;
  control::ControlLaw control_;
  allocation::AllocationStage allocation_;
  std::uint64_t frame_ns_;
  std::uint64_t mode_seq_ = 0;
  RunRecord record_;
};

}  // namespace mvip::verification
