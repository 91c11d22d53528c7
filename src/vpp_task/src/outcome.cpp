#include "vpp_task/outcome.h"

namespace vpp_task {

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSucceeded:
      return "succeeded";
    case Outcome::kInvalidGoal:
      return "invalid_goal";
    case Outcome::kNoObjectSeen:
      return "no_object_seen";
    case Outcome::kOutOfReach:
      return "out_of_reach";
    case Outcome::kTooWide:
      return "too_wide";
    case Outcome::kBlockedByNeighbour:
      return "blocked_by_neighbour";
    case Outcome::kBlockedByFixture:
      return "blocked_by_fixture";
    case Outcome::kPregraspUnreachable:
      return "pregrasp_unreachable";
    case Outcome::kPlanningFailed:
      return "planning_failed";
    case Outcome::kArmFailed:
      return "arm_failed";
    case Outcome::kGripperFailed:
      return "gripper_failed";
    case Outcome::kObjectDropped:
      return "object_dropped";
    case Outcome::kGraspFailed:
      return "grasp_failed";
    case Outcome::kPerceptionFailed:
      return "perception_failed";
    case Outcome::kPlacedOffTarget:
      return "placed_off_target";
    case Outcome::kCanceled:
      return "canceled";
    case Outcome::kNotReady:
      return "not_ready";
    case Outcome::kInternal:
      return "internal";
    case Outcome::kStillHolding:
      return "still_holding";
    case Outcome::kInterrupted:
      return "interrupted";
    case Outcome::kQueueFull:
      return "queue_full";
    case Outcome::kPlaceOccupied:
      return "place_occupied";
    case Outcome::kLetGo:
      return "let_go";
  }
  return "unknown";
}

Outcome outcomeOf(Blocker blocker) {
  switch (blocker) {
    case Blocker::kNeighbour:
      return Outcome::kBlockedByNeighbour;
    case Blocker::kFixture:
      return Outcome::kBlockedByFixture;
    case Blocker::kPregraspUnreachable:
      return Outcome::kPregraspUnreachable;
    case Blocker::kNone:
      break;
  }
  return Outcome::kOutOfReach;
}

}  // namespace vpp_task
