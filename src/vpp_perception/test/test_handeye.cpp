// Eye-in-hand calibration on synthetic exact and noisy samples.
#include <gtest/gtest.h>

#include <random>

#include "vpp_perception/handeye.h"

using namespace vpp_perception;

namespace {

// A mount 5 mm and 2 deg off a nominal one, a target on the table, hand poses from the
// calibration's own view generator (camera looking at the target).
struct HandEyeScene {
  Eigen::Isometry3d hand_T_camera, base_T_target;
  std::vector<HandEyeSample> samples;
};

HandEyeScene makeScene(int n, double noise_mm, double noise_deg, unsigned seed) {
  HandEyeScene s;
  s.hand_T_camera = Eigen::Translation3d(0.065, 0.005, 0.075) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                    Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d(1, 2, 0.5).normalized());
  s.base_T_target = Eigen::Translation3d(0.55, 0.02, 0.15) *
                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  Eigen::Matrix3d down;
  down << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  for (const Eigen::Isometry3d& base_T_camera : handEyeViews(s.base_T_target.translation(), n, down)) {
    HandEyeSample h;
    h.base_T_hand = base_T_camera * s.hand_T_camera.inverse();
    h.camera_T_target = base_T_camera.inverse() * s.base_T_target;
    const Eigen::Vector3d dt(g(rng), g(rng), g(rng)), dr(g(rng), g(rng), g(rng));
    h.camera_T_target = h.camera_T_target * Eigen::Translation3d(noise_mm / 1e3 * dt) *
                        Eigen::AngleAxisd(noise_deg * M_PI / 180 * dr.norm(), dr.normalized());
    s.samples.push_back(h);
  }
  return s;
}

}  // namespace

TEST(HandEye, ExactSamplesRecoverTheMountTo1e6) {
  for (int n : {4, 6, 12, 20}) {
    const HandEyeScene s = makeScene(n, 0, 0, 1);
    const HandEyeResult r = calibrateEyeInHand(s.samples);
    ASSERT_TRUE(r.ok) << r.why;
    EXPECT_EQ(r.poses, n);
    EXPECT_LT(translationErrorMm(r.hand_T_camera, s.hand_T_camera), 1e-6 * 1e3) << n << " poses";
    EXPECT_LT(rotationErrorDeg(r.hand_T_camera, s.hand_T_camera), 1e-6 * 180 / M_PI) << n << " poses";
    EXPECT_LT(r.residual_mm, 1e-6);
    EXPECT_LT(r.residual_deg, 1e-6);
  }
}

TEST(HandEye, NoisySamplesGiveResidualsAndAnErrorThatFallsWithMorePoses) {
  double err6 = 0, err20 = 0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const HandEyeResult r6 = calibrateEyeInHand(makeScene(6, 0.3, 0.05, seed).samples);
    const HandEyeScene s = makeScene(20, 0.3, 0.05, seed);
    const HandEyeResult r20 = calibrateEyeInHand(s.samples);
    ASSERT_TRUE(r6.ok && r20.ok);
    EXPECT_GT(r20.residual_mm, 0.05);
    err6 += translationErrorMm(r6.hand_T_camera, s.hand_T_camera);
    err20 += translationErrorMm(r20.hand_T_camera, s.hand_T_camera);
  }
  EXPECT_LT(err20, err6);
  EXPECT_LT(err20 / 10, 1.0);
}

TEST(HandEye, AWrongMountShowsInTheResiduals) {
  const HandEyeScene s = makeScene(12, 0, 0, 1);
  double mm = 0, deg = 0;
  handEyeResiduals(s.samples, s.hand_T_camera * Eigen::Translation3d(0.005, 0, 0), &mm, &deg);
  EXPECT_GT(mm, 1.0);
}

TEST(HandEye, TooFewOrBrokenSamplesAreRefusedWithAReason) {
  HandEyeScene s = makeScene(2, 0, 0, 1);
  HandEyeResult r = calibrateEyeInHand(s.samples);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("at least 3"), std::string::npos) << r.why;
  s = makeScene(6, 0, 0, 1);
  s.samples[2].camera_T_target.translation().x() = std::nan("");
  r = calibrateEyeInHand(s.samples);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("finite"), std::string::npos) << r.why;
}
