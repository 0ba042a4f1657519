#include <fmt/format.h>

#include <crashsweep/interrupt/case_interrupt.hpp>

namespace crashsweep::interrupt {
namespace {

// the case the calling thread runs now (a worker's slot, simulate's main thread)
thread_local const CaseControl* current_control = nullptr;

}  // namespace

CaseControl::CaseControl(double limit_s)
    : deadline_(std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(limit_s > 0.0 ? limit_s : 0.0))),
      limited_(limit_s > 0.0),
      limit_s_(limit_s) {}

void CaseControl::stop(const std::string& reason) {
  const std::lock_guard lock(mutex_);
  if (stopped_.load(std::memory_order_relaxed)) return;
  reason_ = reason;
  stopped_.store(true, std::memory_order_release);
}

void CaseControl::check() const {
  if (stopped_.load(std::memory_order_acquire)) {
    const std::lock_guard lock(mutex_);
    throw CaseInterrupted(reason_);
  }
  if (limited_ && std::chrono::steady_clock::now() > deadline_)
    throw CaseInterrupted(fmt::format("ran past {:g} s", limit_s_));
}

std::optional<std::string> CaseControl::stop_reason() const {
  if (!stopped_.load(std::memory_order_acquire)) return std::nullopt;
  const std::lock_guard lock(mutex_);
  return reason_;
}

Scope::Scope(const CaseControl* control) : outer_(current_control) { current_control = control; }

Scope::~Scope() { current_control = outer_; }

void check() {
  if (current_control != nullptr) current_control->check();
}

}  // namespace crashsweep::interrupt
