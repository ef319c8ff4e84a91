// ResendAnswer: a stage answers a repeat of its last answered input again,
// and computes anything else.
#include "mvip/runtime/resend_answer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mvip::runtime {
namespace {

struct RecordingWriter {
  std::vector<int> written;
  void write(int answer) { written.push_back(answer); }
};

TEST(ResendAnswer, RepeatsTheLastAnswerOnlyForTheInputItAnswered) {
  ResendAnswer r;
  RecordingWriter w;
  EXPECT_FALSE(r.answer_repeat(1, w, 10)) << "nothing answered yet";
  r.answered(1);
  EXPECT_TRUE(r.answer_repeat(1, w, 10));
  EXPECT_FALSE(r.answer_repeat(2, w, 10)) << "a new input is computed";
  EXPECT_FALSE(r.answer_repeat(0, w, 10)) << "an older input is not a resend of the last";
  EXPECT_EQ(w.written, std::vector<int>{10});
  EXPECT_EQ(r.repeats(), 1u);
}

}  // namespace
}  // namespace mvip::runtime
