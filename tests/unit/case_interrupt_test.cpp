// A case stopped from outside its physics: each scenario's step loop (crash, drop, headform,
// ride) checks its CaseControl, so a time limit or a requested stop ends it alone, failed with
// the reason, long before its physics would have ended.
#include <chrono>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include <crashsweep/interrupt/case_interrupt.hpp>
#include <crashsweep/runner/run_case.hpp>
#include <crashsweep/study/parameters.hpp>

namespace crashsweep::runner {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// the slowest settings of each scenario: seconds of CPU each, far past the limits below
study::CaseParameters slow(const std::string& scenario) {
  study::GivenParameters given;
  if (scenario == "ptw-frontal" || scenario == "pedestrian") {
    given = {{"duration_s", 10.0}, {"step_s", 1e-5}};
  } else if (scenario == "head-drop") {
    given = {{"duration_s", 1.0}, {"step_s", 1e-6}};
  } else if (scenario == "headform") {
    given = {{"duration_s", 0.2}, {"step_s", 1e-6}};
  } else if (scenario == "ride") {
    given = {{"duration_s", 600.0}};
  }
  return study::complete_parameters(scenario, given);
}

TEST(CaseInterrupt, EveryScenarioStopsAtItsTimeLimitFailedSayingSo) {
  for (const char* scenario : {"ptw-frontal", "pedestrian", "head-drop", "headform", "ride"}) {
    const interrupt::CaseControl control(0.02);
    RunOptions options;
    options.control = &control;
    const auto start = Clock::now();
    const CaseRun run = run_case(Models::from_data_files(), scenario, slow(scenario), options);
    const double took_s = seconds_since(start);
    EXPECT_EQ(run.outcome.status, study::CaseStatus::kFailed) << scenario;
    EXPECT_EQ(run.outcome.message, "ran past 0.02 s") << scenario;
    EXPECT_FALSE(control.stop_reason()) << scenario;
    // stopped within a step or two of the limit (the set-up before the loop counts too)
    EXPECT_LT(took_s, 5.0) << scenario;
  }
}

TEST(CaseInterrupt, AStopFromAnotherThreadEndsTheRunningCaseWithItsReason) {
  interrupt::CaseControl control;
  RunOptions options;
  options.control = &control;
  std::thread stopper([&control] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    control.stop("its job was cancelled");
  });
  const auto start = Clock::now();
  const CaseRun run = run_case(Models::from_data_files(), "head-drop", slow("head-drop"), options);
  const double took_s = seconds_since(start);
  stopper.join();
  EXPECT_EQ(run.outcome.status, study::CaseStatus::kFailed);
  EXPECT_EQ(run.outcome.message, "its job was cancelled");
  EXPECT_EQ(control.stop_reason(), std::optional<std::string>("its job was cancelled"));
  EXPECT_LT(took_s, 5.0);
  // the first reason stays
  control.stop("another");
  EXPECT_EQ(control.stop_reason(), std::optional<std::string>("its job was cancelled"));
}

TEST(CaseInterrupt, WithoutAControlOrWithinItsLimitACaseRunsToItsEndUnchanged) {
  const auto parameters = study::complete_parameters("head-drop", {});
  const CaseRun free = run_case(Models::from_data_files(), "head-drop", parameters);
  const interrupt::CaseControl control(600.0);
  RunOptions options;
  options.control = &control;
  const CaseRun limited = run_case(Models::from_data_files(), "head-drop", parameters, options);
  ASSERT_EQ(free.outcome.status, study::CaseStatus::kOk);
  EXPECT_EQ(limited.outcome.status, study::CaseStatus::kOk);
  EXPECT_EQ(free.outcome.metrics.hic15_main, limited.outcome.metrics.hic15_main);
  // no scope is left behind on the thread
  EXPECT_NO_THROW(interrupt::check());
}

}  // namespace
}  // namespace crashsweep::runner
