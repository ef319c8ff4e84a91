// docs/results.md as committed (issue #15 item 7): its provenance line names a
// clean commit that exists, no code the report describes has changed since
// that commit, and the file holds no machine path (committed_report_problems,
// itself tested on a scratch repository in test/provenance_test.cpp).
// Label "provenance": it fails from the first code commit after the report
// until the report is regenerated (./mvip verify at the final commit), which
// is its point.
#include <gtest/gtest.h>

#include "provenance.hpp"

namespace mvip::verification {
namespace {

const std::filesystem::path kRepo = MVIP_SOURCE_DIR;

TEST(ResultsProvenance, TheCommittedReportIsTheCommitsItNames) {
  if (!git_output(kRepo, "rev-parse --verify HEAD")) GTEST_SKIP() << "the source tree is not a git checkout";
  const auto shallow = git_output(kRepo, "rev-parse --is-shallow-repository");
  if (shallow && shallow->rfind("true", 0) == 0) GTEST_SKIP() << "a shallow clone may lack the report's commit";
  std::string all;
  for (const auto& p : committed_report_problems(kRepo, kRepo / "docs/results.md")) all += "\n  - " + p;
  EXPECT_TRUE(all.empty()) << "docs/results.md:" << all;
}

}  // namespace
}  // namespace mvip::verification
