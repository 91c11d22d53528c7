#include "vpp_motion/planner.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "vpp_motion/path_check.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace vpp_motion {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class ClearanceChecker : public ob::StateValidityChecker {
 public:
  ClearanceChecker(const ob::SpaceInformationPtr& si, const CollisionModel& m, std::shared_ptr<double> margin)
      : ob::StateValidityChecker(si), model_(m), margin_(std::move(margin)) {}
  bool isValid(const ob::State* s) const override {
    return si_->satisfiesBounds(s) && model_.isFree(toArm(s), *margin_);
  }
  double clearance(const ob::State* s) const override { return model_.clearance(toArm(s)); }

 private:
  const CollisionModel& model_;
  std::shared_ptr<double> margin_;
};

// Motions checked without gaps (path_check.h), keeping half the margin.
class GaplessMotionValidator : public ob::MotionValidator {
 public:
  GaplessMotionValidator(const ob::SpaceInformationPtr& si, const CollisionModel& m,
                         std::shared_ptr<double> margin)
      : ob::MotionValidator(si), model_(m), margin_(std::move(margin)) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!si_->isValid(s2)) {
      ++invalid_;
      return false;
    }
    const bool ok = checkSegment(model_, toArm(s1), toArm(s2), 0.5 * *margin_).free;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last) const override {
    const SegmentCheck c = checkSegment(model_, toArm(s1), toArm(s2), 0.5 * *margin_);
    if (c.free && si_->isValid(s2)) {
      ++valid_;
      return true;
    }
    ++invalid_;
    if (last.first) {
      // The last checked configuration before the failure.
      const double t = std::max(0.0, c.fraction);
      si_->getStateSpace()->interpolate(s1, s2, t, last.first);
      last.second = t;
    }
    return false;
  }

 private:
  const CollisionModel& model_;
  std::shared_ptr<double> margin_;
};

}  // namespace

const char* motionErrorName(MotionError e) {
  switch (e) {
    case MotionError::kOk:
      return "OK";
    case MotionError::kInvalidRequest:
      return "INVALID_REQUEST";
    case MotionError::kStartInCollision:
      return "START_IN_COLLISION";
    case MotionError::kGoalInCollision:
      return "GOAL_IN_COLLISION";
    case MotionError::kUnreachable:
      return "UNREACHABLE";
    case MotionError::kNoPath:
      return "NO_PATH";
    case MotionError::kCartesianBroken:
      return "CARTESIAN_BROKEN";
  }
  return "?";
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = {"baseline_prm", "prm",        "prmstar",
                                                 "lazyprmstar",  "rrtconnect", "bitstar"};
  return names;
}

bool isKnownPlanner(const std::string& name) {
  const auto& n = plannerNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

bool isOptimizingPlanner(const std::string& name) {
  return name == "prmstar" || name == "lazyprmstar" || name == "bitstar";
}

ArmVector toArm(const ob::State* s) {
  ArmVector q;
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  for (size_t i = 0; i < q.size(); ++i) q[i] = v->values[i];
  return q;
}

void fromArm(const ArmVector& q, ob::State* s) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  for (size_t i = 0; i < q.size(); ++i) v->values[i] = q[i];
}

std::vector<ArmVector> toPath(const og::PathGeometric& path) {
  std::vector<ArmVector> out;
  for (size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toArm(path.getState(i)));
  return out;
}

MotionPlanner::MotionPlanner(const Kinematics& kin, CollisionModel& model,
                             const BaselinePrmParams& baseline_prm, unsigned rng_seed)
    : kin_(kin),
      model_(model),
      seed_params_(baseline_prm),
      margin_(std::make_shared<double>(0.02)),
      rng_(rng_seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // OMPL's seed can be set once per process, before its first random number.
  static bool seeded = false;
  if (!seeded) ompl::RNG::setSeed(rng_seed);
  seeded = true;
  auto space = std::make_shared<ob::RealVectorStateSpace>(vpp_world::kArmJoints);
  ob::RealVectorBounds bounds(vpp_world::kArmJoints);
  for (int i = 0; i < vpp_world::kArmJoints; ++i) {
    bounds.setLow(i, kin.limits()[i].lower);
    bounds.setHigh(i, kin.limits()[i].upper);
  }
  space->setBounds(bounds);
  setup_ = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr si = setup_->getSpaceInformation();
  si->setStateValidityChecker(std::make_shared<ClearanceChecker>(si, model_, margin_));
  si->setMotionValidator(std::make_shared<GaplessMotionValidator>(si, model_, margin_));
  si->setup();
}

ompl::geometric::SimpleSetupPtr MotionPlanner::simpleSetup(double margin) {
  *margin_ = margin;
  return setup_;
}

const BaselineRoadmap& MotionPlanner::seedRoadmap() {
  if (!baseline_planner_) makePlanner("baseline_prm");
  return baseline_planner_->roadmap();
}

