#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <crashsweep/channels/channel_csv.hpp>

#include "temp_dir.hpp"

namespace crashsweep::channels {
namespace {

ChannelFileRules head_rules() { return ChannelFileRules{{{"a"}, {"ax", "ay", "az"}}, 0.01, 0.0}; }

// a clean 3-axis file of `rows` samples at 10 kHz
std::string three_axis(int rows) {
  std::string text = "time,ax,ay,az\n";
  for (int i = 0; i < rows; ++i) text += fmt::format("{:.4f},{},{},{}\n", i * 1e-4, i, -i, 2 * i);
  return text;
}

// the error for `text`, or a failure if the file was accepted
ChannelFileError refusal(const std::string& text, const ChannelFileRules& rules = head_rules()) {
  const testing::TempDir dir;
  const auto file = dir.write("channel.csv", text);
  try {
    (void)read_channel_csv(file, rules);
  } catch (const ChannelFileError& error) {
    EXPECT_EQ(error.path(), file);
    EXPECT_NE(
        std::string(error.what()).find(file.string() + ":" + std::to_string(error.line()) + ": "),
        std::string::npos);
    return error;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return ChannelFileError("", 0, "");
}

TEST(ChannelCsv, ReadsThreeAxesInAnyOrderWithCommentsAndCrlf) {
  const testing::TempDir dir;
  const auto file = dir.write(
      "ok.csv", "# exported\r\ntime, az ,ax,ay\r\n0,3,1,2\r\n0.0001,6,4,5\r\n\r\n0.0002,9,7,8\r\n");
  const ChannelTable table = read_channel_csv(file, head_rules());
  ASSERT_EQ(table.names.size(), 3u);
  EXPECT_EQ(table.channel("ax").values, (std::vector<double>{1, 4, 7}));
  EXPECT_EQ(table.channel("az").values, (std::vector<double>{3, 6, 9}));
  EXPECT_NEAR(table.channel("ay").sample_rate_hz, 10000.0, 1e-6);
  EXPECT_THROW((void)table.channel("a"), std::out_of_range);
}

TEST(ChannelCsv, RefusesMissingColumns) {
  const auto error = refusal("time,ax,ay\n0,1,2\n0.0001,1,2\n");
  EXPECT_EQ(error.line(), 1u);
  EXPECT_NE(error.reason().find("time,a or time,ax,ay,az"), std::string::npos) << error.reason();
  EXPECT_EQ(refusal("t,a\n0,1\n0.0001,1\n").line(), 1u);
}

TEST(ChannelCsv, RefusesExtraOrRepeatedColumns) {
  EXPECT_EQ(refusal("time,a,ax,ay,az\n0,1,1,1,1\n").line(), 1u);
  EXPECT_EQ(refusal("time,ax,ay,az,extra\n0,1,1,1,1\n").line(), 1u);
  EXPECT_EQ(refusal("time,time,a\n0,0,1\n").line(), 1u);
}

TEST(ChannelCsv, RefusesTextNanAndInfinityWithTheirLine) {
  EXPECT_EQ(refusal("time,a\n0,1\n0.0001,abc\n0.0002,1\n").line(), 3u);
  EXPECT_EQ(refusal("time,a\n0,1\n0.0001,nan\n").line(), 3u);
  EXPECT_EQ(refusal("time,a\n0,1\n0.0001,1\n0.0002,-inf\n").line(), 4u);
  EXPECT_EQ(refusal("time,a\n0,1\n0.0001,1.5e\n").line(), 3u);
  EXPECT_EQ(refusal("time,a\n0,1\n0.0001,\n").line(), 3u);
}

TEST(ChannelCsv, RefusesRowsWithTheWrongFieldCount) {
  EXPECT_EQ(refusal("time,a\n0,1\n0.0001,1,2\n").line(), 3u);
}

TEST(ChannelCsv, RefusesTimeThatDoesNotIncrease) {
  const auto error = refusal("time,a\n0,1\n0.0001,1\n0.0001,1\n0.0003,1\n");
  EXPECT_EQ(error.line(), 4u);
  EXPECT_NE(error.reason().find("does not increase"), std::string::npos);
}

TEST(ChannelCsv, RefusesNonUniformSampling) {
  // a 2 % longer interval on line 5 among 1e-4 s steps
  std::string text = "time,a\n";
  double t = 0.0;
  for (int i = 0; i < 10; ++i) {
    text += fmt::format("{:.7f},1\n", t);
    t += i == 3 ? 1.02e-4 : 1e-4;
  }
  const auto error = refusal(text);
  EXPECT_EQ(error.line(), 6u);
  EXPECT_NE(error.reason().find("not uniform"), std::string::npos);
}

TEST(ChannelCsv, RefusesRecordsShorterThanTheRules) {
  ChannelFileRules rules = head_rules();
  rules.minimum_duration_s = 0.015;
  const auto error = refusal(three_axis(100), rules);  // 9.9 ms
  EXPECT_EQ(error.line(), 101u);
  EXPECT_NE(error.reason().find("at least 0.015 s"), std::string::npos) << error.reason();
  EXPECT_EQ(refusal("time,a\n0,1\n").line(), 2u);
}

TEST(ChannelCsv, RefusesMissingAndEmptyFiles) {
  EXPECT_THROW((void)read_channel_csv("/nonexistent/channel.csv", head_rules()), ChannelFileError);
  EXPECT_EQ(refusal("").line(), 0u);
}

}  // namespace
}  // namespace crashsweep::channels
