// The Robotiq 2F-85's published ratings (Robotiq 2F-85/2F-140 manual): the one home of the
// stroke, grip force and speed ranges. The URDF's finger joint repeats stroke and force as
// joint limits; test_urdf checks they agree.
#pragma once

#include <sstream>
#include <string>

namespace vpp_world {

constexpr double kGripperStroke = 0.085;   // m, fully open finger gap
constexpr double kGripperMinForce = 20;    // N
constexpr double kGripperMaxForce = 235;   // N
constexpr double kGripperMinSpeed = 0.02;  // m/s
constexpr double kGripperMaxSpeed = 0.15;  // m/s
// The finger pads' contact faces (the URDF's finger collision boxes; test_urdf checks they agree).
constexpr double kPadHeight = 0.040;  // m, along the tool's z
constexpr double kPadWidth = 0.022;   // m, along the tool's x

// A rating as refusals print it ("0.085", "235").
inline std::string ratingText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace vpp_world
