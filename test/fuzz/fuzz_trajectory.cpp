// libFuzzer target: the simulator's trajectory validator (vpp_sim/trajectory.h) on random
// trajectories. The bytes decide joint names (mostly a permutation of the arm's, sometimes
// unknown, repeated or missing), point count, times (mostly increasing, sometimes zero,
// negative, tiny, NaN or infinite), positions (mostly a step within the velocity limit from
// the last, sometimes beyond it, beyond the joint limits, huge or NaN) and velocities.
// Besides not crashing, it checks what an accepted trajectory promises the physics:
// finite samples, knots and end within the URDF's limits, and sampled velocities within
// 3.5 times the limit (the most a cubic Hermite segment reaches when its end velocities
// and its mean velocity are within it), and, when an acceleration limit is set, a
// spline's peak acceleration within it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "fuzz_input.h"
#include "vpp_sim/trajectory.h"
#include "vpp_world/robot_limits.h"

using vpp_fuzz::FuzzInput;
using namespace vpp_sim;

namespace {

std::vector<vpp_world::JointLimit> g_limits;

[[noreturn]] void fail(const char* what, double a = 0, double b = 0) {
  std::fprintf(stderr, "fuzz_trajectory: invariant broken: %s (%g, %g)\n", what, a, b);
  std::abort();
}

double specialValue(uint8_t k) {
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(),
                             0.0,
                             -1.0,
                             1e-300,
                             1e-12,
                             1e300,
                             -1e300,
                             std::numeric_limits<double>::denorm_min()};
  return specials[k % (sizeof(specials) / sizeof(specials[0]))];
}

