// The depth image adapter of perception/detect_parts: what it reads and what it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "vpp_perception/image_message.h"

namespace {

namespace enc = sensor_msgs::image_encodings;

sensor_msgs::CameraInfo info(int w, int h) {
  sensor_msgs::CameraInfo i;
  i.width = w, i.height = h;
  i.K = {500, 0, w / 2.0, 0, 500, h / 2.0, 0, 0, 1};
  return i;
}

sensor_msgs::Image millimetres(int w, int h, const std::vector<uint16_t>& mm) {
  sensor_msgs::Image m;
  m.width = w, m.height = h, m.encoding = enc::TYPE_16UC1, m.step = 2 * w;
  m.data.resize(2 * mm.size());
  std::memcpy(m.data.data(), mm.data(), m.data.size());
  return m;
}

TEST(DepthMessage, MillimetresBecomeMetresAndZeroNoReading) {
  std::vector<float> m;
  std::string why;
  ASSERT_TRUE(
      vpp_perception::depthFromMessage(millimetres(2, 2, {0, 250, 1000, 65535}), info(2, 2), &m, &why))
      << why;
  ASSERT_EQ(m.size(), 4u);
  EXPECT_TRUE(std::isnan(m[0]));
  EXPECT_FLOAT_EQ(m[1], 0.25f);
  EXPECT_FLOAT_EQ(m[2], 1.0f);
  EXPECT_FLOAT_EQ(m[3], 65.535f);
}

TEST(DepthMessage, MetresPassThrough) {
  sensor_msgs::Image img;
  img.width = 2, img.height = 1, img.encoding = enc::TYPE_32FC1, img.step = 8;
  const float v[2] = {0.3f, std::nanf("")};
  img.data.resize(8);
  std::memcpy(img.data.data(), v, 8);
  std::vector<float> m;
  std::string why;
  ASSERT_TRUE(vpp_perception::depthFromMessage(img, info(2, 1), &m, &why)) << why;
  EXPECT_FLOAT_EQ(m[0], 0.3f);
  EXPECT_TRUE(std::isnan(m[1]));
}

TEST(DepthMessage, WrongEncodingSizeDataOrIntrinsicsAreRefusedWithTheReason) {
  std::vector<float> m;
  std::string why;
  sensor_msgs::Image img = millimetres(2, 2, {1, 2, 3, 4});
  img.encoding = enc::RGB8;
  EXPECT_FALSE(vpp_perception::depthFromMessage(img, info(2, 2), &m, &why));
  EXPECT_NE(why.find("rgb8"), std::string::npos) << why;
  EXPECT_FALSE(vpp_perception::depthFromMessage(millimetres(2, 2, {1, 2, 3, 4}), info(4, 2), &m, &why));
  EXPECT_NE(why.find("4x2"), std::string::npos) << why;
  img = millimetres(2, 2, {1, 2, 3, 4});
  img.data.resize(6);
  EXPECT_FALSE(vpp_perception::depthFromMessage(img, info(2, 2), &m, &why));
  EXPECT_NE(why.find("shorter"), std::string::npos) << why;
  sensor_msgs::CameraInfo no_focal = info(2, 2);
  no_focal.K[0] = 0;
  EXPECT_FALSE(vpp_perception::depthFromMessage(millimetres(2, 2, {1, 2, 3, 4}), no_focal, &m, &why));
  EXPECT_NE(why.find("focal"), std::string::npos) << why;
}

}  // namespace
