// The CI subset of the verification campaign: mvip-verify --subset ci runs the
// x-axis tones, the noise, a shortened contour and the worst case in
// lock-step and exits 0 only if every headline figure is within its bound
// (tests/verification/bounds.yaml). Its report goes into the build tree.
// It runs once with the flight processes on each stack: a loop that holds on
// one stack and emergency-locks on the other is a regression too.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>

#include "mvip/runtime/child_process.hpp"

namespace {

// The lines of mvip-verify's log that say what went wrong (a failed run, a
// bound that fails), so that the CI output names the cause.
std::string failures_in(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("FAIL ", 0) == 0 || line.find("  FAILED: ") == 0) out += line + "\n";
  }
  return out;
}

// Runs the CI subset with the flight processes on `stack`, in its own
// domains (base .. base+19) and its own output folder.
void run_ci_subset(const std::string& stack, const std::string& domain_base) {
  const std::string out = std::string(MVIP_VERIFY_CI_OUT) + "-" + stack;
  mvip::runtime::ChildSpec spec;
  // --allow-dirty: a developer's tree is rarely committed; this report is
  // scratch in the build tree and says DIRTY when it is.
  spec.argv = {MVIP_VERIFY_EXE, "--subset", "ci", "--dds", stack, "--out", out, "--work", out + "/work",
               "--domain-base", domain_base, "--allow-dirty"};
  spec.log_path = out + ".log";
  std::remove(spec.log_path.c_str());  // the child appends; this run's lines only
  mvip::runtime::ChildProcess verify(spec);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(280);
  while (verify.running() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(verify.running()) << "mvip-verify --subset ci --dds " << stack << " did not finish within 280 s (log "
                                 << spec.log_path << ")";
  EXPECT_EQ(*verify.exit_status(), 0) << "a headline figure regressed past its bound: see " << spec.log_path << " and "
                                      << out << "/results.md\n"
                                      << failures_in(spec.log_path);
}

TEST(VerificationCi, HeadlineFiguresStayWithinTheirBoundsOnFastDds) { run_ci_subset("fast", "60"); }

TEST(VerificationCi, HeadlineFiguresStayWithinTheirBoundsOnCycloneDds) { run_ci_subset("cyclone", "80"); }

}  // namespace
