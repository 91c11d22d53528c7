#include "vpp_perception/debug_overlay.h"

#include <opencv2/imgproc.hpp>
#include <string>

namespace vpp_perception {

std::vector<cv::Rect> placeLabels(const std::vector<cv::Rect>& wanted) {
  std::vector<cv::Rect> placed;
  for (cv::Rect r : wanted) {
    for (bool moved = true; moved;) {
      moved = false;
      for (const cv::Rect& p : placed) {
        if ((r & p).area() > 0) {
          r.y = p.y + p.height;
          moved = true;
        }
      }
    }
    placed.push_back(r);
  }
  return placed;
}

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kScale = 0.6;
constexpr int kThickness = 2;

struct Label {
  std::string text;
  cv::Scalar colour;
  int ascent;  // px from the box's top to the text's baseline
};

}  // namespace

cv::Mat drawDetections(const cv::Mat& rgb, const Detections& d) {
  cv::Mat canvas = rgb.clone();
  std::vector<Label> labels;
  std::vector<cv::Rect> wanted;
  auto label = [&](const std::string& text, const cv::Point& at, const cv::Scalar& colour) {
    int baseline = 0;
    const cv::Size s = cv::getTextSize(text, kFont, kScale, kThickness, &baseline);
    labels.push_back({text, colour, s.height});
    wanted.emplace_back(at.x, at.y - s.height, s.width, s.height + baseline + 2);
  };
  for (const FaceDetection& f : d.faces) {
    // A candidate that failed early may carry unset (NaN) or wild corners: OpenCV's drawing
    // on such points divides by zero.
    bool drawable = true;
    for (const auto& c : f.corners)
      drawable = drawable && c.allFinite() && std::abs(c.x()) < 4.0 * canvas.cols &&
                 std::abs(c.y()) < 4.0 * canvas.rows;
    if (!drawable) continue;
    const bool ok = f.status == FaceStatus::kOk;
    const cv::Scalar colour = ok ? cv::Scalar(0, 255, 0) : cv::Scalar(255, 255, 0);
    for (int i = 0; i < 4; ++i) {
      const cv::Point a(static_cast<int>(f.corners[i].x()), static_cast<int>(f.corners[i].y()));
      const cv::Point b(static_cast<int>(f.corners[(i + 1) % 4].x()),
                        static_cast<int>(f.corners[(i + 1) % 4].y()));
      cv::line(canvas, a, b, colour, 2, cv::LINE_AA);
      if (ok) label("M" + std::to_string(i + 1), a + cv::Point(4, -4), colour);
    }
    if (!ok)
      label(statusName(f.status),
            cv::Point(static_cast<int>(f.corners[0].x()), static_cast<int>(f.corners[0].y())), colour);
  }
  const std::vector<cv::Rect> boxes = placeLabels(wanted);
  for (size_t k = 0; k < labels.size(); ++k)
    cv::putText(canvas, labels[k].text, cv::Point(boxes[k].x, boxes[k].y + labels[k].ascent), kFont, kScale,
                labels[k].colour, kThickness);
  return canvas;
}

}  // namespace vpp_perception
