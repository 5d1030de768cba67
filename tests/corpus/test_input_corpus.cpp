// Every file of the malformed-input corpus (tests/corpus/urdf, tests/corpus/yaml) loaded in
// its own child process: valid inputs load, malformed ones are refused with
// std::invalid_argument naming what is wrong. Prints the census (cases per result), the
// figure docs/robustness.md reports; "open" rows are known defects, counted but not enforced.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "corpus/corpus_case.hpp"

namespace pedi::test {
namespace {

void checkCorpus(const std::string& folder) {
  const std::vector<CorpusCase> cases = readCorpus(folder);
  ASSERT_FALSE(cases.empty()) << folder;
  std::map<CorpusResult, int> census;
  int open = 0;
  for (const auto& c : cases) {
    const CorpusRun run = runCorpusCase(c);
    ++census[run.result];
    std::printf("  %-40s %-8s %-15s %s\n", c.file.substr(folder.size() + 1).c_str(),
                c.outcome.c_str(), name(run.result), run.detail.substr(0, 160).c_str());
    if (c.outcome == "open") {
      ++open;
      continue;
    }
    const CorpusResult want = c.outcome == "ok" ? CorpusResult::kAccepted : CorpusResult::kRejected;
    EXPECT_EQ(name(run.result), std::string(name(want)))
        << c.file << " (" << c.loader << "): " << run.detail;
  }
  std::printf("%s: %zu cases (%d open)", folder.c_str(), cases.size(), open);
  for (const auto& [result, n] : census) std::printf(", %s %d", name(result), n);
  std::printf("\n");
}

TEST(InputCorpus, UrdfCasesLoadOrFailAsExpected) {
  checkCorpus(std::string(PEDI_SOURCE_DIR) + "/tests/corpus/urdf");
}

TEST(InputCorpus, YamlCasesLoadOrFailAsExpected) {
  checkCorpus(std::string(PEDI_SOURCE_DIR) + "/tests/corpus/yaml");
}

}  // namespace
}  // namespace pedi::test
