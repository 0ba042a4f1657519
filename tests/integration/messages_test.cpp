// The six topics' samples through common/service's conversions and a real Cyclone DDS domain on
// loopback: what goes in comes out — every kind of case parameter, metrics, the job states, the
// key of a worker that is gone — and with a pool secret, only what carries its tag.
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unistd.h>

#include <gtest/gtest.h>

#include <crashsweep/service/messages.hpp>
#include <crashsweep/transport/dds.hpp>

#include "crashsweep.h"

namespace crashsweep::service {
namespace {

using transport::Channel;

dds_domainid_t test_domain() {
  // a participant of this process must use the loopback configuration: without it Cyclone's
  // defaults would send discovery to the machine's network (ctest sets it; say so if it did not)
  if (std::getenv("CYCLONEDDS_URI") == nullptr)
    throw std::runtime_error("CYCLONEDDS_URI is not set: run through ctest (loopback only)");
  const char* text = std::getenv("CRASHSWEEP_TEST_DOMAIN");
  return text == nullptr ? 92 : static_cast<dds_domainid_t>(std::strtoul(text, nullptr, 10));
}

// one writer and one reader of a channel on one participant; the reader waits on a waitset
struct Loop {
  explicit Loop(Channel channel)
      : participant(test_domain()),
        topic(participant, channel),
        writer(participant, topic),
        reader(participant, topic),
        waitset(participant) {
    waitset.attach(reader, 1);
  }
  // `from` on a sample under `key`: a *_from of messages.hpp (without a replay guard), or a
  // test's own conversion
  template <typename From>
  static auto convert(From from, const void* sample, const PoolKey& key) {
    if constexpr (std::is_invocable_v<From, const void*, const PoolKey&, ReplayGuard*>)
      return from(sample, key, nullptr);
    else
      return from(sample, key);
  }
  // the first valid sample, converted by `from` (checked under `key`), or nothing within 5 s
  template <typename From>
  auto next(From from, const PoolKey& key = {})
      -> std::optional<decltype(convert(from, nullptr, key))> {
    std::optional<decltype(convert(from, nullptr, key))> value;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!value && std::chrono::steady_clock::now() < deadline) {
      (void)waitset.wait(DDS_MSECS(500));
      reader.take([&](const void* sample) {
        if (!value) value = convert(from, sample, key);
      });
    }
    return value;
  }
  transport::Participant participant;
  transport::Topic topic;
  transport::Writer writer;
  transport::Reader reader;
  transport::WaitSet waitset;
};

TEST(Messages, AnAssignmentCarriesEveryKindOfParameter) {
  Loop loop(Channel::kCaseAssignment);
  Assignment sent;
  sent.job = "thesis-table-7-1";
  sent.case_index = 4;
  sent.worker = "host:123";
  sent.attempt = 2;
  sent.scenario = "ptw-frontal";
  sent.case_key = "0123456789abcdef";
  sent.lease_s = 60.0;
  sent.parameters = {{"ptw_kph", 30.0},
                     {"vehicle_kph", 0.1 + 0.2},  // not a round number: every bit must survive
                     {"helmet", false},
                     {"vehicle", std::string("estate")}};
  write(loop.writer, sent);
  const auto got = loop.next(assignment_from);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->job, sent.job);
  EXPECT_EQ(got->case_index, sent.case_index);
  EXPECT_EQ(got->worker, sent.worker);
  EXPECT_EQ(got->attempt, sent.attempt);
  EXPECT_EQ(got->scenario, sent.scenario);
  EXPECT_EQ(got->case_key, sent.case_key);
  EXPECT_EQ(got->lease_s, sent.lease_s);
  EXPECT_EQ(got->parameters, sent.parameters);
}

