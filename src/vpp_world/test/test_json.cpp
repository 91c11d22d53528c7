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

TEST(Json, AValueIsWrittenOnceWithItsKeysInOrderAndNonFiniteNumbersAsNull) {
  vpp_world::Json planner = vpp_world::Json::object();
  planner.set("runs", 20).set("valid_rate", 1.0).set("median_ms", NAN).set("name", "rrt \"connect\"");
  vpp_world::Json summary = vpp_world::Json::object();
  summary.set("rrtconnect", planner)
      .set("seed_table", vpp_world::Json::arrayOf(std::vector<double>{13.03, 8.19}))
      .set("empty", vpp_world::Json::array())
      .set("ok", true);
  EXPECT_EQ(summary.dump(0),
            "{\"rrtconnect\": {\"runs\": 20, \"valid_rate\": 1, \"median_ms\": null, \"name\": \"rrt "
            "\\\"connect\\\"\"}, "
            "\"seed_table\": [13.03, 8.19], \"empty\": [], \"ok\": true}");
  EXPECT_EQ(vpp_world::Json::arrayOf(std::vector<int>{1, 2}).dump(2), "[\n  1,\n  2\n]\n");
}
