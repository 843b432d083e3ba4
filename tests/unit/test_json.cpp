// util/json (nlohmann::ordered_json as Capek writes and reads it) and util/number_text.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "util/json.hpp"
#include "util/number_text.hpp"

namespace capek {
namespace {

using Json = nlohmann::ordered_json;

TEST(Json, MembersKeepTheOrderTheyWereAddedInAndTheTextIsOneLine) {
  Json j;
  j["b"] = 1;
  j["a"] = Json::array({1.5, true});
  j["c"]["d"] = "x";
  EXPECT_EQ(json_text(j), R"({"b":1,"a":[1.5,true],"c":{"d":"x"}})");
  const auto back = parse_json(R"({"z": 1, "y": 2, "x": 3})", "t");
  ASSERT_TRUE(back);
  EXPECT_EQ(json_text(*back), R"({"z":1,"y":2,"x":3})");  // the file's order, not sorted
}

TEST(Json, NumbersAreShortestRoundTripAndNonFiniteIsNull) {
  const double v = 0.1 + 0.2;
  EXPECT_EQ(json_text(Json(v)), "0.30000000000000004");
  EXPECT_EQ(std::strtod(json_text(Json(v)).c_str(), nullptr), v);
  EXPECT_EQ(json_text(Json(172.38)), "172.38");
  EXPECT_EQ(json_text(Json(1e-3)), "0.001");
  EXPECT_EQ(json_text(Json(25.0)), "25.0");  // a whole double stays a double
  EXPECT_EQ(json_text(Json(3)), "3");
  EXPECT_EQ(json_text(Json(std::numeric_limits<std::uint64_t>::max())), "18446744073709551615");
  // JSON has no NaN or infinity: null, "no value" (as the hand-written writer before wrote them).
  EXPECT_EQ(json_text(Json(std::numeric_limits<double>::quiet_NaN())), "null");
  EXPECT_EQ(json_text(Json(-std::numeric_limits<double>::infinity())), "null");
  // Every double reads back as itself.
  for (double x : {1.0 / 3, -2.5e-300, 6.02214076e23, 0.017453292519943295, -0.0}) {
    const auto back = parse_json(json_text(Json(x)), "t");
    ASSERT_TRUE(back && back->is_number_float()) << x;
    EXPECT_EQ(back->get<double>(), x);
  }
}

TEST(Json, StringsAreEscapedAndBadUtf8IsReplacedNotThrown) {
  EXPECT_EQ(json_text(Json("a\"b\\c\nd\x01")), R"("a\"b\\c\nd\u0001")");
  EXPECT_EQ(json_text(Json("č")), "\"č\"");  // UTF-8 as it is
  std::string bad = "ab";
  bad += static_cast<char>(0xff);
  EXPECT_EQ(json_text(Json(bad)), "\"ab\xEF\xBF\xBD\"");  // U+FFFD
}

TEST(Json, NumbersOfEigenAndStandardContainers) {
  EXPECT_EQ(json_text(json_numbers(Eigen::Vector3d(1, 2.5, -3))), "[1.0,2.5,-3.0]");
  EXPECT_EQ(json_text(json_numbers(std::array<int, 2>{4, 5})), "[4.0,5.0]");
  EXPECT_EQ(json_text(json_numbers(std::vector<double>{})), "[]");  // an array even when empty
}

TEST(Json, ParseErrorsNameTheSourceLineAndColumn) {
  std::string error;
  EXPECT_FALSE(parse_json("{\n  \"a\": 1,\n  \"b\": tru\n}", "base.json", &error));
  EXPECT_EQ(error.rfind("base.json:3:11: not JSON: ", 0), 0u) << error;  // where it stopped: the newline
  EXPECT_NE(error.find("invalid literal"), std::string::npos) << error;
  EXPECT_EQ(error.find("[json.exception"), std::string::npos) << error;

  EXPECT_FALSE(parse_json("{\"a\": [1, 2", "cut.json", &error));
  EXPECT_EQ(error.rfind("cut.json:1:12: not JSON: ", 0), 0u) << error;
  EXPECT_NE(error.find("unexpected end of input"), std::string::npos) << error;

  // The library's overflow error has no position of its own.
  EXPECT_FALSE(parse_json("[0, 1e400]", "big.json", &error));
  EXPECT_EQ(error.rfind("big.json:1:9: ", 0), 0u) << error;  // the number's last character
  EXPECT_NE(error.find("number overflow"), std::string::npos) << error;

  EXPECT_FALSE(parse_json("", "empty.json", &error));
  EXPECT_EQ(error.rfind("empty.json:1:1: not JSON: ", 0), 0u) << error;
  EXPECT_FALSE(parse_json("{} x", "t", &error));
  EXPECT_EQ(error.rfind("t:1:4: ", 0), 0u) << error;
  EXPECT_FALSE(parse_json("\"\xff\"", "t", &error));  // not UTF-8
  EXPECT_FALSE(parse_json("[1]", "t", nullptr) == std::nullopt);
  EXPECT_FALSE(parse_json("[", "t", nullptr));  // no error asked for: no throw either
}

TEST(NumberText, ShortestRoundTripWithoutJsonsDecorations) {
  EXPECT_EQ(number_text(3.0), "3");
  EXPECT_EQ(number_text(0.01), "0.01");
  EXPECT_EQ(number_text(172.38), "172.38");
  EXPECT_EQ(number_text(1e-5), "1e-05");
  const double v = 0.1 + 0.2;
  EXPECT_EQ(std::strtod(number_text(v).c_str(), nullptr), v);
  EXPECT_EQ(number_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
}

}  // namespace
}  // namespace capek