TEST(Messages, AResultCarriesItsStatusMetricsAndJson) {
  Loop loop(Channel::kCaseResult);
  for (const study::CaseStatus status : {study::CaseStatus::kOk, study::CaseStatus::kDiverged,
                                         study::CaseStatus::kFailed, study::CaseStatus::kInvalid}) {
    Result sent;
    sent.job = "helmet-study";
    sent.case_index = 17;
    sent.worker = "w";
    sent.attempt = 1;
    sent.outcome.status = status;
    sent.outcome.message = "neck penetrates road by 5.7 m at t = 0.0038 s";
    sent.outcome.cpu_s = 0.68;
    sent.wall_s = 0.69;
    sent.outcome.simulated_s = 3.6;
    sent.outcome.metrics.hic15_main = 1329.5;
    sent.outcome.metrics.peak_g_floor = 249.0;
    sent.outcome.result_json = R"({"status":"ok"})";
    write(loop.writer, sent);
    const auto got = loop.next(result_from);
    ASSERT_TRUE(got) << study::to_string(status);
    EXPECT_EQ(got->outcome.status, sent.outcome.status);
    EXPECT_EQ(got->outcome.message, sent.outcome.message);
    EXPECT_EQ(got->outcome.metrics, sent.outcome.metrics);
    EXPECT_FALSE(got->outcome.metrics.hic36_main);  // absent stays absent, not 0
    EXPECT_EQ(got->outcome.result_json, sent.outcome.result_json);
    EXPECT_EQ(got->outcome.cpu_s, sent.outcome.cpu_s);
    EXPECT_EQ(got->wall_s, sent.wall_s);
    EXPECT_EQ(got->outcome.simulated_s, sent.outcome.simulated_s);
  }
}

TEST(Messages, AStatusOrMetricThisBuildDoesNotKnowIsAnErrorNotAFailure) {
  crashsweep_Metric metric{const_cast<char*>("hic99_main"), 1.0};
  crashsweep_CaseResult sample{};
  sample.job_id = const_cast<char*>("j");
  sample.worker_id = const_cast<char*>("w");
  sample.message = const_cast<char*>("");
  sample.result_json = const_cast<char*>("{}");
  // a status value another build's IDL might send (the bytes on the wire are an int)
  static_assert(sizeof(sample.status) == sizeof(int));
  const int unknown = 42;
  std::memcpy(&sample.status, &unknown, sizeof unknown);
  EXPECT_THROW((void)result_from(&sample, {}), std::invalid_argument);
  sample.status = crashsweep_CASE_OK;
  EXPECT_NO_THROW((void)result_from(&sample, {}));
  sample.metrics._buffer = &metric;
  sample.metrics._length = 1;
  sample.metrics._maximum = 1;
  EXPECT_THROW((void)result_from(&sample, {}), std::invalid_argument);
}

TEST(Messages, ProgressSubmissionControlAndWorkerRoundTrip) {
  Loop status(Channel::kJobStatus);
  for (const JobState state : {JobState::kQueued, JobState::kRunning, JobState::kCompleted,
                               JobState::kFailed, JobState::kCancelled, JobState::kRejected}) {
    Progress sent;
    sent.job = std::string("job-") + to_string(state);  // a key each: keep-last 1 keeps them all
    sent.name = "n";
    sent.submission = "n/host:1/42";
    sent.state = state;
    sent.total = 27;
    sent.done = 20;
    sent.failed = 1;
    sent.running = 2;
    sent.reused = 9;
    sent.cases_per_second = 2.5;
    sent.eta_s = 2.4;
    sent.message = "m";
    write(status.writer, sent);
    const auto got = status.next(progress_from);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->state, state);
    EXPECT_EQ(got->submission, sent.submission);
    EXPECT_EQ(got->done, 20U);
    EXPECT_EQ(got->eta_s, 2.4);
    EXPECT_EQ(is_terminal(state), state != JobState::kQueued && state != JobState::kRunning);
  }

  Loop submit(Channel::kJobSubmit);
  write(submit.writer, Submission{"id", "smoke", "name = \"smoke\"\n", "jobs/smoke.toml", "me"});
  const auto submission = submit.next(submission_from);
  ASSERT_TRUE(submission);
  EXPECT_EQ(submission->spec_toml, "name = \"smoke\"\n");
  EXPECT_EQ(submission->source_path, "jobs/smoke.toml");

  Loop control(Channel::kJobControl);
  write(control.writer, Control{"smoke"});
  const auto cancel = control.next(control_from);
  ASSERT_TRUE(cancel);
  EXPECT_EQ(cancel->job, "smoke");
}

TEST(Messages, AWorkerThatLeavesIsSeenGoneWithItsKey) {
  Loop loop(Channel::kWorkerStatus);
  {
    // a second participant plays the worker, and goes
    transport::Participant worker_participant(test_domain());
    transport::Topic topic(worker_participant, Channel::kWorkerStatus);
    transport::Writer writer(worker_participant, topic);
    write(writer, WorkerInfo{"host:7", "host", 7, 2, 2, 0, "abc", {}, {}});
    const auto seen = loop.next(worker_from);
    ASSERT_TRUE(seen);
    EXPECT_EQ(seen->slots, 2U);
    EXPECT_EQ(seen->model_version, "abc");
  }
  std::optional<std::string> gone;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!gone && std::chrono::steady_clock::now() < deadline) {
    (void)loop.waitset.wait(DDS_MSECS(500));
    loop.reader.take_with_info([&](const void* sample, const dds_sample_info_t& info) {
      if (!info.valid_data && info.instance_state != DDS_IST_ALIVE) gone = worker_key_from(sample);
    });
  }
  ASSERT_TRUE(gone);
  EXPECT_EQ(*gone, "host:7");
}

