// The CI subset of the verification campaign: mvip-verify --subset ci runs the
// x-axis tones, the noise, a shortened contour and the worst case in
// lock-step and exits 0 only if every headline figure is within its bound
// (tests/verification/bounds.yaml). Its report goes into the build tree.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mvip/runtime/child_process.hpp"

namespace {

TEST(VerificationCi, HeadlineFiguresStayWithinTheirBounds) {
  mvip::runtime::ChildSpec spec;
  spec.argv = {MVIP_VERIFY_EXE, "--subset", "ci", "--out", MVIP_VERIFY_CI_OUT, "--work",
               MVIP_VERIFY_CI_OUT "/work", "--domain-base", "60"};
  spec.log_path = MVIP_VERIFY_CI_OUT ".log";
  mvip::runtime::ChildProcess verify(spec);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(280);
  while (verify.running() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(verify.running()) << "mvip-verify --subset ci did not finish within 280 s (log " << spec.log_path << ")";
  EXPECT_EQ(*verify.exit_status(), 0) << "a headline figure regressed past its bound: see " << spec.log_path
                                      << " and " << MVIP_VERIFY_CI_OUT "/results.md";
}

}  // namespace
