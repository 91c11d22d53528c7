// The planners by the names used in parameters, requests and bench-plan's summary (light:
// no OMPL headers; defined in planner.cpp).
#pragma once

#include <string>
#include <vector>

namespace vpp_motion {

const std::vector<std::string>& plannerNames();  // baseline_prm prm prmstar lazyprmstar rrtconnect bitstar
bool isKnownPlanner(const std::string& name);
// Asymptotically optimal planners use their whole time budget; the others stop at the
// first solution.
bool isOptimizingPlanner(const std::string& name);

}  // namespace vpp_motion
