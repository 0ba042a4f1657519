// libFuzzer target: the conversions of the DDS samples (idl/crashsweep.idl, as Cyclone hands
// them over) into the service's values. The bytes fill one sample of a topic the first byte
// picks: any strings (empty, huge, not UTF-8), any numbers (NaN, infinities, negative counts),
// sequences of any length and content; enums within their IDL range (Cyclone's deserializer
// refuses others before they reach us). A sample that is not one of ours must come back as
// std::invalid_argument; anything else escaping, a crash or a sanitizer report is a finding. The
// samples are read both in an open pool and under a secret, their tags fuzzed too.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <fuzzer/FuzzedDataProvider.h>
#include <stdexcept>
#include <string>
#include <vector>

#include <crashsweep/service/messages.hpp>

#include "crashsweep.h"

namespace {

// strings that live as long as the sample, as Cyclone's own do
class Strings {
 public:
  explicit Strings(FuzzedDataProvider& bytes) : bytes_(bytes) {}
  char* next() {
    kept_.push_back(bytes_.ConsumeRandomLengthString(256));
    return kept_.back().data();
  }

 private:
  FuzzedDataProvider& bytes_;
  std::deque<std::string> kept_;
};

template <typename Enum>
Enum any_of(FuzzedDataProvider& bytes, int last) {
  return static_cast<Enum>(bytes.ConsumeIntegralInRange<int>(0, last));
}

// the stamp and the tag every sample carries
template <typename Sample>
void seal(Sample& sample, FuzzedDataProvider& bytes, Strings& strings) {
  sample.origin = strings.next();
  sample.sequence_number = bytes.ConsumeIntegral<std::uint64_t>();
  sample.sent_ns = bytes.ConsumeIntegral<std::int64_t>();
  sample.mac = strings.next();
}

}  // namespace

