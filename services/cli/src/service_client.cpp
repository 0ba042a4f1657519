#include "service_client.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <crashsweep/service/host.hpp>

namespace crashsweep::cli {
namespace {

using transport::Channel;
using Clock = std::chrono::steady_clock;

// how long one wait may block before an interruption is looked at
constexpr auto kSlice = std::chrono::milliseconds(200);

dds_duration_t nanoseconds(Clock::duration duration) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(duration).count();
}

std::string submitter() { return fmt::format("{}:{}", service::host_name(), getpid()); }

}  // namespace

ServiceClient::ServiceClient(dds_domainid_t domain, service::PoolKey key)
    : key_(std::move(key)),
      participant_(domain),
      submit_topic_(participant_, Channel::kJobSubmit),
      status_topic_(participant_, Channel::kJobStatus),
      control_topic_(participant_, Channel::kJobControl),
      submit_writer_(participant_, submit_topic_),
      status_reader_(participant_, status_topic_),
      control_writer_(participant_, control_topic_),
      status_waitset_(participant_) {
  status_waitset_.attach(status_reader_, 1);
}

void ServiceClient::wait_matched(const transport::Writer& writer, std::chrono::milliseconds timeout,
                                 const char* what) {
  // a volatile sample written before a coordinator listens would be lost: wait for one
  transport::WaitSet waitset(participant_);
  waitset.attach_matched(writer, 1);
  const auto deadline = Clock::now() + timeout;
  while (writer.matched_readers() == 0) {
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero())
      throw ServiceUnavailable(
          fmt::format("no coordinator took the {} within {:.0f} s (is crashsweep-coordinator "
                      "running on this DDS domain?)",
                      what, std::chrono::duration<double>(timeout).count()));
    (void)waitset.wait(nanoseconds(left));
  }
}

std::string ServiceClient::submit(const study::Job& job, const std::filesystem::path& source,
                                  std::chrono::milliseconds timeout) {
  wait_matched(submit_writer_, timeout, "job");
  service::Submission submission;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  submission.submitter = submitter();
  submission.id = fmt::format("{}/{}/{}", job.name, submission.submitter,
                              std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
  submission.name = job.name;
  submission.spec_toml = job.spec_text;
  submission.source_path = source.string();
  service::write(submit_writer_, submission, key_);
  submission_ = submission;
  return submission.id;
}

void ServiceClient::resend_submission() const {
  if (submission_) service::write(submit_writer_, *submission_, key_);
}

void ServiceClient::cancel(const std::string& job, std::chrono::milliseconds timeout) {
  wait_matched(control_writer_, timeout, "cancel request");
  service::write(control_writer_, service::Control{job}, key_);
}

bool ServiceClient::follow(const std::function<bool(const service::Progress&)>& each,
                           std::chrono::milliseconds timeout, const std::atomic<bool>& interrupted,
                           const std::function<bool()>& give_up) {
  const auto deadline = Clock::now() + timeout;
  while (!interrupted.load() && !(give_up && give_up())) {
    bool finished = false;
    status_reader_.take([&](const void* sample) {
      if (finished) return;
      try {
        finished = each(service::progress_from(sample, key_, &status_replay_));
      } catch (const service::UnauthenticSample&) {
        // not from the pool's coordinator: a progress nobody may act on, dropped (and counted,
        // for the hint when no answer comes)
        ++dropped_;
      }
    });
    if (finished) return true;
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) return false;
    (void)status_waitset_.wait(nanoseconds(std::min<Clock::duration>(left, kSlice)));
  }
  return false;
}

std::string ServiceClient::secret_hint() const {
  if (dropped_ > 0)
    return fmt::format(
        " ({} status sample(s) without a valid HMAC under this client's secret were dropped: "
        "does the coordinator have the same --secret-file?)",
        dropped_);
  if (!key_.present())
    return " (a coordinator with a pool secret ignores a client without it: --secret-file)";
  return {};
}

}  // namespace crashsweep::cli
