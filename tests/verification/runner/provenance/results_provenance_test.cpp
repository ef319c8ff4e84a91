// docs/results.md as committed (issue #15 item 7): its provenance line names a
// clean commit of this branch's history and the file holds no machine path
// (committed_report_problems, itself tested on a scratch repository in
// test/provenance_test.cpp). The code changed since that commit is printed:
// the report describes its own commit, and ./mvip verify makes it current.
#include <gtest/gtest.h>

#include <cstdio>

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
  if (const auto changed = code_changed_since_report(kRepo, kRepo / "docs/results.md"); !changed.empty()) {
    std::printf("docs/results.md describes an older commit; code changed since: %s\n", changed.c_str());
  }
}

}  // namespace
}  // namespace mvip::verification
