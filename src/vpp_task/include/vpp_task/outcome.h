// What happened to a goal, as a value: the sequence, the task node and the benchmarks
// branch and tally on it, never on a message's words (the message is for people). The
// numbers are vpp_msgs/PickPlaceResult's error_code constants.
#pragma once

#include <cstdint>

namespace vpp_task {

enum class Outcome : uint8_t {
  kSucceeded = 0,
  kInvalidGoal = 1,          // refused before anything moved: a malformed or contradictory goal
  kNoObjectSeen = 2,         // perception answered and saw no object to pick (or to put it on)
  kOutOfReach = 3,           // no grasp of the object reaches both it and the place
  kTooWide = 4,              // wider than the gripper opens
  kBlockedByNeighbour = 5,   // every grasp that reaches has a finger too near another object
  kBlockedByFixture = 6,     // every grasp that reaches meets a fixture (shelf, bowl, table)
  kPregraspUnreachable = 7,  // no grasp's pre-grasp is reached on an arm clear of the scene
  kPlanningFailed = 8,       // the motion node refused or failed a plan
  kArmFailed = 9,            // the arm's controller refused or failed a trajectory
  kGripperFailed = 10,       // the gripper's action refused or failed
  kObjectDropped = 11,       // the object slipped out and was not found again
  kGraspFailed = 12,         // every grasp attempt missed or lost the object
  kPerceptionFailed = 13,    // perception did not answer, or its frames could not be used
  kPlacedOffTarget = 14,     // the final look saw the object (or a neighbour) off its target
  kCanceled = 15,            // the goal's client canceled it
  kNotReady = 16,            // an interface the task needs is not up (a server, joint states, tf)
  kInternal = 17,            // anything else: the message says what
  kStillHolding = 18,        // the fingers hold an object from before that could not be put down
  kInterrupted = 19,         // the task node was restarted during the goal, or before it started
  kQueueFull = 20,           // refused: as many goals as the task keeps already run or wait
  kPlaceOccupied = 21,       // something seen stands where the object would be put down
  kLetGo = 22,               // a moving object left the reachable window before it was taken
};

// A stable lower-case name for logs and CSV columns ("blocked_by_neighbour").
const char* outcomeName(Outcome outcome);

// Why a grasp choice left every grasp that reaches out (GraspChoice::blocked_kind).
enum class Blocker : uint8_t {
  kNone = 0,
  kNeighbour,            // a finger too near another object
  kFixture,              // the robot too near a fixture of the scene
  kPregraspUnreachable,  // the arm on a branch clear of the scene leaves IK below the pre-grasp
};

Outcome outcomeOf(Blocker blocker);

}  // namespace vpp_task
