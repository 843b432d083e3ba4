#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

#include "util/json_writer.hpp"

namespace capek {
namespace {

TEST(JsonWriter, NestedStructuresAndSeparators) {
  JsonWriter j;
  j.begin_object().key("a").value(1).key("b").begin_array().value(1.5).value(true).end_array();
  j.key("c").begin_object().key("d").value("x").end_object().end_object();
  EXPECT_EQ(j.str(), R"({"a":1,"b":[1.5,true],"c":{"d":"x"}})");
}

TEST(JsonWriter, NumbersRoundTripAndNonFiniteIsNull) {
  const double v = 0.1 + 0.2;
  EXPECT_EQ(std::strtod(JsonWriter::number(v).c_str(), nullptr), v);
  EXPECT_EQ(JsonWriter::number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(JsonWriter::number(-std::numeric_limits<double>::infinity()), "null");
}

TEST(JsonWriter, StringsAreEscaped) {
  EXPECT_EQ(JsonWriter::quote("a\"b\\c\nd\x01"), R"("a\"b\\c\nd\u0001")");
}

}  // namespace
}  // namespace capek
