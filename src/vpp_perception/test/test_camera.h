// The wrist camera's ideal intrinsics and the project's cube, for the perception tests.
#pragma once

#include <cmath>

#include "vpp_perception/types.h"
#include "vpp_world/cube_model.h"

namespace vpp_perception_test {

inline vpp_perception::Intrinsics camera() {
  return vpp_perception::fromPinhole(vpp_world::intrinsicsFromFovy(60, 1024, 1024));
}

inline vpp_world::CubeSpec cube() { return vpp_world::loadCubeSpec(VPP_CONFIG_DIR "/cube.yaml"); }

}  // namespace vpp_perception_test