// the name libFuzzer calls
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const std::uint8_t* data, std::size_t size) {
  namespace service = crashsweep::service;
  FuzzedDataProvider bytes(data, size);
  Strings strings(bytes);
  std::vector<crashsweep_CaseParameter> parameters;
  std::vector<crashsweep_Metric> metrics;
  std::vector<crashsweep_HeldCase> held;
  // a reader's replay guard, kept across inputs as a reader keeps it across samples
  static service::ReplayGuard replay;
  service::ReplayGuard* guard = bytes.ConsumeBool() ? &replay : nullptr;
  // read in an open pool or under a secret (any tag then refused as UnauthenticSample, a
  // std::invalid_argument, unless it is right)
  static const service::PoolKey secret = service::PoolKey::from_bytes("a fuzzed pool's secret!");
  const service::PoolKey key = bytes.ConsumeBool() ? secret : service::PoolKey{};
  try {
    switch (bytes.ConsumeIntegralInRange<int>(0, 5)) {
      case 0: {
        crashsweep_JobSubmit s{strings.next(), strings.next(), strings.next(), strings.next(),
                               strings.next()};
        seal(s, bytes, strings);
        (void)service::submission_from(&s, key, guard);
        break;
      }
      case 1: {
        crashsweep_JobStatus s{};
        s.job_id = strings.next();
        s.name = strings.next();
        s.submission_id = strings.next();
        s.state = any_of<crashsweep_JobState>(bytes, crashsweep_JOB_REJECTED);
        s.cases_total = bytes.ConsumeIntegral<std::uint32_t>();
        s.cases_done = bytes.ConsumeIntegral<std::uint32_t>();
        s.cases_failed = bytes.ConsumeIntegral<std::uint32_t>();
        s.cases_running = bytes.ConsumeIntegral<std::uint32_t>();
        s.cases_reused = bytes.ConsumeIntegral<std::uint32_t>();
        s.cases_per_second = bytes.ConsumeFloatingPoint<double>();
        s.eta_s = bytes.ConsumeFloatingPoint<double>();
        s.message = strings.next();
        seal(s, bytes, strings);
        (void)service::progress_from(&s, key, guard);
        break;
      }
      case 2: {
        crashsweep_WorkerStatus s{};
        s.worker_id = strings.next();
        s.host = strings.next();
        s.pid = bytes.ConsumeIntegral<std::int32_t>();
        s.slots = bytes.ConsumeIntegral<std::uint32_t>();
        s.free_slots = bytes.ConsumeIntegral<std::uint32_t>();
        s.cases_completed = bytes.ConsumeIntegral<std::uint64_t>();
        s.model_version = strings.next();
        const std::size_t cases = bytes.ConsumeIntegralInRange<std::size_t>(0, 24);
        for (std::size_t i = 0; i < cases; ++i)
          held.push_back({strings.next(), bytes.ConsumeIntegral<std::uint32_t>(),
                          bytes.ConsumeIntegral<std::uint32_t>(), bytes.ConsumeBool()});
        s.cases._length = static_cast<std::uint32_t>(held.size());
        s.cases._maximum = s.cases._length;
        s.cases._buffer = held.data();
        seal(s, bytes, strings);
        // the key alone first: worker_from may refuse the sample
        (void)service::worker_key_from(&s);
        (void)service::worker_from(&s, key, guard);
        break;
      }
      case 3: {
        crashsweep_CaseAssignment s{};
        s.job_id = strings.next();
        s.case_index = bytes.ConsumeIntegral<std::uint32_t>();
        s.worker_id = strings.next();
        s.attempt = bytes.ConsumeIntegral<std::uint32_t>();
        s.scenario = strings.next();
        s.case_key = strings.next();
        s.lease_s = bytes.ConsumeFloatingPoint<double>();
        const std::size_t count = bytes.ConsumeIntegralInRange<std::size_t>(0, 24);
        for (std::size_t i = 0; i < count; ++i)
          parameters.push_back(
              {strings.next(), any_of<crashsweep_ParameterKind>(bytes, crashsweep_PARAM_TEXT),
               bytes.ConsumeFloatingPoint<double>(), bytes.ConsumeBool(), strings.next()});
        s.parameters._length = static_cast<std::uint32_t>(parameters.size());
        s.parameters._maximum = s.parameters._length;
        s.parameters._buffer = parameters.data();
        s.action = any_of<crashsweep_AssignmentAction>(bytes, crashsweep_ASSIGN_STOP);
        s.max_case_s = bytes.ConsumeFloatingPoint<double>();
        s.reason = strings.next();
        seal(s, bytes, strings);
        (void)service::assignment_from(&s, key, guard);
        break;
      }
      case 4: {
        crashsweep_CaseResult s{};
        s.job_id = strings.next();
        s.case_index = bytes.ConsumeIntegral<std::uint32_t>();
        s.worker_id = strings.next();
        s.attempt = bytes.ConsumeIntegral<std::uint32_t>();
        s.status = any_of<crashsweep_CaseStatus>(bytes, crashsweep_CASE_INVALID);
        s.message = strings.next();
        s.cpu_s = bytes.ConsumeFloatingPoint<double>();
        s.wall_s = bytes.ConsumeFloatingPoint<double>();
        s.simulated_s = bytes.ConsumeFloatingPoint<double>();
        const std::size_t count = bytes.ConsumeIntegralInRange<std::size_t>(0, 24);
        for (std::size_t i = 0; i < count; ++i)
          metrics.push_back({strings.next(), bytes.ConsumeFloatingPoint<double>()});
        s.metrics._length = static_cast<std::uint32_t>(metrics.size());
        s.metrics._maximum = s.metrics._length;
        s.metrics._buffer = metrics.data();
        s.result_json = strings.next();
        seal(s, bytes, strings);
        (void)service::result_from(&s, key, guard);
        break;
      }
      default: {
        crashsweep_JobControl s{strings.next(),
                                any_of<crashsweep_ControlAction>(bytes, crashsweep_CONTROL_CANCEL)};
        seal(s, bytes, strings);
        (void)service::control_from(&s, key, guard);
        break;
      }
    }
  } catch (const std::invalid_argument&) {
    // the one way a sample that is not ours is refused
  }
  return 0;
}