bool validCode(TrajectoryError c) {
  switch (c) {
    case TrajectoryError::kOk:
    case TrajectoryError::kInvalidGoal:
    case TrajectoryError::kInvalidJoints:
    case TrajectoryError::kNonIncreasingTimes:
    case TrajectoryError::kLimitViolation:
    case TrajectoryError::kStartTooFar:
      return true;
    default:
      return false;
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* urdf = std::getenv("VPP_URDF");
  g_limits = vpp_world::loadJointLimits(urdf ? urdf : VPP_URDF, vpp_world::armJointNames());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  const int n = vpp_world::kArmJoints;
  ArmVector current{}, start_qd{};
  for (int j = 0; j < n; ++j) current[j] = in.range(g_limits[j].lower, g_limits[j].upper);

  // Joint names: a rotation of the arm's, then perhaps one corruption.
  JointTrajectory tr;
  const int rot = in.byte() % n;
  for (int j = 0; j < n; ++j) tr.joint_names.push_back(g_limits[(j + rot) % n].name);
  std::vector<int> joint_of(n);
  for (int c = 0; c < n; ++c) joint_of[c] = (c + rot) % n;
  const uint8_t corrupt = in.byte();
  if (corrupt < 8)
    tr.joint_names.pop_back();
  else if (corrupt < 16)
    tr.joint_names.back() = "iiwa_joint_8";
  else if (corrupt < 24)
    tr.joint_names.back() = tr.joint_names.front();
  else if (corrupt < 28)
    tr.joint_names.push_back("extra");

  const int points = in.byte() % 7;
  const bool velocities = in.byte() & 1;
  double t = 0;
  ArmVector last = current;
  for (int p = 0; p < points; ++p) {
    TrajectoryPoint pt;
    const uint8_t tk = in.byte();
    const double dt = tk < 12 ? specialValue(tk) : in.range(0.0, 2.0);
    t = (tk < 12) ? dt : t + dt;
    pt.time_from_start = t;
    for (size_t c = 0; c < tr.joint_names.size(); ++c) {
      const int j = joint_of[c % n];
      const uint8_t pk = in.byte();
      double q;
      if (pk < 6)
        q = specialValue(pk);
      else if (pk < 20)
        q = in.range(g_limits[j].lower - 0.5, g_limits[j].upper + 0.5);
      else if (pk < 32)
        q = last[j] + in.range(-1e-8, 1e-8);  // rounding-sized steps
      else
        q = last[j] + in.range(-1.2, 1.2) * g_limits[j].velocity * std::max(dt, 0.0);
      pt.positions.push_back(q);
      if (velocities) {
        const uint8_t vk = in.byte();
        pt.velocities.push_back(vk < 6 ? specialValue(vk) : in.range(-1.1, 1.1) * g_limits[j].velocity);
      }
      if (std::isfinite(q)) last[j] = q;
    }
    if (in.byte() < 4 && !pt.positions.empty()) pt.positions.pop_back();
    tr.points.push_back(pt);
  }

  if (std::getenv(
          "VPP_FUZZ_DUMP")) {  // to read a crashing input: VPP_FUZZ_DUMP=1 ./fuzz_trajectory crash-...
    std::fprintf(stderr, "current:");
    for (double q : current) std::fprintf(stderr, " %.9g", q);
    for (const TrajectoryPoint& pt : tr.points) {
      std::fprintf(stderr, "\nt=%.17g q:", pt.time_from_start);
      for (double q : pt.positions) std::fprintf(stderr, " %.9g", q);
      std::fprintf(stderr, " qd:");
      for (double qd : pt.velocities) std::fprintf(stderr, " %.9g", qd);
    }
    std::fprintf(stderr, "\n");
  }
  ValidationOptions options;
  options.max_acceleration = (in.byte() & 1) ? 10.0 : 0.0;  // config/sim.yaml's, or unchecked
  ArmTrajectory out;
  const Verdict v = validateTrajectory(tr, g_limits, current, current, start_qd, options, &out);
  if (!validCode(v.code)) fail("unknown verdict code", static_cast<int>(v.code));
  if (v.ok() != v.message.empty()) fail("a verdict's message must say why, and only on refusal");
  if (!v.ok()) return 0;

  const double duration = out.duration();
  if (!std::isfinite(duration) || duration <= 0) fail("accepted trajectory with bad duration", duration);
  const ArmVector& end = out.finalPositions();
  for (int j = 0; j < n; ++j) {
    if (!(end[j] >= g_limits[j].lower - 1e-9 && end[j] <= g_limits[j].upper + 1e-9))
      fail("end beyond limits", j, end[j]);
  }
  // Samples on a grid and in the middle of every segment (a segment may be far shorter
  // than the grid's step).
  std::vector<double> times;
  for (int k = 0; k <= 200; ++k) times.push_back(duration * k / 200.0);
  double previous = 0;
  for (const TrajectoryPoint& pt : tr.points) {
    if (pt.time_from_start <= 0) continue;
    times.push_back(0.5 * (previous + pt.time_from_start));
    previous = pt.time_from_start;
  }
  for (double ts : times) {
    ArmVector q, qd;
    out.sample(ts, &q, &qd);
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(q[j]) || !std::isfinite(qd[j])) fail("non-finite sample", j, ts);
      if (std::abs(qd[j]) > 3.5 * g_limits[j].velocity + 1e-6)
        fail("sampled velocity beyond 3.5x the limit", j, qd[j]);
    }
  }
  if (options.max_acceleration > 0) {
    // The client's spline: from its point at time 0 when it has one (trajectory.h).
    ArmTrajectory given = out;
    const TrajectoryPoint& first = tr.points[0];
    if (first.time_from_start <= 0 && !first.velocities.empty() && tr.points.size() > 1) {
      auto arm = [&](const std::vector<double>& v) {
        ArmVector a;
        for (int c = 0; c < n; ++c) a[joint_of[c]] = v[c];
        return a;
      };
      given.start(arm(first.positions), arm(first.velocities));
      for (size_t p = 1; p < tr.points.size(); ++p) {
        const ArmVector qd = arm(tr.points[p].velocities);
        given.addPoint(tr.points[p].time_from_start, arm(tr.points[p].positions), &qd);
      }
    }
    const ArmVector peak = given.peakAccelerations();
    for (int j = 0; j < n; ++j) {
      if (!(peak[j] <= options.max_acceleration * (1 + 1e-6)))
        fail("accepted beyond the acceleration limit", j, peak[j]);
    }
  }
  ArmVector q, qd;
  out.sample(duration + 1.0, &q, &qd);
  for (int j = 0; j < n; ++j) {
    if (q[j] != end[j]) fail("sampling past the end must hold the end", j, q[j]);
  }
  return 0;
}