ob::PlannerPtr MotionPlanner::makePlanner(const std::string& name) {
  const ob::SpaceInformationPtr si = setup_->getSpaceInformation();
  if (name == "baseline_prm") {
    if (!baseline_planner_) {
      BaselinePrmParams p = seed_params_;
      p.margin = *margin_;
      baseline_planner_ = std::make_shared<BaselinePrmPlanner>(si, model_, kin_, p);
      baseline_planner_->setup();
    }
    return baseline_planner_;
  }
  if (name == "prm") return std::make_shared<og::PRM>(si);
  if (name == "prmstar") return std::make_shared<og::PRMstar>(si);
  if (name == "lazyprmstar") return std::make_shared<og::LazyPRMstar>(si);
  if (name == "rrtconnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "bitstar") return std::make_shared<og::BITstar>(si, "kBITstar");
  return nullptr;
}

std::vector<ArmVector> MotionPlanner::smooth(const std::vector<ArmVector>& path, double margin) {
  *margin_ = margin;
  const ob::SpaceInformationPtr si = setup_->getSpaceInformation();
  og::PathGeometric geometric(si);
  ob::State* s = si->allocState();
  for (const auto& q : path) {
    fromArm(q, s);
    geometric.append(s);
  }
  si->freeState(s);
  og::PathSimplifier simplifier(si);
  simplifier.reduceVertices(geometric);
  simplifier.shortcutPath(geometric);
  simplifier.smoothBSpline(geometric, 3);
  auto out = toPath(geometric);
  // Keep the smoothed path only if it is still free (B-spline steps are checked by OMPL,
  // this is the belt to those braces) and not longer.
  if (!pathIsFree(model_, out, 0.5 * margin) || pathJointMotion(out) > pathJointMotion(path) + 1e-9)
    return path;
  return out;
}

PlanOutcome MotionPlanner::planToJoints(const ArmVector& start, const ArmVector& goal, const PlanOptions& o) {
  PlanOutcome r;
  r.goal = goal;
  auto fail = [&](MotionError code, const std::string& msg) {
    r.code = code;
    r.message = msg;
    return r;
  };
  if (!isKnownPlanner(o.planner))
    return fail(MotionError::kInvalidRequest, "unknown planner '" + o.planner + "'");
  if (!(o.timeout_s > 0) || !(o.margin >= 0) || !std::isfinite(o.timeout_s) || !std::isfinite(o.margin))
    return fail(MotionError::kInvalidRequest, "timeout must be > 0 and margin >= 0");
  if (!kin_.withinLimits(start, 1e-6))
    return fail(MotionError::kInvalidRequest, "start is NaN or outside the joint limits");
  if (!kin_.withinLimits(goal, 1e-6))
    return fail(MotionError::kInvalidRequest, "goal is NaN or outside the joint limits");
  const ArmVector s = kin_.clampToLimits(start), g = kin_.clampToLimits(goal);
  ClosestPair worst;
  // Tracking can leave the arm a hair inside the margin where its last plan ended: a start
  // down to half the margin (as planCartesian allows) is planned out of, the whole path
  // keeping at least the clearance the start has.
  double margin = o.margin;
  const double start_clearance = model_.clearance(s, o.margin + 1e-3, &worst);
  if (start_clearance < 0.5 * o.margin)
    return fail(MotionError::kStartInCollision, "start is " + std::to_string(worst.distance) +
                                                    " m from collision (" + worst.first + " vs " +
                                                    worst.second + "), below half the margin");
  if (start_clearance < o.margin) margin = start_clearance - 1e-4;
  if (model_.clearance(g, o.margin + 1e-3, &worst) < o.margin)
    return fail(MotionError::kGoalInCollision, "goal is " + std::to_string(worst.distance) +
                                                   " m from collision (" + worst.first + " vs " +
                                                   worst.second + ")");
  // The straight joint-space line, where it is free, is the quickest path there is: every
  // joint moves once, monotonically, the slowest setting the time.
  if (o.direct_first && checkSegment(model_, s, g, 0.5 * margin).free) {
    r.raw = r.path = {s, g};
    return r;
  }
  auto setup = simpleSetup(margin);
  const ob::SpaceInformationPtr si = setup->getSpaceInformation();
  ob::ScopedState<> a(si), b(si);
  fromArm(s, a.get());
  fromArm(g, b.get());
  setup->clear();
  setup->setStartAndGoalStates(a, b);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // Non-optimising planners stop at the first solution; optimising ones use the budget.
  objective->setCostThreshold(
      isOptimizingPlanner(o.planner) ? ob::Cost(0.0) : ob::Cost(std::numeric_limits<double>::infinity()));
  setup->setOptimizationObjective(objective);
  setup->setPlanner(makePlanner(o.planner));
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup->solve(o.timeout_s);
  r.plan_s = since(t0);
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    return fail(MotionError::kNoPath, std::string("planner ") + o.planner + " found no path in " +
                                          std::to_string(o.timeout_s) + " s (" + status.asString() + ")");
  r.raw = toPath(setup->getSolutionPath());
  const auto t1 = std::chrono::steady_clock::now();
  r.path = o.smooth ? smooth(r.raw, margin) : r.raw;
  r.smooth_s = since(t1);
  return r;
}

PlanOutcome MotionPlanner::planToPose(const ArmVector& start, const Eigen::Isometry3d& tool_goal,
                                      const PlanOptions& o) {
  PlanOutcome r;
  if (!tool_goal.matrix().allFinite()) {
    r.code = MotionError::kInvalidRequest;
    r.message = "the goal pose has NaN or infinite values";
    return r;
  }
  const auto solutions = kin_.solveIkMany(tool_goal, start, 8, IkOptions{}, &rng_);
  if (solutions.empty()) {
    r.code = MotionError::kUnreachable;
    r.message = "no IK solution within the joint limits for the goal pose";
    return r;
  }
  std::vector<ArmVector> free;
  for (const auto& q : solutions)
    if (model_.isFree(q, o.margin)) free.push_back(q);
  if (free.empty()) {
    r.code = MotionError::kGoalInCollision;
    r.message =
        "all " + std::to_string(solutions.size()) + " IK solutions for the goal pose are in collision";
    return r;
  }
  // The nearest solution first; a few more if the planner fails on it.
  for (size_t k = 0; k < std::min<size_t>(free.size(), 3); ++k) {
    r = planToJoints(start, free[k], o);
    if (r.code == MotionError::kOk || r.code == MotionError::kStartInCollision ||
        r.code == MotionError::kInvalidRequest)
      return r;
  }
  return r;
}

}  // namespace vpp_motion
