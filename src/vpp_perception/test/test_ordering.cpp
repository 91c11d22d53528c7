// Ordering M1..M4 from the dot: every rotation and direction of the input gives the same
// answer; an ambiguous or misplaced dot and a non-convex outline are refused.
#include <gtest/gtest.h>

#include "vpp_perception/ordering.h"

using namespace vpp_perception;

namespace {

// A face seen straight on: M1 top-left on screen, M2 to its right... clockwise on screen.
const Quad kTruth = {Point2(100, 100), Point2(200, 110), Point2(190, 210), Point2(90, 200)};
const Point2 kDot(115, 117);  // near M1, on the diagonal

}  // namespace

TEST(Ordering, AllFourRotationsAndBothDirectionsGiveM1ToM4Clockwise) {
  for (int reversed = 0; reversed < 2; ++reversed) {
    for (int rot = 0; rot < 4; ++rot) {
      Quad in;
      for (int i = 0; i < 4; ++i) in[i] = kTruth[(rot + (reversed ? 4 - i : i)) % 4];
      Quad out;
      FaceStatus why = FaceStatus::kOk;
      ASSERT_TRUE(orderCorners(in, kDot, OrderingOptions{}, &out, &why)) << statusName(why);
      for (int i = 0; i < 4; ++i)
        EXPECT_EQ(out[i], kTruth[i]) << "rotation " << rot << " reversed " << reversed;
    }
  }
  // Clockwise on screen (v down): (M2 - M1) x (M4 - M1) > 0.
  const Point2 a = kTruth[1] - kTruth[0], b = kTruth[3] - kTruth[0];
  EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0);
}

TEST(Ordering, RefusesAnAmbiguousOrMisplacedDotAndANonConvexOutline) {
  Quad out;
  FaceStatus why;
  EXPECT_FALSE(orderCorners(kTruth, Point2(145, 155), OrderingOptions{}, &out, &why)) << "dot at the centre";
  EXPECT_EQ(why, FaceStatus::kAmbiguousDot);
  // A dot beside M1 but off the diagonal cannot be the cube's (its dots sit on it): as a
  // mirrored or wrong model would show.
  EXPECT_FALSE(orderCorners(kTruth, Point2(125, 102), OrderingOptions{}, &out, &why));
  EXPECT_EQ(why, FaceStatus::kAmbiguousDot);
  const Quad bowtie = {kTruth[0], kTruth[2], kTruth[1], kTruth[3]};
  EXPECT_FALSE(orderCorners(bowtie, kDot, OrderingOptions{}, &out, &why));
  EXPECT_EQ(why, FaceStatus::kNotQuad);
}
