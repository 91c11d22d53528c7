#include "vpp_sim/lens_distortion.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vpp_sim {

LensDistortion::LensDistortion(const vpp_world::PinholeIntrinsics& render,
                               const vpp_world::PinholeIntrinsics& lens, const std::array<double, 5>& d)
    : width_(lens.width), height_(lens.height) {
  if (render.width != lens.width || render.height != lens.height || lens.width <= 0 || lens.height <= 0)
    throw std::invalid_argument("lens distortion: the lens's image size differs from the render's");
  if (!(render.fx > 0 && render.fy > 0 && lens.fx > 0 && lens.fy > 0))
    throw std::invalid_argument("lens distortion: focal lengths must be above 0");
  std::vector<cv::Point2f> pixels;
  pixels.reserve(static_cast<size_t>(width_) * height_);
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) pixels.emplace_back(static_cast<float>(u), static_cast<float>(v));
  const cv::Matx33d k(lens.fx, 0, lens.cx, 0, lens.fy, lens.cy, 0, 0, 1);
  const cv::Matx33d p(render.fx, 0, render.cx, 0, render.fy, render.cy, 0, 0, 1);
  std::vector<cv::Point2f> sources;
  // Iterated to 1e-10 (normalised): the default 10 steps leave tenths of a pixel at the corners.
  cv::undistortPoints(pixels, sources, k, std::vector<double>(d.begin(), d.end()), cv::noArray(), p,
                      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 100, 1e-10));
  map_u_.resize(sources.size());
  map_v_.resize(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) map_u_[i] = sources[i].x, map_v_[i] = sources[i].y;
  fixed_xy_.resize(2 * sources.size());
  fixed_frac_.resize(sources.size());
  cv::Mat xy(height_, width_, CV_16SC2, fixed_xy_.data()),
      frac(height_, width_, CV_16UC1, fixed_frac_.data());
  cv::convertMaps(cv::Mat(height_, width_, CV_32F, map_u_.data()),
                  cv::Mat(height_, width_, CV_32F, map_v_.data()), xy, frac, CV_16SC2);
  CV_Assert(xy.data == reinterpret_cast<uchar*>(fixed_xy_.data()));  // written in place
}

std::array<float, 2> LensDistortion::source(int u, int v) const {
  const size_t i = static_cast<size_t>(v) * width_ + u;
  return {map_u_[i], map_v_[i]};
}

void LensDistortion::apply(const RgbImage& ideal, RgbImage* out) const {
  if (ideal.width != width_ || ideal.height != height_)
    throw std::invalid_argument("lens distortion: the frame's size is not the lens's");
  out->width = width_, out->height = height_;
  out->data.resize(ideal.data.size());
  const cv::Mat src(height_, width_, CV_8UC3, const_cast<uint8_t*>(ideal.data.data()));
  cv::Mat dst(height_, width_, CV_8UC3, out->data.data());
  const cv::Mat xy(height_, width_, CV_16SC2, const_cast<int16_t*>(fixed_xy_.data()));
  const cv::Mat frac(height_, width_, CV_16UC1, const_cast<uint16_t*>(fixed_frac_.data()));
  cv::remap(src, dst, xy, frac, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0, 0, 0));
}

}  // namespace vpp_sim
