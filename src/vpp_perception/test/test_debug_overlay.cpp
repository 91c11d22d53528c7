#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vpp_perception/debug_overlay.h"

using vpp_perception::placeLabels;

TEST(DebugOverlay, LabelsWantedAtTheSamePlaceAreStackedWithoutOverlap) {
  const std::vector<cv::Rect> wanted = {
      {100, 100, 80, 20}, {100, 100, 80, 20}, {110, 105, 60, 20}, {400, 400, 50, 20}};
  const auto placed = placeLabels(wanted);
  ASSERT_EQ(placed.size(), wanted.size());
  for (size_t a = 0; a < placed.size(); ++a)
    for (size_t b = a + 1; b < placed.size(); ++b)
      EXPECT_EQ((placed[a] & placed[b]).area(), 0) << a << " " << b;
  EXPECT_EQ(placed[0], wanted[0]);  // the first stays where it was wanted
  EXPECT_EQ(placed[3], wanted[3]);  // so does one clear of the others
  EXPECT_EQ(placed[1].x, 100);      // moved down only
  EXPECT_GT(placed[1].y, 100);
}

TEST(DebugOverlay, FailedCandidatesAtOneCornerGetReadableStatuses) {
  // Three failed candidates sharing a corner: their status texts must not overlap, so
  // the drawn text covers more rows than one label would.
  const cv::Mat rgb(200, 300, CV_8UC3, cv::Scalar(0, 0, 0));
  vpp_perception::Detections d;
  for (int k = 0; k < 3; ++k) {
    vpp_perception::FaceDetection f;
    f.status = vpp_perception::FaceStatus::kNoDot;
    f.corners = {Eigen::Vector2d(50, 60), Eigen::Vector2d(90 + k, 60), Eigen::Vector2d(90, 100),
                 Eigen::Vector2d(50, 100)};
    d.faces.push_back(f);
  }
  const cv::Mat drawn = vpp_perception::drawDetections(rgb, d);
  cv::Mat ink;
  cv::inRange(drawn, cv::Scalar(255, 255, 0), cv::Scalar(255, 255, 0), ink);
  // Rows crossed by a line of text hold many ink pixels; the outline's sides only a few.
  // Three labels printed over each other fill the rows of one label (and the outline's top
  // and bottom); stacked, they fill three times as many.
  int text_rows = 0;
  for (int y = 0; y < ink.rows; ++y) text_rows += cv::countNonZero(ink.row(y)) > 20;
  int baseline = 0;
  const int one = cv::getTextSize(vpp_perception::statusName(vpp_perception::FaceStatus::kNoDot),
                                  cv::FONT_HERSHEY_SIMPLEX, 0.6, 2, &baseline)
                      .height;
  EXPECT_GT(text_rows, 2 * one) << "the three statuses overlap";
}
