// The outcomes are the action's error codes: a client branches on the number it receives.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "vpp_msgs/PickPlaceResult.h"
#include "vpp_task/outcome.h"

namespace {

using vpp_msgs::PickPlaceResult;
using vpp_task::Outcome;

TEST(Outcome, EveryOutcomeIsTheActionsErrorCodeOfTheSameNameAndNumber) {
  const std::pair<Outcome, int> pairs[] = {
      {Outcome::kSucceeded, PickPlaceResult::SUCCEEDED},
      {Outcome::kInvalidGoal, PickPlaceResult::INVALID_GOAL},
      {Outcome::kNoObjectSeen, PickPlaceResult::NO_OBJECT_SEEN},
      {Outcome::kOutOfReach, PickPlaceResult::OUT_OF_REACH},
      {Outcome::kTooWide, PickPlaceResult::TOO_WIDE},
      {Outcome::kBlockedByNeighbour, PickPlaceResult::BLOCKED_BY_NEIGHBOUR},
      {Outcome::kBlockedByFixture, PickPlaceResult::BLOCKED_BY_FIXTURE},
      {Outcome::kPregraspUnreachable, PickPlaceResult::PREGRASP_UNREACHABLE},
      {Outcome::kPlanningFailed, PickPlaceResult::PLANNING_FAILED},
      {Outcome::kArmFailed, PickPlaceResult::ARM_FAILED},
      {Outcome::kGripperFailed, PickPlaceResult::GRIPPER_FAILED},
      {Outcome::kObjectDropped, PickPlaceResult::OBJECT_DROPPED},
      {Outcome::kGraspFailed, PickPlaceResult::GRASP_FAILED},
      {Outcome::kPerceptionFailed, PickPlaceResult::PERCEPTION_FAILED},
      {Outcome::kPlacedOffTarget, PickPlaceResult::PLACED_OFF_TARGET},
      {Outcome::kCanceled, PickPlaceResult::CANCELED},
      {Outcome::kNotReady, PickPlaceResult::NOT_READY},
      {Outcome::kInternal, PickPlaceResult::INTERNAL},
      {Outcome::kStillHolding, PickPlaceResult::STILL_HOLDING},
      {Outcome::kInterrupted, PickPlaceResult::INTERRUPTED},
      {Outcome::kQueueFull, PickPlaceResult::QUEUE_FULL},
      {Outcome::kPlaceOccupied, PickPlaceResult::PLACE_OCCUPIED},
      {Outcome::kLetGo, PickPlaceResult::LET_GO},
  };
  std::set<std::string> names;
  int expected = 0;
  for (const auto& [outcome, code] : pairs) {
    EXPECT_EQ(static_cast<int>(outcome), code) << vpp_task::outcomeName(outcome);
    EXPECT_EQ(code, expected++) << "the codes run 0, 1, 2, ... without a gap";
    names.insert(vpp_task::outcomeName(outcome));
  }
  EXPECT_EQ(names.size(), std::size(pairs)) << "every outcome has a name of its own";
  EXPECT_STREQ(vpp_task::outcomeName(static_cast<Outcome>(std::size(pairs))), "unknown")
      << "a code past the last has no name: add it to the action, the enum and this list";
}

TEST(Outcome, AGraspBlockerIsTheOutcomeOfItsKind) {
  EXPECT_EQ(vpp_task::outcomeOf(vpp_task::Blocker::kNeighbour), Outcome::kBlockedByNeighbour);
  EXPECT_EQ(vpp_task::outcomeOf(vpp_task::Blocker::kFixture), Outcome::kBlockedByFixture);
  EXPECT_EQ(vpp_task::outcomeOf(vpp_task::Blocker::kPregraspUnreachable), Outcome::kPregraspUnreachable);
  EXPECT_EQ(vpp_task::outcomeOf(vpp_task::Blocker::kNone), Outcome::kOutOfReach);
}

}  // namespace
