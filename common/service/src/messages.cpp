#include <bit>
#include <crashsweep.h>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include <crashsweep/service/messages.hpp>
#include <crashsweep/transport/dds.hpp>

namespace crashsweep::service {
namespace {

// the generated types hold char*; a write only reads them, so they may point into our strings
char* text(const std::string& value) { return const_cast<char*>(value.c_str()); }

std::string text(const char* value) {
  return value != nullptr ? std::string(value) : std::string();
}

crashsweep_JobState to_idl(JobState state) {
  switch (state) {
    case JobState::kQueued:
      return crashsweep_JOB_QUEUED;
    case JobState::kRunning:
      return crashsweep_JOB_RUNNING;
    case JobState::kCompleted:
      return crashsweep_JOB_COMPLETED;
    case JobState::kFailed:
      return crashsweep_JOB_FAILED;
    case JobState::kCancelled:
      return crashsweep_JOB_CANCELLED;
    case JobState::kRejected:
      return crashsweep_JOB_REJECTED;
  }
  throw std::invalid_argument("unknown job state");
}

JobState from_idl(crashsweep_JobState state) {
  switch (state) {
    case crashsweep_JOB_QUEUED:
      return JobState::kQueued;
    case crashsweep_JOB_RUNNING:
      return JobState::kRunning;
    case crashsweep_JOB_COMPLETED:
      return JobState::kCompleted;
    case crashsweep_JOB_FAILED:
      return JobState::kFailed;
    case crashsweep_JOB_CANCELLED:
      return JobState::kCancelled;
    case crashsweep_JOB_REJECTED:
      return JobState::kRejected;
  }
  throw std::invalid_argument("unknown job state on the wire");
}

crashsweep_CaseStatus to_idl(study::CaseStatus status) {
  switch (status) {
    case study::CaseStatus::kOk:
      return crashsweep_CASE_OK;
    case study::CaseStatus::kDiverged:
      return crashsweep_CASE_DIVERGED;
    case study::CaseStatus::kFailed:
      return crashsweep_CASE_FAILED;
    case study::CaseStatus::kInvalid:
      return crashsweep_CASE_INVALID;
  }
  throw std::invalid_argument("unknown case status");
}

// the status as the wire's integer: a value another build's enum might hold is read without
// ever being loaded as an enum value this build does not have
study::CaseStatus case_status_from_wire(const crashsweep_CaseStatus& field) {
  int status = 0;
  static_assert(sizeof(field) == sizeof(status));
  std::memcpy(&status, &field, sizeof status);
  if (status == crashsweep_CASE_OK) return study::CaseStatus::kOk;
  if (status == crashsweep_CASE_DIVERGED) return study::CaseStatus::kDiverged;
  if (status == crashsweep_CASE_FAILED) return study::CaseStatus::kFailed;
  if (status == crashsweep_CASE_INVALID) return study::CaseStatus::kInvalid;
  // a sample of another build's enum: never read as some status of ours
  throw std::invalid_argument(fmt::format("unknown case status {} on the wire", status));
}

// the bytes a tag covers: the topic's name, then every field in order, each string with its
// length (so no two contents share bytes), every number as its 8 little-endian bytes
class Content {
 public:
  explicit Content(std::string_view topic) { add(topic); }
  Content& add(std::string_view text) {
    add(static_cast<std::uint64_t>(text.size()));
    bytes_.append(text);
    return *this;
  }
  Content& add(std::uint64_t number) {
    for (int byte = 0; byte < 8; ++byte)
      bytes_.push_back(static_cast<char>((number >> (8 * byte)) & 0xffU));
    return *this;
  }
  Content& add(double number) { return add(std::bit_cast<std::uint64_t>(number)); }
  [[nodiscard]] const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

std::string content(const Submission& value) {
  return Content("JobSubmit")
      .add(value.id)
      .add(value.name)
      .add(value.spec_toml)
      .add(value.source_path)
      .add(value.submitter)
      .bytes();
}

std::string content(const Progress& value) {
  return Content("JobStatus")
      .add(value.job)
      .add(value.name)
      .add(value.submission)
      .add(static_cast<std::uint64_t>(value.state))
      .add(std::uint64_t{value.total})
      .add(std::uint64_t{value.done})
      .add(std::uint64_t{value.failed})
      .add(std::uint64_t{value.running})
      .add(std::uint64_t{value.reused})
      .add(value.cases_per_second)
      .add(value.eta_s)
      .add(value.message)
      .bytes();
}

std::string content(const WorkerInfo& value) {
  Content bytes("WorkerStatus");
  bytes.add(value.id)
      .add(value.host)
      .add(static_cast<std::uint64_t>(static_cast<std::uint32_t>(value.pid)))
      .add(std::uint64_t{value.slots})
      .add(std::uint64_t{value.free_slots})
      .add(value.completed)
      .add(value.model_version);
  bytes.add(static_cast<std::uint64_t>(value.cases.size()));
  for (const HeldCase& held : value.cases)
    bytes.add(held.job)
        .add(std::uint64_t{held.case_index})
        .add(std::uint64_t{held.attempt})
        .add(std::uint64_t{held.running ? 1U : 0U});
  return bytes.bytes();
}

std::string content(const Assignment& value) {
  Content bytes("CaseAssignment");
  bytes.add(value.job)
      .add(std::uint64_t{value.case_index})
      .add(value.worker)
      .add(std::uint64_t{value.attempt})
      .add(value.scenario)
      .add(value.case_key)
      .add(value.lease_s)
      .add(static_cast<std::uint64_t>(value.parameters.size()));
  // the parameters in name order (a map), each with its kind
  for (const auto& [name, parameter] : value.parameters) {
    bytes.add(name).add(static_cast<std::uint64_t>(parameter.index()));
    if (const auto* number = std::get_if<double>(&parameter))
      bytes.add(*number);
    else if (const auto* flag = std::get_if<bool>(&parameter))
      bytes.add(std::uint64_t{*flag ? 1U : 0U});
    else
      bytes.add(std::get<std::string>(parameter));
  }
  return bytes.add(std::uint64_t{value.stop ? 1U : 0U})
      .add(value.max_case_s)
      .add(value.reason)
      .bytes();
}

std::string content(const Result& value) {
  Content bytes("CaseResult");
  bytes.add(value.job)
      .add(std::uint64_t{value.case_index})
      .add(value.worker)
      .add(std::uint64_t{value.attempt})
      .add(static_cast<std::uint64_t>(value.outcome.status))
      .add(value.outcome.message)
      .add(value.outcome.cpu_s)
      .add(value.wall_s)
      .add(value.outcome.simulated_s);
  // the metrics that happened, in the column order both sides share
  for (const auto& column : study::kMetricColumns) {
    if (const auto& metric = value.outcome.metrics.*column.field)
      bytes.add(column.name).add(*metric);
  }
  return bytes.add(value.outcome.result_json).bytes();
}

std::string content(const Control& value) {
  return Content("JobControl").add(value.job).add(std::uint64_t{crashsweep_CONTROL_CANCEL}).bytes();
}

// what a tag covers beside the value: the writer's incarnation and its place in what it wrote
std::string content(const Stamp& stamp) {
  return Content("Stamp")
      .add(stamp.origin)
      .add(stamp.sequence)
      .add(static_cast<std::uint64_t>(stamp.sent_ns))
      .bytes();
}

// the tag a value is written with; in an open pool none, and no content built for it (a
// result's JSON is tens of kB)
template <typename Value>
std::string tag_of(const Value& value, const Stamp& stamp, const PoolKey& key) {
  return key.present() ? key.tag(content(value) + content(stamp)) : std::string();
}

// the stamp a sample carries
template <typename Sample>
Stamp stamp_of(const Sample& sample) {
  return Stamp{text(sample.origin), sample.sequence_number, sample.sent_ns};
}

// a value read from the wire, once its tag is checked and, with a guard, once it is known to be
// no replay (in an open pool, as it came)
template <typename Value, typename Sample, typename Instance>
Value checked(Value value, const Sample& sample, const PoolKey& key, ReplayGuard* replay,
              const char* topic, const Instance& instance_of) {
  if (!key.present()) return value;
  const Stamp stamp = stamp_of(sample);
  const std::string_view tag =
      sample.mac != nullptr ? std::string_view(sample.mac) : std::string_view();
  if (!key.accepts(content(value) + content(stamp), tag))
    throw UnauthenticSample(
        fmt::format("a {} sample without a valid HMAC under the pool secret", topic));
  if (replay != nullptr && !replay->accept(stamp, instance_of(value), wall_clock_ns()))
    throw UnauthenticSample(fmt::format(
        "a {} sample replayed (taken before, or written too long ago by its stamp)", topic));
  return value;
}

// a sample's stamp and tag, set before it is written (the strings stay in `mac` and `stamp`)
template <typename Sample>
void seal(Sample& sample, const Stamp& stamp, const std::string& mac) {
  sample.origin = text(stamp.origin);
  sample.sequence_number = stamp.sequence;
  sample.sent_ns = stamp.sent_ns;
  sample.mac = text(mac);
}

}  // namespace

const char* to_string(JobState state) {
  switch (state) {
    case JobState::kQueued:
      return "queued";
    case JobState::kRunning:
      return "running";
    case JobState::kCompleted:
      return "completed";
    case JobState::kFailed:
      return "failed";
    case JobState::kCancelled:
      return "cancelled";
    case JobState::kRejected:
      return "rejected";
  }
  return "unknown";
}

bool is_terminal(JobState state) {
  return state != JobState::kQueued && state != JobState::kRunning;
}

void write(const transport::Writer& writer, const Submission& submission, const PoolKey& key) {
  const Stamp stamp = next_stamp();
  const std::string mac = tag_of(submission, stamp, key);
  crashsweep_JobSubmit sample{};
  sample.job_id = text(submission.id);
  sample.name = text(submission.name);
  sample.spec_toml = text(submission.spec_toml);
  sample.source_path = text(submission.source_path);
  sample.submitter = text(submission.submitter);
  seal(sample, stamp, mac);
  writer.write(&sample);
}

void write(const transport::Writer& writer, const Progress& progress, const PoolKey& key) {
  const Stamp stamp = next_stamp();
  const std::string mac = tag_of(progress, stamp, key);
  crashsweep_JobStatus sample{};
  sample.job_id = text(progress.job);
  sample.name = text(progress.name);
  sample.submission_id = text(progress.submission);
  sample.state = to_idl(progress.state);
  sample.cases_total = progress.total;
  sample.cases_done = progress.done;
  sample.cases_failed = progress.failed;
  sample.cases_running = progress.running;
  sample.cases_reused = progress.reused;
  sample.cases_per_second = progress.cases_per_second;
  sample.eta_s = progress.eta_s;
  sample.message = text(progress.message);
  seal(sample, stamp, mac);
  writer.write(&sample);
}

void write(const transport::Writer& writer, const WorkerInfo& worker, const PoolKey& key) {
  const Stamp stamp = next_stamp();
  const std::string mac = tag_of(worker, stamp, key);
  crashsweep_WorkerStatus sample{};
  sample.worker_id = text(worker.id);
  sample.host = text(worker.host);
  sample.pid = worker.pid;
  sample.slots = worker.slots;
  sample.free_slots = worker.free_slots;
  sample.cases_completed = worker.completed;
  sample.model_version = text(worker.model_version);
  // the held cases' job names stay in `worker` while the sample points at them
  std::vector<crashsweep_HeldCase> cases;
  cases.reserve(worker.cases.size());
  for (const HeldCase& held : worker.cases)
    cases.push_back({text(held.job), held.case_index, held.attempt, held.running});
  sample.cases._maximum = static_cast<uint32_t>(cases.size());
  sample.cases._length = static_cast<uint32_t>(cases.size());
  sample.cases._buffer = cases.data();
  sample.cases._release = false;
  seal(sample, stamp, mac);
  writer.write(&sample);
}

void write(const transport::Writer& writer, const Assignment& assignment, const PoolKey& key) {
  const Stamp stamp = next_stamp();
  const std::string mac = tag_of(assignment, stamp, key);
  // the parameters' names and texts stay in `assignment` while the sample points at them
  std::vector<crashsweep_CaseParameter> parameters;
  parameters.reserve(assignment.parameters.size());
  for (const auto& [name, value] : assignment.parameters) {
    crashsweep_CaseParameter parameter{};
    parameter.name = text(name);
    static const std::string no_text;
    parameter.text_value = text(no_text);
    if (const auto* number = std::get_if<double>(&value)) {
      parameter.kind = crashsweep_PARAM_NUMBER;
      parameter.number_value = *number;
    } else if (const auto* flag = std::get_if<bool>(&value)) {
      parameter.kind = crashsweep_PARAM_BOOLEAN;
      parameter.boolean_value = *flag;
    } else {
      parameter.kind = crashsweep_PARAM_TEXT;
      parameter.text_value = text(std::get<std::string>(value));
    }
    parameters.push_back(parameter);
  }
  crashsweep_CaseAssignment sample{};
  sample.job_id = text(assignment.job);
  sample.case_index = assignment.case_index;
  sample.worker_id = text(assignment.worker);
  sample.attempt = assignment.attempt;
  sample.scenario = text(assignment.scenario);
  sample.case_key = text(assignment.case_key);
  sample.lease_s = assignment.lease_s;
  sample.parameters._maximum = static_cast<uint32_t>(parameters.size());
  sample.parameters._length = static_cast<uint32_t>(parameters.size());
  sample.parameters._buffer = parameters.data();
  sample.parameters._release = false;
  sample.action = assignment.stop ? crashsweep_ASSIGN_STOP : crashsweep_ASSIGN_RUN;
  sample.max_case_s = assignment.max_case_s;
  sample.reason = text(assignment.reason);
  seal(sample, stamp, mac);
  writer.write(&sample);
}

void write(const transport::Writer& writer, const Result& result, const PoolKey& key) {
  const Stamp stamp = next_stamp();
  const std::string mac = tag_of(result, stamp, key);
  // the metrics a case produced, by name (one that did not happen is not sent)
  std::vector<crashsweep_Metric> metrics;
  for (const auto& column : study::kMetricColumns) {
    if (const auto& value = result.outcome.metrics.*column.field)
      metrics.push_back({const_cast<char*>(column.name), *value});
  }
  crashsweep_CaseResult sample{};
  sample.job_id = text(result.job);
  sample.case_index = result.case_index;
  sample.worker_id = text(result.worker);
  sample.attempt = result.attempt;
  sample.status = to_idl(result.outcome.status);
  sample.message = text(result.outcome.message);
  sample.cpu_s = result.outcome.cpu_s;
  sample.wall_s = result.wall_s;
  sample.simulated_s = result.outcome.simulated_s;
  sample.metrics._maximum = static_cast<uint32_t>(metrics.size());
  sample.metrics._length = static_cast<uint32_t>(metrics.size());
  sample.metrics._buffer = metrics.data();
  sample.metrics._release = false;
  sample.result_json = text(result.outcome.result_json);
  seal(sample, stamp, mac);
  writer.write(&sample);
}

void write(const transport::Writer& writer, const Control& control, const PoolKey& key) {
  const Stamp stamp = next_stamp();
  const std::string mac = tag_of(control, stamp, key);
  crashsweep_JobControl sample{};
  sample.job_id = text(control.job);
  sample.action = crashsweep_CONTROL_CANCEL;
  seal(sample, stamp, mac);
  writer.write(&sample);
}

Submission submission_from(const void* sample, const PoolKey& key, ReplayGuard* replay) {
  const auto& s = *static_cast<const crashsweep_JobSubmit*>(sample);
  return checked(Submission{text(s.job_id), text(s.name), text(s.spec_toml), text(s.source_path),
                            text(s.submitter)},
                 s, key, replay, "JobSubmit", [](const Submission& v) { return v.id; });
}

Progress progress_from(const void* sample, const PoolKey& key, ReplayGuard* replay) {
  const auto& s = *static_cast<const crashsweep_JobStatus*>(sample);
  Progress progress;
  progress.job = text(s.job_id);
  progress.name = text(s.name);
  progress.submission = text(s.submission_id);
  progress.state = from_idl(s.state);
  progress.total = s.cases_total;
  progress.done = s.cases_done;
  progress.failed = s.cases_failed;
  progress.running = s.cases_running;
  progress.reused = s.cases_reused;
  progress.cases_per_second = s.cases_per_second;
  progress.eta_s = s.eta_s;
  progress.message = text(s.message);
  return checked(std::move(progress), s, key, replay, "JobStatus",
                 [](const Progress& v) { return v.job; });
}

WorkerInfo worker_from(const void* sample, const PoolKey& key, ReplayGuard* replay) {
  const auto& s = *static_cast<const crashsweep_WorkerStatus*>(sample);
  WorkerInfo worker{text(s.worker_id), text(s.host),          s.pid, s.slots,    s.free_slots,
                    s.cases_completed, text(s.model_version), {},    stamp_of(s)};
  for (uint32_t i = 0; i < s.cases._length; ++i) {
    const crashsweep_HeldCase& held = s.cases._buffer[i];
    worker.cases.push_back({text(held.job_id), held.case_index, held.attempt, held.running});
  }
  return checked(std::move(worker), s, key, replay, "WorkerStatus",
                 [](const WorkerInfo& v) { return v.id; });
}

std::string worker_key_from(const void* sample) {
  return text(static_cast<const crashsweep_WorkerStatus*>(sample)->worker_id);
}

Assignment assignment_from(const void* sample, const PoolKey& key, ReplayGuard* replay) {
  const auto& s = *static_cast<const crashsweep_CaseAssignment*>(sample);
  Assignment assignment;
  assignment.job = text(s.job_id);
  assignment.case_index = s.case_index;
  assignment.worker = text(s.worker_id);
  assignment.attempt = s.attempt;
  assignment.scenario = text(s.scenario);
  assignment.case_key = text(s.case_key);
  assignment.lease_s = s.lease_s;
  for (uint32_t i = 0; i < s.parameters._length; ++i) {
    const crashsweep_CaseParameter& parameter = s.parameters._buffer[i];
    study::ParameterValue value;
    switch (parameter.kind) {
      case crashsweep_PARAM_NUMBER:
        value = parameter.number_value;
        break;
      case crashsweep_PARAM_BOOLEAN:
        value = parameter.boolean_value;
        break;
      case crashsweep_PARAM_TEXT:
        value = text(parameter.text_value);
        break;
    }
    assignment.parameters.emplace(text(parameter.name), std::move(value));
  }
  // an action this build does not know is never read as one it does
  int action = 0;
  static_assert(sizeof(s.action) == sizeof(action));
  std::memcpy(&action, &s.action, sizeof action);
  if (action != crashsweep_ASSIGN_RUN && action != crashsweep_ASSIGN_STOP)
    throw std::invalid_argument(fmt::format("unknown assignment action {} on the wire", action));
  assignment.stop = action == crashsweep_ASSIGN_STOP;
  assignment.max_case_s = s.max_case_s;
  assignment.reason = text(s.reason);
  return checked(std::move(assignment), s, key, replay, "CaseAssignment",
                 [](const Assignment& v) { return fmt::format("{}/{}", v.job, v.case_index); });
}

std::string assignment_partition(const std::string& worker_id) {
  return "crashsweep.worker." + worker_id;
}

Result result_from(const void* sample, const PoolKey& key, ReplayGuard* replay) {
  const auto& s = *static_cast<const crashsweep_CaseResult*>(sample);
  Result result;
  result.job = text(s.job_id);
  result.case_index = s.case_index;
  result.worker = text(s.worker_id);
  result.attempt = s.attempt;
  result.outcome.status = case_status_from_wire(s.status);
  result.outcome.message = text(s.message);
  result.outcome.cpu_s = s.cpu_s;
  result.wall_s = s.wall_s;
  result.outcome.simulated_s = s.simulated_s;
  for (uint32_t i = 0; i < s.metrics._length; ++i) {
    const std::string name = text(s.metrics._buffer[i].name);
    const study::MetricColumn* column = study::find_metric(name);
    if (column == nullptr)
      throw std::invalid_argument(fmt::format("unknown metric '{}' on the wire", name));
    result.outcome.metrics.*column->field = s.metrics._buffer[i].value;
  }
  result.outcome.result_json = text(s.result_json);
  result.stamp = stamp_of(s);
  return checked(std::move(result), s, key, replay, "CaseResult",
                 [](const Result& v) { return fmt::format("{}/{}", v.job, v.case_index); });
}

Control control_from(const void* sample, const PoolKey& key, ReplayGuard* replay) {
  const auto& s = *static_cast<const crashsweep_JobControl*>(sample);
  return checked(Control{text(s.job_id)}, s, key, replay, "JobControl",
                 [](const Control& v) { return v.job; });
}

}  // namespace crashsweep::service
