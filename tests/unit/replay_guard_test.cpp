// The reader's memory of stamps that refuses a captured sample replayed: seen before, too old,
// too far behind its writer's newest, or an older sample of a job's status.
#include <chrono>

#include <gtest/gtest.h>

#include <crashsweep/service/replay_guard.hpp>

namespace crashsweep::service {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t kNow = 1'800'000'000 * kSecond;

Stamp stamp(const char* origin, std::uint64_t sequence, std::int64_t sent_ns = kNow) {
  return Stamp{origin, sequence, sent_ns};
}

TEST(ReplayGuard, ASampleIsTakenOnceAndOutOfOrderWithinTheWindow) {
  ReplayGuard guard;
  EXPECT_TRUE(guard.accept(stamp("a", 5), "", kNow));
  EXPECT_FALSE(guard.accept(stamp("a", 5), "", kNow));  // the same again: a replay
  EXPECT_TRUE(guard.accept(stamp("a", 3), "", kNow));   // a little out of order
  EXPECT_TRUE(guard.accept(stamp("b", 5), "", kNow));   // another writer's own count
  EXPECT_TRUE(guard.accept(stamp("a", 5 + ReplayGuard::kWindow), "", kNow));
  EXPECT_FALSE(guard.accept(stamp("a", 4), "", kNow));  // fallen out of the window
  EXPECT_FALSE(guard.accept(stamp("a", 0), "", kNow));  // no writer counts from 0
  EXPECT_FALSE(guard.accept(stamp("", 9), "", kNow));
}

TEST(ReplayGuard, ASampleOlderThanTheAgeLimitOrFromTheFutureIsRefused) {
  ReplayGuard guard(ReplayGuard::Mode::kWork, std::chrono::seconds(60));
  // an earlier incarnation's sample, captured and replayed two minutes on
  EXPECT_FALSE(guard.accept(stamp("old", 1, kNow - 120 * kSecond), "", kNow));
  EXPECT_FALSE(guard.accept(stamp("ahead", 1, kNow + 120 * kSecond), "", kNow));
  EXPECT_TRUE(guard.accept(stamp("fresh", 1, kNow - 59 * kSecond), "", kNow));
  // forgotten once quiet for twice the limit, and still refused: too old by then
  EXPECT_TRUE(guard.accept(stamp("other", 1, kNow + 200 * kSecond), "", kNow + 200 * kSecond));
  EXPECT_FALSE(guard.accept(stamp("fresh", 2, kNow - 58 * kSecond), "", kNow + 200 * kSecond));
}

TEST(ReplayGuard, ARequestOlderThanOneTakenOfTheSameInstanceIsRefused) {
  ReplayGuard guard(ReplayGuard::Mode::kRequest);
  // a submission the coordinator never took (seq 7), then the cli's resend of it (seq 9)
  EXPECT_TRUE(guard.accept(stamp("cli", 9), "job/cli/1", kNow));
  EXPECT_FALSE(guard.accept(stamp("cli", 7), "job/cli/1", kNow));
  // another submission of the same writer, older but of another instance, is in order
  EXPECT_TRUE(guard.accept(stamp("cli", 8), "job/cli/2", kNow));
  // and the age limit holds as for kWork
  EXPECT_FALSE(guard.accept(stamp("cli", 20, kNow - 120 * kSecond), "job/cli/3", kNow));
}

TEST(ReplayGuard, HistoryAnOlderStatusOfTheSameJobIsRefusedWhateverItsAge) {
  ReplayGuard guard(ReplayGuard::Mode::kHistory);
  // a late joiner's history: old statuses of other jobs, in any order
  EXPECT_TRUE(guard.accept(stamp("c", 900, kNow - 3600 * kSecond), "job-b", kNow));
  EXPECT_TRUE(guard.accept(stamp("c", 100, kNow - 7200 * kSecond), "job-a", kNow));
  EXPECT_TRUE(guard.accept(stamp("c", 901), "job-b", kNow));
  EXPECT_FALSE(guard.accept(stamp("c", 901), "job-b", kNow));
  EXPECT_FALSE(guard.accept(stamp("c", 900), "job-b", kNow));
}

}  // namespace
}  // namespace crashsweep::service
