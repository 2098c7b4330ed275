// Saves, edit runs, tracking runs and the workstation's autosave killed with SIGKILL at random
// moments (kill_harness.h): the input stays untouched, nothing half-written shows under a final
// name, and the recovery gives the uninterrupted run's files bit for bit. A few trials each here;
// the long mode (bench/kill_harness.sh) sets TVM_KILL_TRIALS, and TVM_KILL_SEED picks the moments.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "app/kill_harness.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

int trialsPerScenario() {
  const char* text = std::getenv("TVM_KILL_TRIALS");
  const int trials = text ? std::atoi(text) : 0;
  return trials > 0 ? trials : 4;
}

std::uint64_t seed() {
  const char* text = std::getenv("TVM_KILL_SEED");
  return text ? std::strtoull(text, nullptr, 10) : 17;
}

class KillHarnessTest : public ::testing::Test {
 protected:
  // One input and one set of uninterrupted references for all four scenarios.
  static void SetUpTestSuite() {
    scratch_ = std::make_unique<test::ScratchDir>();
    harness_ =
        std::make_unique<test::KillHarness>(TVM_CLI, TVM_AUTOSAVE_WRITER, scratch_->path(), seed());
    harness_->prepare();
  }
  static void TearDownTestSuite() {
    harness_.reset();
    scratch_.reset();
  }

  static void expectSurvives(test::KillScenario scenario) {
    const test::KillTrials found = harness_->run(scenario, trialsPerScenario());
    std::cout << "kill harness, " << test::nameOf(scenario) << " (seed " << seed()
              << "): " << found.summary() << "\n";
    for (const std::string& failure : found.failures)
      ADD_FAILURE() << failure;
  }

  static std::unique_ptr<test::ScratchDir> scratch_;
  static std::unique_ptr<test::KillHarness> harness_;
};

std::unique_ptr<test::ScratchDir> KillHarnessTest::scratch_;
std::unique_ptr<test::KillHarness> KillHarnessTest::harness_;

TEST_F(KillHarnessTest, AKilledSaveLeavesNothingAndTheNextSaveCleansUp) {
  expectSurvives(test::KillScenario::Save);
}

TEST_F(KillHarnessTest, AKilledEditRunLeavesNothingAndRunsAgainTheSame) {
  expectSurvives(test::KillScenario::Edit);
}

TEST_F(KillHarnessTest, AKilledTrackingRunResumesToTheUninterruptedResult) {
  expectSurvives(test::KillScenario::Track);
}

TEST_F(KillHarnessTest, AKilledAutosaveIsWholeOrAbsentAndRecoversTheStrokesItHolds) {
  expectSurvives(test::KillScenario::Autosave);
}

}  // namespace
}  // namespace tvm
