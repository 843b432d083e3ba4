// The rules capek, capek-sim and the console share: the --fri version's spelling and the session
// period a loop may answer (the simulated controller's use of it: test_fri_session.cpp).
#include <gtest/gtest.h>

#include "fri/fri_link.hpp"

namespace capek::fri {
namespace {

TEST(FriVersion, ParsesTheSpellingsOfBothSchemas) {
  for (const char* v : {"1.14", "1.15", "1.16"}) {
    Version out = Version::V2_7;
    std::string error = "untouched";
    EXPECT_TRUE(parse_version(v, out, &error)) << v;
    EXPECT_EQ(out, Version::V1_15) << v;
    EXPECT_EQ(error, "untouched");
  }
  Version out = Version::V1_15;
  EXPECT_TRUE(parse_version("2.7", out, nullptr));
  EXPECT_EQ(out, Version::V2_7);
  // What to_string says parses back to the same version.
  for (Version v : {Version::V1_15, Version::V2_7}) {
    Version back = v == Version::V2_7 ? Version::V1_15 : Version::V2_7;
    EXPECT_TRUE(parse_version(to_string(v), back, nullptr));
    EXPECT_EQ(back, v);
  }
}

TEST(FriVersion, RefusesAnythingElseAndSaysWhatItExpects) {
  for (const char* v : {"3.0", "", "2.7 ", "1.15.0", "2", "v2.7", "1.17", "--fri"}) {
    Version out = Version::V2_7;
    std::string error;
    EXPECT_FALSE(parse_version(v, out, &error)) << v;
    EXPECT_EQ(out, Version::V2_7) << "unchanged when refused: " << v;
    EXPECT_EQ(error, std::string("expected 1.14, 1.15, 1.16 or 2.7, got '") + v + "'");
  }
  Version out = Version::V1_15;
  EXPECT_FALSE(parse_version("9", out, nullptr));  // no reason asked for
}

TEST(FriSessionPeriod, EqualPeriodsMatch) {
  Phrase why = std::string("untouched");
  EXPECT_TRUE(session_period_matches(0.01, 0.01, &why));
  EXPECT_TRUE(session_period_matches(0.002 * 5, 0.01, &why));  // sendPeriod × receiveMultiplier, in floating point
  EXPECT_TRUE(session_period_matches(0.005, 0.005 + 1e-10, &why));
  EXPECT_EQ(to_string(why), "untouched");
  EXPECT_TRUE(session_period_matches(0.001, 0.001));
}

TEST(FriSessionPeriod, AnotherPeriodIsRefusedNamingBoth) {
  Phrase why;
  EXPECT_FALSE(session_period_matches(0.005, 0.01, &why));
  EXPECT_EQ(to_string(why), "the robot's FRI period is 5 ms, the loop's 10 ms");
  EXPECT_FALSE(session_period_matches(0.02, 0.01, &why));
  EXPECT_EQ(to_string(why), "the robot's FRI period is 20 ms, the loop's 10 ms");
  EXPECT_FALSE(session_period_matches(0.0025, 0.002, &why));
  EXPECT_EQ(to_string(why), "the robot's FRI period is 2.5 ms, the loop's 2 ms");
  EXPECT_FALSE(session_period_matches(0.01 + 1e-8, 0.01));  // 10 ns off is another period
}

}  // namespace
}  // namespace capek::fri
