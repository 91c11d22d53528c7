// The motion estimate: a target at constant speed predicted ahead, a step in speed followed.
#include <gtest/gtest.h>

#include <random>

#include "vpp_task/target_motion.h"

namespace {

using vpp_task::MotionFilterParams;
using vpp_task::TargetFilter;

// A cube on a belt at 0.2 m/s along y, seen at 30 Hz for 1.5 s with 0.3 mm of noise per axis
// (the rendered frames' jitter is less), by a filter of 2 mm/s^2 acceleration noise.
TEST(TargetMotion, AConstantSpeedIsPredictedWithinAMillimetreHalfASecondAhead) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 0.0003);
  MotionFilterParams p;
  p.measurement_noise = 0.0003;
  p.acceleration_noise = 0.002;
  int worst_trial = -1;
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    TargetFilter f(p);
    const Eigen::Vector3d start(0.62, -0.40 + 0.01 * trial, 0.195), v(0, 0.2, 0);
    double t = 0;
    for (int k = 0; k < 45; ++k, t += 1.0 / 30)
      ASSERT_TRUE(f.update(t, start + v * t + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))));
    const double last = t - 1.0 / 30, ahead = last + 0.5;
    const double err = (f.position(ahead) - (start + v * ahead)).norm();
    if (err > worst) worst = err, worst_trial = trial;
    EXPECT_LT(f.positionSigma(last, 1), 0.0003) << "filtered below one measurement's noise";
  }
  EXPECT_LT(worst, 0.001) << "trial " << worst_trial;
}

// The belt steps from 0.1 to 0.2 m/s: the estimate follows within five of its time
// constants (timeConstant, the filter's damping 1/sqrt(2): 5 % left after about four), for
// the default filter and the one above, and does not overshoot by more than a fifth of the step.
TEST(TargetMotion, AStepInSpeedIsFollowedWithinTheFiltersTime) {
  for (const double acceleration_noise : {0.01, 0.002}) {
    MotionFilterParams p;
    p.acceleration_noise = acceleration_noise;
    TargetFilter f(p);
    const double dt = 1.0 / 30, tau = f.timeConstant(dt);
    double y = 0, t = 0, peak = 0;
    for (; t < 3.0; t += dt, y += 0.1 * dt) f.update(t, Eigen::Vector3d(0, y, 0));
    EXPECT_NEAR(f.velocity().y(), 0.1, 0.002);
    double settled_at = -1;
    for (double since = 0; since < 10 * tau; since += dt, t += dt, y += 0.2 * dt) {
      f.update(t, Eigen::Vector3d(0, y, 0));
      peak = std::max(peak, f.velocity().y());
      if (std::abs(f.velocity().y() - 0.2) > 0.005)
        settled_at = -1;
      else if (settled_at < 0)
        settled_at = since;
    }
    std::printf("acceleration noise %.3f m/s^2: time constant %.3f s, within 5 %% after %.3f s\n",
                acceleration_noise, tau, settled_at);
    EXPECT_GE(settled_at, 0);
    EXPECT_LT(settled_at, 5 * tau);
    EXPECT_GT(settled_at, 0.5 * tau) << "a filter, not the last two measurements";
    EXPECT_LT(peak, 0.2 + 0.02);
  }
}

TEST(TargetMotion, BadMeasurementsAreRefusedAndLeaveTheEstimate) {
  TargetFilter f;
  ASSERT_TRUE(f.update(1.0, Eigen::Vector3d(0, 0, 0)));
  ASSERT_TRUE(f.update(1.1, Eigen::Vector3d(0, 0.01, 0)));
  const Eigen::Vector3d before = f.position(1.2);
  EXPECT_FALSE(f.update(1.05, Eigen::Vector3d(0, 0.02, 0))) << "older than the last";
  EXPECT_FALSE(f.update(1.2, Eigen::Vector3d(0, NAN, 0)));
  EXPECT_FALSE(f.update(NAN, Eigen::Vector3d(0, 0.02, 0)));
  EXPECT_EQ(f.measurements(), 2);
  EXPECT_TRUE(f.position(1.2).isApprox(before));
}

}  // namespace
