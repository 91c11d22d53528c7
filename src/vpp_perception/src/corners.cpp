#include "vpp_perception/corners.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace vpp_perception {
namespace {

// A line n . p = d fitted to points (total least squares).
struct Line {
  Eigen::Vector2d n;
  double d;
};

bool fitLine(const std::vector<Eigen::Vector2d>& pts, Line* line) {
  if (pts.size() < 5) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  line->n = es.eigenvectors().col(0);  // smallest eigenvalue: the normal
  line->d = line->n.dot(mean);
  return true;
}

bool intersect(const Line& a, const Line& b, Eigen::Vector2d* p) {
  Eigen::Matrix2d m;
  m << a.n.transpose(), b.n.transpose();
  if (std::abs(m.determinant()) < 1e-9) return false;
  *p = m.inverse() * Eigen::Vector2d(a.d, b.d);
  return true;
}

// Four rough corners from the outline's polygon approximation.
bool roughCorners(const std::vector<cv::Point>& contour, Quad* q) {
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const double perimeter = cv::arcLength(hull, true);
  for (double eps = 0.01; eps <= 0.1; eps += 0.01) {
    std::vector<cv::Point> poly;
    cv::approxPolyDP(hull, poly, eps * perimeter, true);
    if (poly.size() == 4) {
      for (int i = 0; i < 4; ++i) (*q)[i] = Point2(poly[i].x, poly[i].y);
      return true;
    }
    if (poly.size() < 4) return false;
  }
  return false;
}

}  // namespace

bool refineQuadEdges(const std::function<float(double, double)>& level, const Quad& rough,
                     const EdgeAcceptance& accept, Quad* out) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& c : rough) centre += c / 4;
  const double step = accept.reach_px / 16;
  Line lines[4];
  for (int s = 0; s < 4; ++s) {
    const Eigen::Vector2d a = rough[s], b = rough[(s + 1) % 4];
    const double len = (b - a).norm();
    const Eigen::Vector2d t = (b - a) / len;
    Eigen::Vector2d n(-t.y(), t.x());
    if (n.dot(a - centre) < 0) n = -n;  // outward
    std::vector<Eigen::Vector2d> edge;
    for (double l = 0.1 * len; l <= 0.9 * len; l += 0.5) {
      const Eigen::Vector2d p = a + l * t;
      // Profile from reach_px inside to reach_px outside.
      const int kSteps = 33;
      float prof[kSteps];
      bool ok = true;
      for (int k = 0; k < kSteps; ++k) {
        const Eigen::Vector2d q = p + n * (-accept.reach_px + step * k);
        prof[k] = level(q.x(), q.y());
        ok = ok && prof[k] >= 0;
      }
      if (!ok) continue;
      const float inside = (prof[0] + prof[1] + prof[2]) / 3, outside = (prof[30] + prof[31] + prof[32]) / 3;
      if (inside < accept.inside_min || outside > accept.outside_max ||
          inside - outside < accept.min_contrast)
        continue;
      const float mid = 0.5f * (inside + outside);
      for (int k = 0; k + 1 < kSteps; ++k) {
        if (prof[k] >= mid && prof[k + 1] < mid) {
          const double f = (prof[k] - mid) / (prof[k] - prof[k + 1]);
          edge.push_back(p + n * (-accept.reach_px + step * (k + f)));
          break;
        }
      }
    }
    if (!fitLine(edge, &lines[s])) return false;
  }
  for (int c = 0; c < 4; ++c) {
    Eigen::Vector2d p;
    if (!intersect(lines[(c + 3) % 4], lines[c], &p)) return false;
    (*out)[c] = p;
  }
  return true;
}

namespace {

// Each side where the blueness crosses the level halfway between inside and outside.
bool refineSubpixel(const cv::Mat& rgb, const SegmentationOptions& seg, const Quad& rough, Quad* out) {
  EdgeAcceptance accept;
  accept.inside_min = accept.outside_max = bluenessThreshold(seg);
  return refineQuadEdges([&](double u, double v) { return bluenessAt(rgb, u, v, seg); }, rough, accept, out);
}

bool harrisCorners(const FaceRegion& region, Quad* out) {
  // The region filled (holes closed, as the report's flood fill), in a window around it.
  const cv::Rect box(region.bbox.x - 8, region.bbox.y - 8, region.bbox.width + 16, region.bbox.height + 16);
  cv::Mat filled = cv::Mat::zeros(box.size(), CV_8U);
  std::vector<std::vector<cv::Point>> contour = {region.contour};
  cv::drawContours(filled, contour, 0, 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -box.tl());
  std::vector<cv::Point2f> pts;
  const double min_distance = 0.3 * std::sqrt(region.area);
  cv::goodFeaturesToTrack(filled, pts, 4, 0.01, min_distance, cv::noArray(), 5, true, 0.04);
  if (pts.size() != 4) return false;
  for (auto& p : pts) p += cv::Point2f(static_cast<float>(box.x), static_cast<float>(box.y));
  // Order them around their centroid so they run along the outline.
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts) c += Eigen::Vector2d(p.x, p.y) / 4;
  std::sort(pts.begin(), pts.end(), [&](const cv::Point2f& a, const cv::Point2f& b) {
    return std::atan2(a.y - c.y(), a.x - c.x()) < std::atan2(b.y - c.y(), b.x - c.x());
  });
  for (int i = 0; i < 4; ++i) (*out)[i] = Point2(pts[i].x, pts[i].y);
  return true;
}

}  // namespace

bool findCorners(const FaceRegion& region, const cv::Mat& rgb, const SegmentationOptions& segmentation,
                 const CornerOptions& o, Quad* corners, FaceStatus* why) {
  Quad rough;
  if (!roughCorners(region.contour, &rough)) {
    *why = FaceStatus::kNotQuad;
    return false;
  }
  double shortest = 1e18, longest = 0;
  for (int s = 0; s < 4; ++s) {
    const double len = (rough[(s + 1) % 4] - rough[s]).norm();
    shortest = std::min(shortest, len);
    longest = std::max(longest, len);
  }
  if (shortest < o.min_side_px || shortest / longest < o.edge_on_ratio) {
    *why = FaceStatus::kEdgeOn;
    return false;
  }
  const bool ok = o.method == CornerOptions::Method::kHarris
                      ? harrisCorners(region, corners)
                      : refineSubpixel(rgb, segmentation, rough, corners);
  if (!ok) *why = FaceStatus::kNotQuad;
  return ok;
}

}  // namespace vpp_perception