// what `from` makes of the next sample under `key`: true if it is taken, false if refused as
// unauthentic (the exception stays inside the conversion, never across the reader's loan)
template <typename From>
std::optional<bool> taken(Loop& loop, From from, const PoolKey& key) {
  return loop.next(
      [from](const void* sample, const PoolKey& with) {
        try {
          (void)Loop::convert(from, sample, with);
          return true;
        } catch (const UnauthenticSample&) {
          return false;
        }
      },
      key);
}

TEST(Messages, WithASecretEachTopicTakesOnlyWhatItsTagCovers) {
  const PoolKey pool = PoolKey::from_bytes("the pool's secret, 32 bytes long");
  const PoolKey stranger = PoolKey::from_bytes("someone else's secret, not ours!");
  const PoolKey open;

  Loop submit(Channel::kJobSubmit);
  const Submission submission{"id", "smoke", "name = \"smoke\"\n", "jobs/smoke.toml", "me"};
  write(submit.writer, submission, pool);
  EXPECT_EQ(taken(submit, submission_from, pool), std::optional<bool>(true));
  write(submit.writer, submission, stranger);
  EXPECT_EQ(taken(submit, submission_from, pool), std::optional<bool>(false));
  write(submit.writer, submission, open);  // no tag at all
  EXPECT_EQ(taken(submit, submission_from, pool), std::optional<bool>(false));
  // an open pool takes anything, tagged or not
  write(submit.writer, submission, stranger);
  EXPECT_EQ(taken(submit, submission_from, open), std::optional<bool>(true));

  Loop control(Channel::kJobControl);
  write(control.writer, Control{"smoke"}, stranger);
  EXPECT_EQ(taken(control, control_from, pool), std::optional<bool>(false));
  write(control.writer, Control{"smoke"}, pool);
  EXPECT_EQ(taken(control, control_from, pool), std::optional<bool>(true));

  Loop worker(Channel::kWorkerStatus);
  write(worker.writer, WorkerInfo{"host:7", "host", 7, 2, 2, 0, "abc", {}, {}}, stranger);
  EXPECT_EQ(taken(worker, worker_from, pool), std::optional<bool>(false));
  write(worker.writer, WorkerInfo{"host:7", "host", 7, 2, 1, 0, "abc", {{"j", 3, 2, true}}, {}},
        pool);
  EXPECT_EQ(taken(worker, worker_from, pool), std::optional<bool>(true));

  Loop status(Channel::kJobStatus);
  Progress progress;
  progress.job = "smoke";
  progress.state = JobState::kRunning;
  write(status.writer, progress, stranger);
  EXPECT_EQ(taken(status, progress_from, pool), std::optional<bool>(false));
  progress.done = 1;
  write(status.writer, progress, pool);
  EXPECT_EQ(taken(status, progress_from, pool), std::optional<bool>(true));

  Loop assignments(Channel::kCaseAssignment);
  Assignment assignment;
  assignment.job = "smoke";
  assignment.worker = "host:7";
  assignment.parameters = {{"ptw_kph", 30.0}, {"helmet", true}, {"vehicle", std::string("van")}};
  write(assignments.writer, assignment, stranger);
  EXPECT_EQ(taken(assignments, assignment_from, pool), std::optional<bool>(false));
  write(assignments.writer, assignment, pool);
  EXPECT_EQ(taken(assignments, assignment_from, pool), std::optional<bool>(true));
}

