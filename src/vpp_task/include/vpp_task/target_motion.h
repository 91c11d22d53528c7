// The motion of a target the arm must meet: a constant-velocity Kalman filter per axis
// (state: position and velocity; process noise: white acceleration; measurement: position),
// fed with measurements at any times, predicting the position at any later time. The task
// tracks a cube on the belt with it from the images (N = 3, world positions of its centre) or
// the belt from its encoder (N = 1, metres of travel).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace vpp_task {

struct MotionFilterParams {
  // m/s^2: the target's acceleration as white noise. Larger follows a change of speed
  // sooner and filters measurement noise less.
  double acceleration_noise = 0.01;
  double measurement_noise = 0.0003;  // m: one measurement's standard deviation
  double initial_speed_sigma = 0.5;   // m/s: before a second measurement
};

template <int N>
class ConstantVelocityFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  explicit ConstantVelocityFilter(const MotionFilterParams& p = {}) : p_(p) {}

  void reset() { measurements_ = 0; }
  // A first measurement `z` at `t` with a known velocity `v` (its standard deviation `v_sigma`).
  void start(double t, const Vector& z, const Vector& v, double v_sigma) {
    x_ = z, v_ = v, t_ = t;
    for (auto& c : cov_) c = {p_.measurement_noise * p_.measurement_noise, 0, v_sigma * v_sigma};
    measurements_ = 1;
  }
  int measurements() const { return measurements_; }
  double lastTime() const { return t_; }

  // A measured position at time t (s); a time earlier than the last measurement's is refused.
  bool update(double t, const Vector& z) {
    if (!z.allFinite() || !std::isfinite(t)) return false;
    if (measurements_ == 0) {
      x_ = z, v_.setZero();
      for (auto& c : cov_)
        c = {p_.measurement_noise * p_.measurement_noise, 0, p_.initial_speed_sigma * p_.initial_speed_sigma};
      t_ = t;
      ++measurements_;
      return true;
    }
    if (t < t_) return false;
    const double dt = t - t_, q = p_.acceleration_noise * p_.acceleration_noise,
                 r = p_.measurement_noise * p_.measurement_noise;
    for (int i = 0; i < N; ++i) {
      // Predict: x += v dt; P = F P F' + Q (white acceleration, continuous).
      auto& c = cov_[i];  // {Ppp, Ppv, Pvv}
      x_[i] += v_[i] * dt;
      const double pp = c[0] + 2 * dt * c[1] + dt * dt * c[2] + q * dt * dt * dt / 3;
      const double pv = c[1] + dt * c[2] + q * dt * dt / 2;
      const double vv = c[2] + q * dt;
      // Update with the position.
      const double s = pp + r, kp = pp / s, kv = pv / s, innovation = z[i] - x_[i];
      x_[i] += kp * innovation;
      v_[i] += kv * innovation;
      c = {(1 - kp) * pp, (1 - kp) * pv, vv - kv * pv};
    }
    t_ = t;
    ++measurements_;
    return true;
  }

  // s: the filter's time constant at steady state when measured every `sample_period` s,
  // (R / q)^(1/4) with R = measurement_noise^2 sample_period and q = acceleration_noise^2
  // (the continuous constant-velocity filter's natural frequency is its inverse, its damping
  // 1/sqrt(2)).
  double timeConstant(double sample_period) const {
    const double r = p_.measurement_noise * p_.measurement_noise * sample_period;
    return std::pow(r / (p_.acceleration_noise * p_.acceleration_noise), 0.25);
  }

  Vector position(double t) const { return x_ + v_ * (t - t_); }  // predicted at t
  const Vector& velocity() const { return v_; }
  // The standard deviation of position(t) along axis i.
  double positionSigma(double t, int i = 0) const {
    const double dt = t - t_, q = p_.acceleration_noise * p_.acceleration_noise;
    const auto& c = cov_[i];
    return std::sqrt(std::max(0.0, c[0] + 2 * dt * c[1] + dt * dt * c[2] + q * std::abs(dt * dt * dt) / 3));
  }

 private:
  MotionFilterParams p_;
  int measurements_ = 0;
  double t_ = 0;
  Vector x_ = Vector::Zero(), v_ = Vector::Zero();
  std::array<std::array<double, 3>, N> cov_{};
};

using BeltFilter = ConstantVelocityFilter<1>;
using TargetFilter = ConstantVelocityFilter<3>;

}  // namespace vpp_task
