#include <gtest/gtest.h>

#include <limits>

#include "vpp_world/json.h"

TEST(Json, StringsAreEscaped) {
  using vpp_world::jsonString;
  EXPECT_EQ(jsonString("placed"), "\"placed\"");
  EXPECT_EQ(jsonString("a \"quoted\" word"), "\"a \\\"quoted\\\" word\"");
  EXPECT_EQ(jsonString("C:\\path\nnext\tcol"), "\"C:\\\\path\\nnext\\tcol\"");
  EXPECT_EQ(jsonString(std::string("bell\x07", 5)), "\"bell\\u0007\"");
  EXPECT_EQ(jsonString("0.5 mm \xc2\xb0"), "\"0.5 mm \xc2\xb0\"");  // UTF-8 passes through
}

TEST(Json, NumbersThatAreNotFiniteAreNull) {
  using vpp_world::jsonNumber;
  EXPECT_EQ(jsonNumber(0.25), "0.25");
  EXPECT_EQ(jsonNumber(-1), "-1");
  EXPECT_EQ(jsonNumber(std::nan("")), "null");
  EXPECT_EQ(jsonNumber(std::numeric_limits<double>::infinity()), "null");
}