TEST(Messages, ATagCoversEveryFieldOfAResult) {
  const PoolKey pool = PoolKey::from_bytes("the pool's secret, 32 bytes long");
  Loop loop(Channel::kCaseResult);
  Result sent;
  sent.job = "smoke";
  sent.case_index = 3;
  sent.worker = "host:7";
  sent.attempt = 1;
  sent.outcome.status = study::CaseStatus::kOk;
  sent.outcome.metrics.hic15_main = 1329.5;
  sent.outcome.result_json = "{}";
  write(loop.writer, sent, pool);
  // the tag and the stamp as they travelled
  struct Travelled {
    std::string mac;
    std::string origin;
    std::uint64_t sequence = 0;
    std::int64_t sent_ns = 0;
  };
  const auto travelled = loop.next([](const void* sample, const PoolKey&) {
    const auto& s = *static_cast<const crashsweep_CaseResult*>(sample);
    return Travelled{s.mac, s.origin, s.sequence_number, s.sent_ns};
  });
  ASSERT_TRUE(travelled);
  const std::string* tag = &travelled->mac;
  EXPECT_EQ(tag->size(), 64U);

  // the same sample, by hand, takes that tag; each field changed alone does not
  crashsweep_Metric metric{const_cast<char*>("hic15_main"), 1329.5};
  crashsweep_CaseResult sample{};
  sample.job_id = const_cast<char*>("smoke");
  sample.case_index = 3;
  sample.worker_id = const_cast<char*>("host:7");
  sample.attempt = 1;
  sample.status = crashsweep_CASE_OK;
  sample.message = const_cast<char*>("");
  sample.result_json = const_cast<char*>("{}");
  sample.metrics._buffer = &metric;
  sample.metrics._length = 1;
  sample.metrics._maximum = 1;
  sample.mac = const_cast<char*>(tag->c_str());
  sample.origin = const_cast<char*>(travelled->origin.c_str());
  sample.sequence_number = travelled->sequence;
  sample.sent_ns = travelled->sent_ns;
  EXPECT_NO_THROW((void)result_from(&sample, pool));
  // the stamp is covered too: another place in the writer's count, or another writer
  sample.sequence_number = travelled->sequence + 1;
  EXPECT_THROW((void)result_from(&sample, pool), UnauthenticSample);
  sample.sequence_number = travelled->sequence;
  sample.sent_ns = travelled->sent_ns + 1;
  EXPECT_THROW((void)result_from(&sample, pool), UnauthenticSample);
  sample.sent_ns = travelled->sent_ns;
  // a reader's guard takes it once; the same sample again is a replay
  ReplayGuard guard;
  EXPECT_NO_THROW((void)result_from(&sample, pool, &guard));
  EXPECT_THROW((void)result_from(&sample, pool, &guard), UnauthenticSample);
  metric.value = 1329.6;  // a forged criterion
  EXPECT_THROW((void)result_from(&sample, pool), UnauthenticSample);
  metric.value = 1329.5;
  sample.case_index = 4;  // another case's result
  EXPECT_THROW((void)result_from(&sample, pool), UnauthenticSample);
  sample.case_index = 3;
  sample.attempt = 2;
  EXPECT_THROW((void)result_from(&sample, pool), UnauthenticSample);
  sample.attempt = 1;
  sample.result_json = const_cast<char*>("{ }");
  EXPECT_THROW((void)result_from(&sample, pool), UnauthenticSample);
  sample.result_json = const_cast<char*>("{}");
  EXPECT_NO_THROW((void)result_from(&sample, pool));
}

TEST(Messages, ASecretFileMustBeLongEnoughAndPrivate) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("crashsweep-secret-" + std::to_string(getpid()));
  std::ofstream(file) << "0123456789abcdef0123456789abcdef\n";
  std::filesystem::permissions(
      file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const PoolKey key = PoolKey::from_file(file);
  // the trailing newline is not part of the secret
  EXPECT_EQ(key.tag("x"), PoolKey::from_bytes("0123456789abcdef0123456789abcdef").tag("x"));
  // its group may read it (a service's), never change it; others may do neither
  std::filesystem::permissions(file, std::filesystem::perms::group_read,
                               std::filesystem::perm_options::add);
  EXPECT_NO_THROW((void)PoolKey::from_file(file));
  for (const auto bit :
       {std::filesystem::perms::group_write, std::filesystem::perms::others_read}) {
    std::filesystem::permissions(file, bit, std::filesystem::perm_options::add);
    EXPECT_THROW((void)PoolKey::from_file(file), std::invalid_argument);
    std::filesystem::permissions(file, bit, std::filesystem::perm_options::remove);
  }
  std::ofstream(file) << "short\n";
  EXPECT_THROW((void)PoolKey::from_file(file), std::invalid_argument);
  std::filesystem::remove(file);
  EXPECT_THROW((void)PoolKey::from_file(file), std::invalid_argument);
}

}  // namespace
}  // namespace crashsweep::service
