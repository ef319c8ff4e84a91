// Lock-step recovery along the whole chain. The plant resends a frame whose
// currents never came back; the answer may have been lost on any hop
// (sensing -> control -> allocation -> plant), not only the frame itself. So
// every stage answers a repeat of the input it last answered by writing its
// last answer again, without stepping its filters or integrators a second
// time; a stage that never saw the input computes it as new. In real-time
// pacing nothing is ever resent and this never fires.
#pragma once

#include <cstdint>

namespace mvip::runtime {

class ResendAnswer {
 public:
  // True when `input_seq` is the input last answered: write the last answer again.
  bool is_repeat(std::uint64_t input_seq) const { return answered_ && input_seq == input_seq_; }
  void answered(std::uint64_t input_seq) {
    answered_ = true;
    input_seq_ = input_seq;
  }
  // The whole stage-side rule: a repeat is answered with `last` and true is
  // returned (skip the input); anything else returns false (compute it).
  template <class Writer, class Answer>
  bool answer_repeat(std::uint64_t input_seq, Writer& writer, const Answer& last) {
    if (!is_repeat(input_seq)) return false;
    ++repeats_;
    writer.write(last);
    return true;
  }
  std::uint64_t repeats() const { return repeats_; }

 private:
  bool answered_ = false;
  std::uint64_t input_seq_ = 0;
  std::uint64_t repeats_ = 0;
};

}  // namespace mvip::runtime
